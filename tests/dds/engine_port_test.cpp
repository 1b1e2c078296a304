// The engine's DDS port against a vehicle played by the test (a second participant in
// the same process, on its own domain): what a vehicle's reports become in the engine.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <sstream>
#include <thread>

#include "dds/config.h"
#include "dds/engine_port.h"
#include "dds/topics.h"
#include "ir/state_vocabulary.h"

namespace csl::dds {
namespace {

constexpr double kLease = 0.3;

int domain_of_this_test(int index) { return 170 + index * 10 + static_cast<int>(::getpid() % 10); }

ir::TaskState one_task() {
  ir::TaskRecord r;
  r.id = "1";
  r.mission = "m";
  ast::Primitive p;
  ast::Point q;
  q.lat = 35.7;
  q.lon = -120.7;
  p.points = {q};
  r.definition = p;
  return ir::TaskState{"publisher", 0, {r}};
}

class FakeVehicle {
 public:
  explicit FakeVehicle(int domain) {
    std::string error;
    // No configuration: the domain exists in this process already (the port's).
    participant_ = Participant::open(domain, "", error);
    EXPECT_TRUE(participant_) << error;
    if (participant_) {
      writer_ = Writer<TaskReportMsg>::open(*participant_, kTaskReportType, kTaskReportTopic,
                                            task_report_writer_qos(kLease), error);
    }
    EXPECT_TRUE(writer_) << error;
  }
  void report(const TaskReport& r) {
    OwnedSample<TaskReportMsg> s(kTaskReportType);
    encode(r, *s);
    if (writer_) writer_->write(s.value());
  }
  // Its entities deleted: the engine's reader sees it gone at once (the vehicle's writer
  // QoS: not disposed, unregistered, and no other writer: NOT_ALIVE_NO_WRITERS).
  void leave() {
    writer_.reset();
    participant_.reset();
  }

 private:
  std::optional<Participant> participant_;
  std::optional<Writer<TaskReportMsg>> writer_;
};

// Cycles of the port until `want` is among the updates, or 10 s.
std::optional<ir::TaskRecord> cycle_until(EnginePort& port, ir::TaskStatus want,
                                          const std::function<void()>& between = [] {}) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  double t = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    port.publish(ir::TaskState{"publisher", t += 0.25, {}});
    for (const ir::TaskRecord& r : port.collect().task_updates) {
      if (r.status == want) return r;
    }
    between();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return std::nullopt;
}

std::unique_ptr<EnginePort> open_port(int domain) {
  EnginePortOptions o;
  o.domain = domain;
  o.config_xml = localhost_config();
  o.lease_seconds = kLease;
  std::string error;
  auto port = EnginePort::open(o, error);
  EXPECT_TRUE(port) << error;
  return port;
}

TEST(DdsEnginePort, AVehiclesAgreedPlanAssignsItsTaskThenItsDoneMakesItDone) {
  const int domain = domain_of_this_test(0);
  auto port = open_port(domain);
  port->publish(one_task());
  FakeVehicle uav(domain);
  TaskReport r{"uav7", 0, 1, true, "1", {PlanStep{"1", 0, 500}}, {}, {}};
  auto assigned = cycle_until(*port, ir::TaskStatus::Assigned, [&] { uav.report(r); });
  ASSERT_TRUE(assigned);
  EXPECT_EQ(assigned->agent_id, "uav7");
  EXPECT_EQ(assigned->cost, 500);
  r.plan.clear();
  r.flying.clear();
  r.done = {"1"};
  auto done = cycle_until(*port, ir::TaskStatus::Done, [&] { uav.report(r); });
  ASSERT_TRUE(done);
  EXPECT_EQ(done->agent_id, "uav7");
}

// (A vehicle killed with SIGKILL, noticed by its lease: DdsProcesses.KilledVehicle...)
TEST(DdsEnginePort, AVehicleThatLeavesHasItsTaskBackToTodoAndCountsAsLost) {
  const int domain = domain_of_this_test(1);
  auto port = open_port(domain);
  port->publish(one_task());
  FakeVehicle uav(domain);
  const TaskReport r{"uav7", 0, 1, true, "1", {PlanStep{"1", 0, 500}}, {}, {}};
  ASSERT_TRUE(cycle_until(*port, ir::TaskStatus::Assigned, [&] { uav.report(r); }));
  uav.leave();
  auto todo = cycle_until(*port, ir::TaskStatus::Todo);
  ASSERT_TRUE(todo);
  EXPECT_TRUE(todo->agent_id.empty());
  EXPECT_TRUE(port->live_vehicles().empty());
  ASSERT_EQ(port->losses().size(), 1u);
  EXPECT_EQ(port->losses()[0].vehicle, "uav7");
}

// A fleet that does not agree (docs/CCS.md, "A one-way link") leaves tasks todo with
// every vehicle alive: the log says so, with the epochs they report, and when it ends.
TEST(DdsEnginePort, ATaskLeftTodoWhileAVehicleLivesIsLoggedWithTheEpochsThenItsAssignment) {
  const int domain = 230 + static_cast<int>(::getpid() % 2);  // tests/dds/test_domain.h
  std::ostringstream log;
  EnginePortOptions o;
  o.domain = domain;
  o.config_xml = localhost_config();
  o.lease_seconds = kLease;
  o.log = &log;
  o.todo_warning_seconds = 0.3;
  std::string error;
  auto port = EnginePort::open(o, error);
  ASSERT_TRUE(port) << error;
  port->publish(one_task());
  FakeVehicle uav(domain);
  TaskReport undecided{"uav7", 0, 4, false, "", {}, {}, {}};
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  double t = 0;
  while (log.str().find("todo for") == std::string::npos &&
         std::chrono::steady_clock::now() < deadline) {
    uav.report(undecided);
    port->publish(ir::TaskState{"publisher", t += 0.25, {}});
    EXPECT_TRUE(port->collect().task_updates.empty());
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_NE(log.str().find("cslrun: task 1 todo for "), std::string::npos) << log.str();
  EXPECT_NE(log.str().find(" s with 1 vehicle alive (epochs: uav7 4)\n"), std::string::npos)
      << log.str();
  const TaskReport decided{"uav7", 0, 5, true, "1", {PlanStep{"1", 0, 500}}, {}, {}};
  auto assigned = cycle_until(*port, ir::TaskStatus::Assigned, [&] { uav.report(decided); });
  ASSERT_TRUE(assigned);
  EXPECT_EQ(log.str().find("assigned to"), std::string::npos) << log.str();
  port->publish(ir::TaskState{"publisher", t += 0.25, {*assigned}});  // as the engine does
  (void)port->collect();
  EXPECT_NE(log.str().find("cslrun: task 1 assigned to uav7 after "), std::string::npos)
      << log.str();
  const std::string lines = log.str();
  EXPECT_EQ(std::count(lines.begin(), lines.end(), '\n'), 3) << lines;  // and "joined"
}

}  // namespace
}  // namespace csl::dds
