#pragma once
// Running cslrun as a child process (posix_spawn), with its stderr captured in a file.
#include <sys/types.h>

#include <optional>
#include <string>
#include <vector>

namespace csl::runtime::testing {

class Child {
 public:
  // Starts `program` with `args`; stdout and stderr go to `log`.
  Child(const std::string& program, const std::vector<std::string>& args, const std::string& log);
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  ~Child();  // kills and reaps a child still running
  // Waits for the end; the exit code, or 128 + signal.
  int wait();
  void kill(int signal);
  [[nodiscard]] bool started() const { return pid_ > 0; }
  [[nodiscard]] pid_t pid() const { return pid_; }
  // The exit code (as wait()) if the child has ended, without blocking.
  [[nodiscard]] std::optional<int> poll();

 private:
  pid_t pid_ = -1;
  bool reaped_ = false;
};

// Runs to the end and returns the exit code; `output` gets stdout + stderr.
int run_program(const std::string& program, const std::vector<std::string>& args,
                std::string& output);

}  // namespace csl::runtime::testing
