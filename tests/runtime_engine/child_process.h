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
  // Waits for the end; the exit code, or 128 + signal (the same again once reaped, also
  // after poll() has seen the end).
  int wait();
  void kill(int signal);
  [[nodiscard]] bool started() const { return pid_ > 0; }
  [[nodiscard]] pid_t pid() const { return pid_; }
  // The exit code (as wait()) if the child has ended, without blocking.
  [[nodiscard]] std::optional<int> poll();

 private:
  // The exit code, or 128 + signal, of a wait status.
  static int code_of(int status);

  pid_t pid_ = -1;
  std::optional<int> code_;  // set once the child is reaped
};

// Runs to the end and returns the exit code; `output` gets stdout + stderr.
int run_program(const std::string& program, const std::vector<std::string>& args,
                std::string& output);

}  // namespace csl::runtime::testing
