#pragma once
// Starting a program as a child process, for the programs that start others (cslfleet
// starts cslvehicle, cslexp table2 --transport dds starts cslfleet).
#include <sys/types.h>

#include <string>
#include <vector>

namespace csl::driver {

// Starts args[0] with args (posix_spawnp: a bare name is looked up on PATH). `log`: its
// stdout and stderr are appended to that file; empty: they are this process's. -1 (and
// `error`) when it cannot be started.
pid_t spawn_program(const std::vector<std::string>& args, const std::string& log,
                    std::string& error);

// Asks the kernel for SIGTERM when the process that started this one ends (a parent
// killed with SIGKILL cannot stop its children: the kernel does). False when that parent
// has already ended (this process was re-parented).
bool exit_with_parent();

// The program `name` beside this one (installed), or in the build tree's tools/NAME/
// (beside tools/THIS/), else `name` itself (posix_spawnp looks it up on PATH).
std::string sibling_program(const std::string& name);

// "exited with code N", "was killed by signal N", for a waitpid status.
std::string describe_exit(int status);

}  // namespace csl::driver
