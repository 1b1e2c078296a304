// Two cslvehicle processes with one vehicle id on a domain (docs/DDS.md, "One process per
// vehicle id"): the one started later stops with a clear error and exit 3, and a vehicle
// restarted after kill -9 is not stopped by its former self's late samples. As in
// dds_process_test.cpp: its own DDS domain, --speed 40, bounded waits on conditions, every
// process killed at the end.
#include <gtest/gtest.h>
#include <fmt/format.h>
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "dds/codec.h"
#include "dds/config.h"
#include "dds/duplicate_watch.h"
#include "dds/endpoint.h"
#include "dds/topics.h"
#include "sim/geometry/local_frame.h"
#include "tests/dds/process_world.h"

namespace csl::dds {
namespace {

using namespace process_test;

// A listener in the test's process: every vehicle process's protocol messages (a process
// told from another of the same id by its incarnation: dds/duplicate_watch.h) and the
// vehicles' reports, as the engine's reader keeps them; and a writer of protocol messages
// (to replay what a process that is gone sent).
class Listener {
 public:
  struct Heard {
    AgentWire latest;
    Clock::time_point first, last;
  };
  explicit Listener(int domain) : frame_(kUav1.lat, kUav1.lon, 0) {
    std::string error;
    participant_ = Participant::open(domain, localhost_config(), error);
    EXPECT_TRUE(participant_) << error;
    if (!participant_) return;
    Qos every = agent_message_qos();  // every message, not the latest of each id
    dds_qset_history(every.get(), DDS_HISTORY_KEEP_LAST, 256);
    messages_ = Reader<AgentMessageMsg>::open(*participant_, kAgentMessageType,
                                              kAgentMessageTopic, every, error);
    reports_ = Reader<TaskReportMsg>::open(*participant_, kTaskReportType, kTaskReportTopic,
                                           task_report_qos(kDefaultLeaseSeconds), error);
    // The writer in a participant of its own (in the domain made above): its topic's
    // history is the vehicles' (KEEP_LAST 1), not the reader's above.
    replay_participant_ = Participant::open(domain, "", error);
    if (replay_participant_) {
      writer_ = Writer<AgentMessageMsg>::open(*replay_participant_, kAgentMessageType,
                                              kAgentMessageTopic, agent_message_qos(), error);
    }
    EXPECT_TRUE(messages_ && writer_ && reports_) << error;
  }
  void poll() {
    if (!messages_) return;
    const auto now = Clock::now();
    messages_->take([&](const AgentMessageMsg& msg, const dds_sample_info_t& info) {
      if (!info.valid_data) return;
      AgentWire wire = decode(msg, frame_);
      const auto key = std::pair(wire.message.sender, wire.incarnation);
      auto [it, added] = heard_.try_emplace(key, Heard{wire, now, now});
      it->second.latest = std::move(wire);
      it->second.last = now;
    });
  }
  // The processes heard with this id, the one started first first.
  [[nodiscard]] std::vector<Incarnation> incarnations(const std::string& id) const {
    std::vector<Incarnation> out;
    for (const auto& [key, h] : heard_) {
      if (key.first == id) out.push_back(key.second);
    }
    return out;
  }
  [[nodiscard]] const Heard* heard(const std::string& id, const Incarnation& incarnation) const {
    const auto it = heard_.find(std::pair(id, incarnation));
    return it == heard_.end() ? nullptr : &it->second;
  }
  // Whether the process was heard over at least `seconds` after `since`.
  [[nodiscard]] bool heard_for(const std::string& id, const Incarnation& incarnation,
                               Clock::time_point since, double seconds) const {
    const Heard* h = heard(id, incarnation);
    return h != nullptr && h->last - since >= std::chrono::duration<double>(seconds);
  }
  // The latest report of `id` the reader keeps (as the engine's reader does), and its
  // sample info (instance state, generation counts).
  [[nodiscard]] std::optional<std::pair<TaskReport, dds_sample_info_t>> report(
      const std::string& id) {
    std::optional<std::pair<TaskReport, dds_sample_info_t>> out;
    if (!reports_) return out;
    reports_->read([&](const TaskReportMsg& msg, const dds_sample_info_t& info) {
      if (info.valid_data && str(msg.vehicle_id) == id) out = std::pair(decode(msg), info);
    });
    return out;
  }
  // Writes `wire` `times` times at once, as late samples of a process that is gone.
  void replay(const AgentWire& wire, int times) {
    for (int i = 0; i < times; ++i) {
      OwnedSample<AgentMessageMsg> sample(kAgentMessageType);
      encode(wire, frame_, *sample);
      writer_->write(sample.value());
    }
  }
  // The readers of the protocol messages this writer has matched.
  [[nodiscard]] std::set<dds_instance_handle_t> matched_readers() const {
    std::vector<dds_instance_handle_t> handles(256);
    const dds_return_t n = dds_get_matched_subscriptions(
        writer_->get(), handles.data(), handles.size());
    std::set<dds_instance_handle_t> out;
    for (dds_return_t i = 0; i < std::min<dds_return_t>(n, 256); ++i) {
      out.insert(handles[static_cast<std::size_t>(i)]);
    }
    return out;
  }

