// cslvehicle, cslfleet and cslrun --dds as separate processes over DDS (docs/DDS.md), on
// the paper's figures. Every test has its own DDS domain (its index and the pid), runs at
// --speed 40 so that a mission of minutes takes seconds, waits on conditions (never on
// fixed sleeps) with generous bounds, and kills every process it started (Child's
// destructor).
#include <gtest/gtest.h>
#include <fmt/format.h>
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <thread>
#include <tuple>

#include "dds/codec.h"
#include "dds/config.h"
#include "dds/endpoint.h"
#include "dds/epoch_watch.h"
#include "dds/topics.h"
#include "frontend/load.h"
#include "runtime/engine/sqlite_db.h"
#include "sim/ccs/dubins_cost_model.h"
#include "sim/ccs/plan_consensus.h"
#include "sim/geometry/primitive_geometry.h"
#include "sim/runner/default_fleet.h"
#include "sim/runner/summary.h"
#include "tests/common/temp_dir.h"
#include "tests/dds/process_world.h"
#include "tests/dds/test_domain.h"
#include "tests/runtime_engine/child_process.h"
#include "tests/runtime_engine/engine_fixture.h"

namespace csl::dds {
namespace {

using namespace process_test;

// Whether the vehicles `ids` of `w` come to share an epoch (heard each other) within the
// wait: tests start the engine after it, so that no vehicle plans alone (docs/DDS.md,
// "Start-up"); a failure shows the vehicles' logs. (A test whose process has the domain
// open already, e.g. a PlanWatch's, opens its own EpochWatch before: CycloneDDS takes a
// domain's configuration once.)
::testing::AssertionResult share_an_epoch(const World& w, const std::vector<std::string>& ids) {
  std::string error;
  const auto watch = EpochWatch::open(w.domain(), localhost_config(), error);
  if (!watch) return ::testing::AssertionFailure() << error;
  if (wait_until([&] { return watch->share_an_epoch(ids); })) return ::testing::AssertionSuccess();
  auto failure = ::testing::AssertionFailure() << "no shared epoch\n";
  for (const std::string& id : ids) failure << w.log(id);
  return failure;
}

TEST(DdsProcesses, Fig5WithTwoVehicleProcessesFliesTasksOneAndTwoAtOnceThenMissionsTwoAndThree) {
  World w(0);
  Child fleet(CSLFLEET_PATH,
              {"up", "--fleet", example("fleets/two-uavs.xml"), "--domain",
               std::to_string(w.domain()), "--speed", fmt::format("{}", kSpeed), "--allocator",
               "greedy"},
              w.log_of("fleet"));
  // cslfleet shows two cslvehicle children.
  ASSERT_TRUE(wait_until([&] { return children_of(fleet.pid()).size() == 2; }));
  for (pid_t child : children_of(fleet.pid())) {
    std::string exe;
    wait_until([&] {  // the child's exec may not have happened yet
      exe = std::filesystem::read_symlink(fmt::format("/proc/{}/exe", child)).filename().string();
      return exe == "cslvehicle";
    });
    EXPECT_EQ(exe, "cslvehicle");
  }
  w.engine(example("fig5-constrained-concurrency.xml"));
  ASSERT_EQ(w.engine_end(), 0) << w.log("engine");
  const auto h = w.history();
  const TaskLog t1 = of(h, "1"), t2 = of(h, "2");
  ASSERT_EQ(t1.count(TaskStatus::Done), 1) << w.log("engine");
  ASSERT_EQ(t2.count(TaskStatus::Done), 1);
  EXPECT_NE(t1.agent_of(TaskStatus::Done), t2.agent_of(TaskStatus::Done));
  // At once: both assigned before either was done.
  EXPECT_LT(std::max(*t1.when(TaskStatus::Assigned), *t2.when(TaskStatus::Assigned)),
            std::min(*t1.when(TaskStatus::Done), *t2.when(TaskStatus::Done)));
  // Then missions 2 and 3, after both border tasks.
  for (const char* task : {"3", "4"}) {
    const TaskLog t = of(h, task);
    ASSERT_EQ(t.count(TaskStatus::Done), 1) << task;
    EXPECT_GE(*t.when(TaskStatus::Done), *t2.when(TaskStatus::Done));
  }
  fleet.kill(SIGTERM);
  EXPECT_EQ(fleet.wait(), 0);
  EXPECT_NE(read(w.log_of("fleet")).find("cslfleet: stopping 2 vehicles"), std::string::npos);
}

// The vehicle flying task 1 fails (`signal`): within the lease and a cycle the engine has
// it back to todo; the other vehicle does it, and it is done exactly once. The engine
// starts once the vehicles share an epoch: vehicles that have not heard each other yet
// plan alone (docs/DDS.md, "Start-up") and may both start task 1, and then "the vehicle
// flying task 1" is not one vehicle (on a loaded machine discovery can lag the engine).
void lose_the_vehicle_flying_task_1(int index, int signal) {
  World w(index);
  w.vehicle(kUav1);
  w.vehicle(kUav2);
  ASSERT_TRUE(share_an_epoch(w, {"uav1", "uav2"}));
  w.engine(example("fig5-constrained-concurrency.xml"));
  const std::string flier = w.flier_of("1");
  ASSERT_FALSE(flier.empty()) << w.log("engine");
  const std::string other = flier == "uav1" ? "uav2" : "uav1";
  const auto failed = Clock::now();
  w.vehicle_process(flier).kill(signal);
  // Every failure below shows what the processes said and the journal's task events.
  const auto logs = [&] { return w.log("engine") + w.log("uav1") + w.log("uav2"); };
  ASSERT_TRUE(wait_until([&] { return w.logged("engine", "vehicle " + flier + " lost"); }))
      << logs();
  const double noticed = std::chrono::duration<double>(Clock::now() - failed).count();
  EXPECT_LT(noticed, 1.5 + 2.0) << "the lease is 1.5 s (and a loaded machine)\n" << logs();
  ASSERT_EQ(w.engine_end(), 0) << logs();
  const auto h = w.history();
  std::string events;
  for (const auto& e : h) {
    events += fmt::format("{} {} -> {} {}\n", e.time, e.task, ir::to_string(e.to), e.agent);
  }
  const TaskLog t1 = of(h, "1");
  EXPECT_EQ(t1.count(TaskStatus::Done), 1) << logs() << events;
  EXPECT_EQ(t1.agent_of(TaskStatus::Done), other) << logs() << events;
  // Created, and back when its vehicle was lost.
  EXPECT_GE(t1.count(TaskStatus::Todo), 2) << logs() << events;
  EXPECT_EQ(w.flown("1"), 1) << logs() << events;
  w.vehicle_process(flier).kill(SIGKILL);  // a stopped one, too
}

TEST(DdsProcesses, KilledVehicleItsTaskBackToTodoWithinTheLeaseAndDoneOnceByTheOther) {
  lose_the_vehicle_flying_task_1(1, SIGKILL);
}

TEST(DdsProcesses, HungVehicleSigstopIsNoticedTheSameWay) {
  lose_the_vehicle_flying_task_1(2, SIGSTOP);
}

// The flier of task 1 hangs (SIGSTOP) for the lease: a third vehicle, idle (Figure 5
// has two tasks at first), takes task 1 over. The hung one resumes with task 1 far from
// done, so two vehicles fly it, each having taken it before hearing that the other had:
// the one of the lesser id keeps it and the other gives it up (docs/DDS.md, "Two
// vehicles on one task"); it is done once, by the keeper.
TEST(DdsProcesses, AHungVehicleThatResumesAndTheOneThatTookItsTaskOverLeaveItToTheLesserId) {
  World w(13);
  w.vehicle(kUav1);
  w.vehicle(kUav2);
  w.vehicle({"uav3", 35.6945, -120.7950, 90});
  // Once they share an epoch, as above: a run on a busy machine had uav2 and uav3 each
  // take task 1 before they heard each other (their logs: "flying 1", then "hears").
  ASSERT_TRUE(share_an_epoch(w, {"uav1", "uav2", "uav3"}));
  w.engine(example("fig5-constrained-concurrency.xml"));
  const std::string flier = w.flier_of("1");
  ASSERT_FALSE(flier.empty()) << w.log("engine");
  w.vehicle_process(flier).kill(SIGSTOP);
  std::string taker;
  ASSERT_TRUE(wait_until([&] {
    for (const char* v : {"uav1", "uav2", "uav3"}) {
      if (v != flier && w.logged(v, fmt::format("{}: flying 1\n", v))) taker = v;
    }
    return !taker.empty();
  })) << w.log("engine");
  w.vehicle_process(flier).kill(SIGCONT);
  ASSERT_EQ(w.engine_end(), 0) << w.log("engine");
  const std::string keeper = std::min(flier, taker), other = std::max(flier, taker);
  const TaskLog t1 = of(w.history(), "1");
  EXPECT_EQ(t1.count(TaskStatus::Done), 1);
  EXPECT_EQ(t1.agent_of(TaskStatus::Done), keeper) << w.log(flier) << w.log(taker);
  EXPECT_EQ(w.flown("1"), 1);
  EXPECT_TRUE(w.logged(other, other + ": gave up 1")) << w.log(flier) << w.log(taker);
}

TEST(DdsProcesses, AVehicleStartedLateJoinsAndGetsWork) {
  World w(3);
  w.vehicle(kUav1);
  w.engine(example("fig5-constrained-concurrency.xml"));
  ASSERT_FALSE(w.flier_of("1").empty() && w.flier_of("2").empty());
  w.vehicle(kUav2);
  ASSERT_EQ(w.engine_end(), 0) << w.log("engine");
  const auto h = w.history();
  int by_late = 0;
  for (const char* task : {"1", "2", "3", "4"}) {
    const TaskLog t = of(h, task);
    EXPECT_EQ(t.count(TaskStatus::Done), 1) << task;
    by_late += t.agent_of(TaskStatus::Done) == "uav2" ? 1 : 0;
    EXPECT_EQ(w.flown(task), 1) << task;
  }
  EXPECT_GE(by_late, 1);
}

TEST(DdsProcesses, EngineKilledAndRestartedOnItsOutResumesAndTheVehiclesKeepTheirTasks) {
  World w(4);
  w.vehicle(kUav1);
  w.vehicle(kUav2);
  Child& first = w.engine(example("fig5-constrained-concurrency.xml"));
  const std::string f1 = w.flier_of("1"), f2 = w.flier_of("2");
  ASSERT_FALSE(f1.empty() || f2.empty()) << w.log("engine");
  // The flying vehicles' reports reach the journal within a few cycles.
  ASSERT_TRUE(wait_until([&] {
    const auto h = w.history();
    return of(h, "1").last_agent() == f1 && of(h, "2").last_agent() == f2;
  }));
  first.kill(SIGKILL);
  EXPECT_EQ(first.wait(), 128 + SIGKILL);
  const auto before = w.history();
  w.engine(example("fig5-constrained-concurrency.xml"));
  ASSERT_EQ(w.engine_end(), 0) << w.log("engine");
  const auto h = w.history();
  for (const auto& [task, flier] : {std::pair{"1", f1}, std::pair{"2", f2}}) {
    const TaskLog t = of(h, task);
    EXPECT_EQ(t.count(TaskStatus::Done), 1) << task;
    EXPECT_EQ(t.agent_of(TaskStatus::Done), flier) << task;
    // Kept: no assignment and no return to todo after the restart.
    EXPECT_EQ(t.count(TaskStatus::Assigned), of(before, task).count(TaskStatus::Assigned)) << task;
    EXPECT_EQ(t.count(TaskStatus::Todo), of(before, task).count(TaskStatus::Todo)) << task;
    EXPECT_EQ(w.flown(task), 1) << task;
  }
  for (const char* task : {"3", "4"}) EXPECT_EQ(of(h, task).count(TaskStatus::Done), 1) << task;
  // The restarted engine is another writer of the Task_State, and each log says so.
  for (const char* v : {"uav1", "uav2"}) {
    EXPECT_TRUE(w.logged(v, "; another writer)")) << w.log(v);
  }
}

TEST(DdsProcesses, TwentyVehicleProcessesOnOneMachine) {
  World w(5);
  for (int i = 0; i < 20; ++i) {
    w.vehicle({fmt::format("uav{}", i + 1), 35.6920 + 0.002 * (i % 5), -120.7950 - 0.002 * (i / 5), 90},
              {"--quiet"});
  }
  w.engine(example("fig5-constrained-concurrency.xml"));
  ASSERT_TRUE(wait_until([&] {
    const std::string log = w.log("engine");
    int joined = 0;
    for (auto at = log.find(" joined\n"); at != std::string::npos; at = log.find(" joined\n", at + 1)) {
      ++joined;
    }
    return joined == 20;
  })) << w.log("engine");
  ASSERT_EQ(w.engine_end(), 0) << w.log("engine");
  const auto h = w.history();
  for (const char* task : {"1", "2", "3", "4"}) EXPECT_EQ(of(h, task).count(TaskStatus::Done), 1) << task;
}

TEST(DdsProcesses, ThirtyPercentLossOnTheVehiclesReceiveSideEveryTaskDoneExactlyOnce) {
  World w(6);
  w.vehicle(kUav1, {"--drop", "0.3", "--seed", "7"});
  w.vehicle(kUav2, {"--drop", "0.3", "--seed", "8"});
  w.engine(example("fig5-constrained-concurrency.xml"));
  const int code = w.engine_end();
  const auto h = w.history();
  std::string events;
  for (const auto& e : h) {
    events += fmt::format("{} {} -> {} {}\n", e.time, e.task, ir::to_string(e.to), e.agent);
  }
  ASSERT_EQ(code, 0) << w.log("engine") << w.log("uav1") << w.log("uav2") << events;
  for (const char* task : {"1", "2", "3", "4"}) {
    EXPECT_EQ(of(h, task).count(TaskStatus::Done), 1) << task;
    EXPECT_EQ(w.flown(task), 1) << task;
  }
}

// A one-way link (docs/CCS.md, "Network and membership"): uav2 drops every message of
// uav1 (--deaf-to), while uav1 still hears uav2 and uav3 hears both. uav3 relays uav1 to
// uav2 (that it lives, its start state and what it flies and has done), so the three
// plan as one fleet past the lease: every task is done once and flown once. (Without
// the relays uav2 timed uav1 out and the epochs churned: nothing was decided.)
TEST(DdsProcesses, AOneWayLinkBetweenTwoVehiclesIsBridgedByAThirdThatHearsBoth) {
  World w(16);
  w.vehicle(kUav1);
  w.vehicle(kUav2, {"--deaf-to", "uav1"});
  w.vehicle(VehicleAt{"uav3", 35.6945, -120.7990, 90});
  ASSERT_TRUE(share_an_epoch(w, {"uav1", "uav2", "uav3"}));
  w.engine(example("fig5-constrained-concurrency.xml"));
  const int code = w.engine_end();
  ASSERT_EQ(code, 0) << w.log("engine") << w.log("uav1") << w.log("uav2") << w.log("uav3");
  const auto h = w.history();
  for (const char* task : {"1", "2", "3", "4"}) {
    EXPECT_EQ(of(h, task).count(TaskStatus::Done), 1) << task;
    EXPECT_EQ(w.flown(task), 1) << task;
  }
  EXPECT_EQ(w.log("uav2").find("uav2: hears uav1"), std::string::npos) << w.log("uav2");
}

// Its own messages are not read anyway, and another process with its id must still be
// heard (docs/DDS.md, "One process per vehicle id").
TEST(DdsProcesses, AVehicleDeafToItselfIsAUsageError) {
  const test::TempDir dir("csl-deaf-to-self");
  const std::string log = dir / "vehicle.log";
  Child vehicle(CSLVEHICLE_PATH,
                {"--id", "uav1", "--lat", "35.69", "--lon", "-120.79", "--deaf-to", "uav1"}, log);
  EXPECT_EQ(vehicle.wait(), 2);
  EXPECT_NE(read(log).find("cslvehicle: --deaf-to names the vehicle itself (uav1)"),
            std::string::npos)
      << read(log);
}

TEST(DdsProcesses, Fig8PatchesThroughTheRplFolderWhileTheVehicleFlies) {
  World w(7);
  w.vehicle({"uav1", 35.6970, -120.7950, 90});
  // Until 600 s: a run whose only task is a patrol (a track task) is done at once.
  w.engine("", "600");
  runtime::testing::publish_rpl(w.dir("rpl"), 1, read(example("fig8/1.xml")));
  ASSERT_FALSE(w.flier_of("1").empty()) << w.log("engine");  // the patrol
  runtime::testing::publish_rpl(w.dir("rpl"), 2, read(example("fig8/2.xml")));
  ASSERT_FALSE(w.flier_of("2").empty()) << w.log("engine");  // the visit point
  runtime::testing::publish_rpl(w.dir("rpl"), 3, read(example("fig8/3.xml")));
  ASSERT_EQ(w.engine_end(), 0) << w.log("engine");
  const auto h = w.history();
  EXPECT_EQ(of(h, "1").count(TaskStatus::Cancelled), 1);
  const TaskLog t2 = of(h, "2");
  EXPECT_EQ(t2.count(TaskStatus::Done), 1);
  EXPECT_EQ(t2.count(TaskStatus::Assigned), 1);
  EXPECT_TRUE(of(h, "3").events.empty());  // the update created no task
}

// A detector in the test's process: a writer of rt/csl/signal that stays alive (its
// samples are durable while it lives), and can write what no tool would send.
class Detector {
 public:
  explicit Detector(int domain) {
    std::string error;
    participant_ = Participant::open(domain, localhost_config(), error);
    EXPECT_TRUE(participant_) << error;
    if (participant_) {
      writer_ = Writer<SignalMsg>::open(*participant_, kSignalType, kSignalTopic, signal_qos(),
                                        error);
    }
    EXPECT_TRUE(writer_) << error;
  }
  // Waits for the engine's reader (within kWait), then writes.
  bool raise(const SignalWire& signal) {
    if (!writer_ || !wait_until([&] { return writer_->matched() > 0; })) return false;
    OwnedSample<SignalMsg> sample(kSignalType);
    encode(signal, *sample);
    return writer_->write(sample.value());
  }

