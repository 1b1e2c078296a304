// The server's threads run at the priority they were given, the engine's thread at its own
// (docs/SERVER.md, "Threads at a lower priority").
#include <gtest/gtest.h>

#include <sched.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "server/server.h"
#include "server/users.h"
#include "tests/server/observed_engine.h"

#include <httplib.h>

namespace csl::server {
namespace {

using testing::ObservedEngine;

// Field N of each of this process's threads' /proc/self/task/TID/stat (19: the nice value,
// 41: the scheduling policy).
std::vector<int> thread_stat_field(int wanted) {
  std::vector<int> out;
  for (const auto& task : std::filesystem::directory_iterator("/proc/self/task")) {
    std::ifstream in(task.path() / "stat");
    std::string stat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::size_t paren = stat.rfind(')');  // the command may hold spaces
    if (paren == std::string::npos) continue;
    std::istringstream fields(stat.substr(paren + 2));
    std::string field;
    for (int i = 3; i <= wanted && fields >> field; ++i) {
      if (i == wanted) out.push_back(std::stoi(field));
    }
  }
  return out;
}
std::vector<int> thread_nice_values() { return thread_stat_field(19); }

// A server with 3 request threads (its listener and relay besides), for the tests of its
// threads' priority.
ServerOptions three_thread_options(const ObservedEngine& e) {
  ServerOptions options;
  options.rpl_dir = e.tmp / "rpl";
  options.threads = 3;
  options.sync = runtime::SyncMode::None;
  return options;
}
void start_and_answer_one_request(Server& server) {
  std::string error;
  ASSERT_TRUE(server.start(error)) << error;
  httplib::Client c("127.0.0.1", server.port());
  c.set_read_timeout(5);
  auto r = c.Get("/api/v1/state", {{"Authorization", "Bearer t"}});
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
}

TEST(Server, RunsItsThreadsAtTheNiceValueItWasGivenAndLeavesTheEnginesAlone) {
  const int own = ::getpriority(PRIO_PROCESS, static_cast<id_t>(::gettid()));
  if (own > 16) GTEST_SKIP() << "the tests run at nice " << own << ": no room above it";
  const int wanted = own + 3;  // the tests may run under `nice` already
  ObservedEngine e;
  ServerOptions options = three_thread_options(e);
  options.nice = wanted;
  Server server(options, Users::single_admin("t"), e.store);
  ASSERT_NO_FATAL_FAILURE(start_and_answer_one_request(server));
  const std::vector<int> nice = thread_nice_values();
  EXPECT_GE(std::count(nice.begin(), nice.end(), wanted), 5)
      << "the listener, the relay and the 3 request threads";
  EXPECT_EQ(::getpriority(PRIO_PROCESS, static_cast<id_t>(::gettid())), own)
      << "the thread that started the server (the engine's) was reniced";
  server.stop();
}

TEST(Server, RunsItsThreadsInTheIdleClassWhenAskedAndLeavesTheEnginesAlone) {
  ObservedEngine e;
  ServerOptions options = three_thread_options(e);
  options.idle_class = true;
  Server server(options, Users::single_admin("t"), e.store);
  ASSERT_NO_FATAL_FAILURE(start_and_answer_one_request(server));
  const std::vector<int> policy = thread_stat_field(41);
  EXPECT_GE(std::count(policy.begin(), policy.end(), SCHED_IDLE), 5)
      << "the listener, the relay and the 3 request threads";
  EXPECT_EQ(::sched_getscheduler(0), SCHED_OTHER)
      << "the thread that started the server (the engine's) left its class";
  server.stop();
}

}  // namespace
}  // namespace csl::server