 private:
  sim::LocalFrame frame_;
  std::optional<Participant> participant_;
  std::optional<Reader<AgentMessageMsg>> messages_;
  std::optional<Reader<TaskReportMsg>> reports_;
  std::optional<Participant> replay_participant_;  // deleted before participant_
  std::optional<Writer<AgentMessageMsg>> writer_;
  std::map<std::pair<std::string, Incarnation>, Heard> heard_;
};

// Two processes with one vehicle id on one domain (docs/DDS.md, "One process per vehicle
// id"): the one started later stops with exit 3 and one line on stderr, within the
// confirm time (0.5 s) and discovery; the first goes on, and the latest report of the id
// is its own, its instance never seen not alive (the engine would have taken its tasks
// back). A peer hears both meanwhile and goes on.
TEST(DdsProcesses, ASecondVehicleWithTheSameIdStopsWithAClearError) {
  World w(14);
  Listener listen(w.domain());
  Child& peer = w.vehicle(kUav1);
  Child& first = w.vehicle(kUav2);
  ASSERT_TRUE(wait_until([&] {
    listen.poll();
    return listen.incarnations("uav2").size() == 1 && !listen.incarnations("uav1").empty();
  })) << w.log("uav2");
  const Incarnation first_one = listen.incarnations("uav2").front();
  const auto started = Clock::now();
  Child& second = w.vehicle(kUav2, {}, "uav2-second");
  std::optional<int> code;
  ASSERT_TRUE(wait_until([&] {
    listen.poll();
    return (code = second.poll()).has_value();
  })) << w.log("uav2-second");
  const auto ended = Clock::now();
  const double took = std::chrono::duration<double>(ended - started).count();
  EXPECT_EQ(*code, 3) << w.log("uav2-second");
  EXPECT_LT(took, 10.0) << "0.5 s of confirmation and discovery (on a loaded machine)";
  const std::string expected = fmt::format(
      "cslvehicle: another vehicle process uses the id 'uav2' on domain {} (started ", w.domain());
  EXPECT_NE(w.log("uav2-second").find(expected), std::string::npos) << w.log("uav2-second");
  EXPECT_NE(w.log("uav2-second").find(" s before this one); this one stops\n"), std::string::npos)
      << w.log("uav2-second");
  // The second did write (the peers heard two processes of uav2), and started later.
  const auto heard = listen.incarnations("uav2");
  ASSERT_EQ(heard.size(), 2u) << w.log("uav2-second");
  EXPECT_EQ(heard.front(), first_one);
  // The first and the peer go on: heard after the second ended, and still running.
  ASSERT_TRUE(wait_until([&] {
    listen.poll();
    return listen.heard_for("uav2", first_one, ended, 0.5) &&
           listen.heard_for("uav1", listen.incarnations("uav1").front(), ended, 0.5);
  }));
  EXPECT_FALSE(first.poll().has_value()) << w.log("uav2");
  EXPECT_FALSE(peer.poll().has_value()) << w.log("uav1");
  const auto report = listen.report("uav2");
  ASSERT_TRUE(report);
  EXPECT_EQ(report->first.incarnation, first_one) << "the latest report is the first's";
  EXPECT_EQ(report->second.instance_state, DDS_IST_ALIVE);
  EXPECT_EQ(report->second.disposed_generation_count, 0u) << "the second's end disposed it";
  EXPECT_EQ(report->second.no_writers_generation_count, 0u);
  EXPECT_EQ(w.log("uav2").find("another vehicle process"), std::string::npos) << w.log("uav2");
}

// A vehicle killed with SIGKILL and started again at once (docs/CCS.md, "Network and
// membership": Restart) is not stopped by late samples of its former self, which started
// earlier (docs/DDS.md, "One process per vehicle id"): replayed here as a burst, once the
// new process's reader has matched, they span no time. It shares an epoch with its peer
// again and runs on.
TEST(DdsProcesses, AVehicleRestartedAfterKillMinus9IsNotStoppedByLateSamplesOfItsFormerSelf) {
  World w(15);
  Listener listen(w.domain());
  w.vehicle(kUav2);
  w.vehicle(kUav1);
  ASSERT_TRUE(wait_until([&] {
    listen.poll();
    return !listen.incarnations("uav1").empty() && !listen.incarnations("uav2").empty();
  })) << w.log("uav1");
  const Incarnation former = listen.incarnations("uav1").front();
  const std::set<dds_instance_handle_t> before = listen.matched_readers();
  w.vehicle_process("uav1").kill(SIGKILL);
  EXPECT_EQ(w.vehicle_process("uav1").wait(), 128 + SIGKILL);
  Child& restarted = w.vehicle(kUav1, {}, "uav1-restarted");
  ASSERT_TRUE(wait_until([&] {
    const auto now = listen.matched_readers();
    return std::any_of(now.begin(), now.end(), [&](auto h) { return !before.contains(h); });
  })) << w.log("uav1-restarted");
  listen.poll();
  listen.replay(listen.heard("uav1", former)->latest, 3);
  const auto replayed = Clock::now();
  ASSERT_TRUE(wait_until([&] {
    if (restarted.poll().has_value()) return true;  // stopped: said below
    listen.poll();
    const auto heard = listen.incarnations("uav1");
    if (heard.size() != 2 || !listen.heard_for("uav1", heard.back(), replayed, 1.0)) return false;
    const ccs::Epoch& epoch = *listen.heard("uav1", heard.back())->latest.message.epoch;
    return epoch.members == std::vector<std::string>{"uav1", "uav2"};
  })) << w.log("uav1-restarted");
  EXPECT_GT(listen.incarnations("uav1").back(), former);
  EXPECT_FALSE(restarted.poll().has_value()) << w.log("uav1-restarted");
  EXPECT_EQ(w.log("uav1-restarted").find("another vehicle process"), std::string::npos)
      << w.log("uav1-restarted");
}

}  // namespace
}  // namespace csl::dds