 private:
  std::optional<Participant> participant_;
  std::optional<Writer<SignalMsg>> writer_;
};

const char* const kTruckSignals =
    "SELECT value, lat, lon, source FROM signals WHERE name = 'truck_seen' AND cause = 'input'";

// Waits (within kWait) until the journal's signals table has a row for `name` from an input.
bool journaled(const World& w, const std::string& name) {
  return wait_until([&] {
    return !w.journal(fmt::format("SELECT 1 FROM signals WHERE name = '{}' AND cause = 'input'",
                                  name))
                .empty();
  });
}

TEST(DdsProcesses, ASignalOverDdsFiresItsTransitionAndIsJournaledWithTheSourceDdsAfterANanIsRefused) {
  World w(10);
  w.engine(example("search-revisit/search-revisit.csl"), "600");
  // A sighting with a NaN latitude: refused with its reason, the engine runs on.
  Detector detector(w.domain());
  ASSERT_TRUE(detector.raise({"truck_seen", true, runtime::GeoPoint{std::nan(""), -120.78}, "cam1", 0}));
  ASSERT_TRUE(wait_until([&] { return w.logged("engine", "refused a signal over DDS"); }))
      << w.log("engine");
  EXPECT_TRUE(w.logged("engine", "signal 'truck_seen': lat nan is not a latitude in [-90, 90]"))
      << w.log("engine");
  // The tool, as a user or a vehicle's detector runs it.
  std::string output;
  ASSERT_EQ(runtime::testing::run_program(
                CSLFLEET_PATH,
                {"signal", "truck_seen", "--lat", "35.708", "--lon", "-120.78", "--source", "uav1",
                 "--domain", std::to_string(w.domain()), "--wait", fmt::format("{}", kWait)},
                output),
            0)
      << output;
  EXPECT_NE(output.find("signal truck_seen set at 35.708, -120.78"), std::string::npos) << output;
  // The transition fired once and placed the visit at the signal's point.
  ASSERT_TRUE(wait_until([&] { return !w.journal("SELECT 1 FROM firings").empty(); }))
      << w.log("engine");
  w.engine_process().kill(SIGTERM);
  EXPECT_EQ(w.engine_end(), 0) << w.log("engine");
  const auto signals = w.journal(kTruckSignals);
  ASSERT_EQ(signals.size(), 1u);  // the NaN one never reached the state
  EXPECT_EQ(signals[0], (std::vector<std::string>{"1", "35.708", "-120.78", "dds:uav1"}));
  const auto firings = w.journal("SELECT transition, tasks_created FROM firings");
  ASSERT_EQ(firings.size(), 1u);
  EXPECT_EQ(firings[0][0], "seen");
  EXPECT_NE(firings[0][1].find(R"("lat":35.708,"lon":-120.78,"mission":"Look")"), std::string::npos)
      << firings[0][1];
}

TEST(DdsProcesses, ARestartedEngineDoesNotTakeAgainASignalItJournaledThatItsWriterStillOffers) {
  World w(11);
  w.engine(example("search-revisit/search-revisit.csl"), "600");
  Detector detector(w.domain());
  ASSERT_TRUE(detector.raise({"truck_seen", true, runtime::GeoPoint{35.708, -120.78}, "cam1", 0}));
  ASSERT_TRUE(wait_until([&] { return !w.journal("SELECT 1 FROM firings").empty(); }))
      << w.log("engine");
  w.engine_process().kill(SIGKILL);
  w.engine_end();
  // The firing cleared truck_seen; the detector's writer still offers its sample (durable).
  w.engine(example("search-revisit/search-revisit.csl"), "600");
  // A later sample of the same writer arrives after the old one (one writer's samples
  // arrive in order): once it is journaled, the old one was seen and skipped.
  ASSERT_TRUE(detector.raise({"other_seen", true, std::nullopt, "cam1", 0}));
  ASSERT_TRUE(journaled(w, "other_seen")) << w.log("engine");
  w.engine_process().kill(SIGTERM);
  EXPECT_EQ(w.engine_end(), 0) << w.log("engine");
  EXPECT_EQ(w.journal(kTruckSignals).size(), 1u);
  EXPECT_EQ(w.journal("SELECT 1 FROM firings").size(), 1u) << w.log("engine");
  EXPECT_EQ(w.journal("SELECT source FROM signals WHERE name = 'other_seen'"),
            (std::vector<std::vector<std::string>>{{"dds:cam1"}}));
}

TEST(DdsProcesses, TheSignalToolSendsNothingWithoutAReaderNorWhatTheEngineWouldRefuse) {
  World w(12);  // no engine in this domain
  std::string output;
  EXPECT_EQ(runtime::testing::run_program(
                CSLFLEET_PATH, {"signal", "truck_seen", "--domain", std::to_string(w.domain()),
                                "--wait", "0.2"},
                output),
            1);
  EXPECT_NE(output.find("no engine reads rt/csl/signal in domain"), std::string::npos) << output;
  EXPECT_NE(output.find("nothing was sent"), std::string::npos) << output;
  EXPECT_EQ(runtime::testing::run_program(
                CSLFLEET_PATH, {"signal", "truck_seen", "--source", "uav 1", "--domain",
                                std::to_string(w.domain())},
                output),
            2);
  EXPECT_NE(output.find("the source 'uav 1' is not"), std::string::npos) << output;
  EXPECT_EQ(runtime::testing::run_program(CSLFLEET_PATH,
                                          {"signal", "truck_seen", "--lat", "35.7", "--domain",
                                           std::to_string(w.domain())},
                                          output),
            2);  // --lat needs --lon
}

// Listens to the vehicles' protocol messages and the Task_State (in a frame of its own)
// and keeps, for each epoch of plan consensus, the members' start states and the
// proposal decided (the best of every proposer's), to check them against the proposals
// recomputed from those start states.
class PlanWatch {
 public:
  struct EpochSeen {
    std::shared_ptr<const ccs::Epoch> epoch;
    std::vector<std::optional<ccs::StartState>> states;
    ccs::SharedProposal decided;
  };
  PlanWatch(int domain, const sim::LocalFrame& frame) : frame_(frame) {
    std::string error;  // the process has a participant in the domain (an EpochWatch)
    auto participant = Participant::open(domain, "", error);
    EXPECT_TRUE(participant) << error;
    participant_ = std::move(participant);
    // Every message, not the latest of each sender: an epoch may last three rounds.
    Qos every = agent_message_qos();
    dds_qset_history(every.get(), DDS_HISTORY_KEEP_LAST, 4096);
    messages_ = Reader<AgentMessageMsg>::open(*participant_, kAgentMessageType, kAgentMessageTopic,
                                              every, error);
    tasks_ = Reader<TaskStateMsg>::open(*participant_, kTaskStateType, kTaskStateTopic,
                                        task_state_qos(), error);
    EXPECT_TRUE(messages_ && tasks_) << error;
  }
  void poll() {
    tasks_->take([&](const TaskStateMsg& msg, const dds_sample_info_t& info) {
      if (!info.valid_data) return;
      for (const ir::TaskRecord& r : decode(msg).tasks) {
        if (r.definition) book_[r.id] = sim::task_geometry(*r.definition, frame_);
      }
    });
    messages_->take([&](const AgentMessageMsg& msg, const dds_sample_info_t& info) {
      if (!info.valid_data) return;
      const ccs::AgentMessage m = decode(msg, frame_).message;
      if (m.epoch->tasks.empty() || m.member_index < 0) return;
      const auto key = std::tuple(m.epoch->number, m.epoch->members, m.epoch->tasks);
      EpochSeen& e = epochs_[key];
      if (!e.epoch) {
        e.epoch = m.epoch;
        e.states.resize(m.epoch->members.size());
      }
      e.states[static_cast<std::size_t>(m.member_index)] = m.start;
      const std::size_t proposers = std::min<std::size_t>(3, m.epoch->members.size());
      if (m.best && m.proposals_seen == (1ull << proposers) - 1) e.decided = m.best;
    });
  }
  [[nodiscard]] std::vector<EpochSeen> decided() const {
    std::vector<EpochSeen> out;
    for (const auto& [key, e] : epochs_) {
      if (e.decided) out.push_back(e);
    }
    return out;
  }
  [[nodiscard]] const ccs::TaskBook& book() const { return book_; }

