#include "tests/runtime_engine/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstdio>

#include "tests/common/temp_dir.h"
#include "tests/runtime_engine/engine_fixture.h"

extern char** environ;

namespace csl::runtime::testing {

Child::Child(const std::string& program, const std::vector<std::string>& args,
             const std::string& log) {
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(program.c_str()));
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  if (posix_spawn(&pid_, program.c_str(), &actions, nullptr, argv.data(), environ) != 0) {
    pid_ = -1;
  }
  posix_spawn_file_actions_destroy(&actions);
}

Child::~Child() {
  if (pid_ > 0 && !code_) {
    ::kill(pid_, SIGKILL);
    wait();
  }
}

int Child::code_of(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

int Child::wait() {
  if (code_) return *code_;
  if (pid_ <= 0) return -1;
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  code_ = code_of(status);
  return *code_;
}

std::optional<int> Child::poll() {
  if (code_ || pid_ <= 0) return code_;
  int status = 0;
  if (::waitpid(pid_, &status, WNOHANG) != pid_) return std::nullopt;
  code_ = code_of(status);
  return code_;
}

void Child::kill(int signal) {
  if (pid_ > 0 && !code_) ::kill(pid_, signal);
}

int run_program(const std::string& program, const std::vector<std::string>& args,
                std::string& output) {
  // A fresh folder per call, removed however the call ends (also when the child did not start).
  const test::TempDir dir("csl-child");
  const std::string log = dir / "output.log";
  int code = 0;
  {
    Child child(program, args, log);
    if (!child.started()) return -1;
    code = child.wait();
  }
  output = read_file(log);
  return code;
}

}  // namespace csl::runtime::testing