 private:
  sim::LocalFrame frame_;
  std::optional<Participant> participant_;
  std::optional<Reader<AgentMessageMsg>> messages_;
  std::optional<Reader<TaskStateMsg>> tasks_;
  ccs::TaskBook book_;
  std::map<std::tuple<int, std::vector<std::string>, std::vector<std::string>>, EpochSeen> epochs_;
};

// task -> agent of a proposal's claims.
std::map<std::string, std::string> agents_of(const ccs::Proposal& p) {
  std::map<std::string, std::string> out;
  for (const ccs::Claim& c : p.claims) out[c.task] = c.agent;
  return out;
}

// Plan consensus over DDS (the vehicles' default) on Figure 5: every epoch the vehicles
// decided is the best of the proposals that its members' start states give (recomputed
// here, as every proposer computes them: docs/CCS.md), and every task is done, once, by
// the vehicle the last decided proposal that holds it gives it. (The vehicles circle
// while they wait for the Task_State, so their poses when they first plan depend on when
// the engine starts: the allocation is checked against their start states, not against
// an in-process run from other poses.) The engine is started once the vehicles have
// heard each other (else the first to hear the Task_State plans alone: docs/DDS.md).
TEST(DdsProcesses, PlanConsensusOverDdsFliesFig5AsTheProposalsOfItsStartStatesSay) {
  World w(8);
  SourceManager sources;
  Diagnostics diags;
  const auto document = frontend::load(sources, example("fig5-constrained-concurrency.xml"), diags);
  ASSERT_TRUE(document);
  const auto centre =
      sim_runner::centre_of_points(std::get<ast::MclDocument>(document->body));
  ASSERT_TRUE(centre);
  for (const sim_runner::VehicleSpec& v : sim_runner::default_fleet(*centre, 2, std::nullopt)) {
    w.vehicle({v.id, v.position.lat, v.position.lon, v.yaw_degrees},
              {"--alt", fmt::format("{}", v.position.alt)});
  }
  std::string error;
  const auto watch = EpochWatch::open(w.domain(), localhost_config(), error);
  ASSERT_TRUE(watch) << error;
  PlanWatch plans(w.domain(), sim::LocalFrame(centre->lat, centre->lon, 0));
  ASSERT_TRUE(wait_until([&] { return watch->share_an_epoch({"uav1", "uav2"}); }));
  w.engine(example("fig5-constrained-concurrency.xml"));
  std::optional<int> code;
  wait_until([&] {
    plans.poll();
    return (code = w.engine_process().poll()).has_value();
  });
  const auto h = w.history();
  std::string events;
  for (const auto& e : h) {
    events += fmt::format("{} {} -> {} {}\n", e.time, e.task, ir::to_string(e.to), e.agent);
  }
  ASSERT_EQ(code, 0) << w.log("engine") << w.log("uav1") << w.log("uav2") << events;

  const ccs::DubinsCostModel model;
  std::map<std::string, std::string> planned;  // task -> agent, of the last decided epoch
  std::set<std::string> checked;
  for (const PlanWatch::EpochSeen& e : plans.decided()) {
    if (!std::all_of(e.states.begin(), e.states.end(), [](const auto& s) { return s.has_value(); })) {
      continue;  // a start state this listener missed (best-effort samples)
    }
    std::vector<ccs::StartState> states;
    for (const auto& s : e.states) states.push_back(*s);
    std::optional<ccs::Proposal> best;
    for (int rank = 0; rank < static_cast<int>(std::min<std::size_t>(3, states.size())); ++rank) {
      ccs::Proposal p = ccs::propose(e.epoch, states, plans.book(), model, rank);
      if (!best || ccs::proposal_before(p, *best)) best = std::move(p);
    }
    ASSERT_TRUE(best);
    EXPECT_EQ(agents_of(*e.decided), agents_of(*best)) << "epoch " << e.epoch->number;
    // Each proposer plans in its own local frame, this listener in another: ~1e-5 apart.
    EXPECT_NEAR(e.decided->makespan, best->makespan, 1e-4 * best->makespan);
    for (const auto& [task, agent] : agents_of(*e.decided)) {
      planned[task] = agent;
      checked.insert(task);
    }
  }
  for (const char* task : {"1", "2", "3", "4"}) {
    const TaskLog t = of(h, task);
    ASSERT_EQ(t.count(TaskStatus::Done), 1) << task;
    EXPECT_EQ(w.flown(task), 1) << task;
    ASSERT_TRUE(checked.contains(task)) << "no decided epoch with task " << task << " was seen";
    EXPECT_EQ(t.agent_of(TaskStatus::Done), planned.at(task)) << "task " << task << "\n" << events;
  }
  EXPECT_NE(of(h, "1").agent_of(TaskStatus::Done), of(h, "2").agent_of(TaskStatus::Done));
  // Each log names the Task_State's one writer once, and the open tasks as they change
  // (what a hang's fleet.log needs to show: docs/DDS.md, "Allocators").
  for (const char* v : {"uav1", "uav2"}) {
    const std::string log = w.log(v);
    const std::string writer = fmt::format("{}: reads the Task_State of writer ", v);
    const std::size_t first = log.find(writer);
    ASSERT_NE(first, std::string::npos) << log;
    EXPECT_EQ(log.find(writer, first + 1), std::string::npos) << log;
    EXPECT_EQ(log.find("another writer"), std::string::npos) << log;
    EXPECT_TRUE(w.logged(v, fmt::format("{}: open tasks (", v))) << log;
  }
}

}  // namespace
}  // namespace csl::dds
