// The codecs between the CSL records and the DDS messages, and the shipped configuration.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "dds/codec.h"
#include "dds/config.h"
#include "dds/signal_message.h"
#include "dds/signal_reader.h"
#include "ir/vocabulary.h"

namespace csl::dds {
namespace {

TEST(DdsCodec, TaskStateRoundTripsWithItsDefinitions) {
  ir::TaskState state{"publisher", 12.5, {}};
  ir::TaskRecord a;
  a.id = "1";
  a.mission = "Border";
  a.status = ir::TaskStatus::Assigned;
  a.agent_id = "uav1";
  a.step = 0;
  a.cost = 812.5;
  ast::Primitive p;
  p.behavior = ir::Behavior::Travel;
  p.dimension = 1;
  p.width = 50;
  ast::Point p0;
  p0.lat = 35.7;
  p0.lon = -120.7;
  p0.alt = 100;
  ast::Point p1;
  p1.lat = 35.71;
  p1.lon = -120.69;
  p.points = {p0, p1};
  a.definition = p;
  ir::TaskRecord b;
  b.id = "2";
  b.status = ir::TaskStatus::Done;
  state.tasks = {a, b};
  OwnedSample<TaskStateMsg> sample(kTaskStateType);
  encode(state, *sample);
  const ir::TaskState back = decode(sample.value());
  ASSERT_EQ(back.tasks.size(), 2u);
  EXPECT_EQ(back.send_time, 12.5);
  EXPECT_EQ(back.tasks[0].agent_id, "uav1");
  EXPECT_EQ(back.tasks[0].cost, 812.5);
  ASSERT_TRUE(back.tasks[0].definition);
  EXPECT_EQ(back.tasks[0].definition->points.size(), 2u);
  EXPECT_EQ(back.tasks[0].definition->width, 50);
  EXPECT_FALSE(back.tasks[0].definition->radius);
  EXPECT_EQ(back.tasks[0].definition->points[1].lon, -120.69);
  EXPECT_EQ(back.tasks[1].status, ir::TaskStatus::Done);
  EXPECT_FALSE(back.tasks[1].definition);
}

TEST(DdsCodec, AgentMessageCarriesTheEpochClaimsBidsAndWhatTheSenderFlies) {
  AgentWire w;
  w.message.sender = "uav2";
  w.message.epoch = std::make_shared<const ccs::Epoch>(ccs::Epoch{3, {"uav1", "uav2"}, {"1", "2"}});
  w.message.claims = std::make_shared<const ccs::ClaimList>(
      ccs::ClaimList{{ccs::Claim{"1", "uav1", 40.0, 0}}, false, {}});
  w.message.bids = {ccs::Bid{"uav2", "2", 55.0}};
  w.flying = "4";
  w.done = {"3"};
  OwnedSample<AgentMessageMsg> sample(kAgentMessageType);
  const sim::LocalFrame frame(35.69, -120.79);
  encode(w, frame, *sample);
  const AgentWire back = decode(sample.value(), frame);
  EXPECT_EQ(*back.message.epoch, *w.message.epoch);
  ASSERT_EQ(back.message.claims->claims.size(), 1u);
  EXPECT_EQ(back.message.claims->claims[0].agent, "uav1");
  ASSERT_EQ(back.message.bids.size(), 1u);
  EXPECT_EQ(back.message.bids[0].bid, 55.0);
  EXPECT_EQ(back.flying, "4");
  EXPECT_EQ(back.done, std::vector<std::string>{"3"});
}

// Plan consensus over DDS: the sender's start state (in its own frame) arrives in the
// receiver's frame at the same place, with the best proposal (of the message's epoch)
// and the proposers it covers.
TEST(DdsCodec, AgentMessageCarriesPlanConsensusStartStateAndProposalAcrossFrames) {
  const sim::LocalFrame sender(35.69, -120.79);
  const sim::LocalFrame receiver(35.70, -120.80);
  AgentWire w;
  w.message.sender = "uav2";
  w.message.epoch = std::make_shared<const ccs::Epoch>(ccs::Epoch{3, {"uav1", "uav2"}, {"1", "2"}});
  w.message.member_index = 1;
  w.message.start.pose = sim::Pose{sim::Vec2(500, -200), 0.5};
  w.message.start.speed = 18;
  w.message.start.turn_radius = 90;
  w.message.start.started = true;
  w.message.start.started_end = sim::Pose{sim::Vec2(900, 100), 1.0};
  w.message.start.busy_seconds = 12.5;
  w.message.start.closed = true;
  w.message.best = std::make_shared<const ccs::Proposal>(ccs::Proposal{
      w.message.epoch, 2, 140.0, 2600.0,
      {ccs::Claim{"1", "uav1", 70.0, 0}, ccs::Claim{"2", "uav2", 140.0, 0}}});
  w.message.proposals_seen = 0b101;
  OwnedSample<AgentMessageMsg> sample(kAgentMessageType);
  encode(w, sender, *sample);
  const AgentWire back = decode(sample.value(), receiver);
  const ccs::AgentMessage& m = back.message;
  EXPECT_EQ(m.member_index, 1);
  const sim::GeoPosition at = sender.to_geo(w.message.start.pose.position);
  const sim::Vec2 expected = receiver.to_local(at.lat, at.lon);
  EXPECT_NEAR(m.start.pose.position.x(), expected.x(), 1e-6);
  EXPECT_NEAR(m.start.pose.position.y(), expected.y(), 1e-6);
  EXPECT_GT((m.start.pose.position - w.message.start.pose.position).norm(), 100.0);
  EXPECT_NEAR(m.start.pose.heading, 0.5, 1e-9);
  EXPECT_EQ(m.start.speed, 18);
  EXPECT_EQ(m.start.turn_radius, 90);
  EXPECT_TRUE(m.start.started);
  EXPECT_NEAR(m.start.started_end.heading, 1.0, 1e-9);
  EXPECT_EQ(m.start.busy_seconds, 12.5);
  EXPECT_TRUE(m.start.closed);
  ASSERT_NE(m.best, nullptr);
  EXPECT_EQ(m.best->epoch, m.epoch);
  EXPECT_EQ(m.best->proposer, 2);
  EXPECT_EQ(m.best->makespan, 140.0);
  EXPECT_EQ(m.best->total_cost, 2600.0);
  ASSERT_EQ(m.best->claims.size(), 2u);
  EXPECT_EQ(m.best->claims[1].agent, "uav2");
  EXPECT_EQ(m.best->claims[1].bid, 140.0);
  EXPECT_EQ(m.proposals_seen, 0b101u);
}

TEST(DdsCodec, AgentMessageWithAMemberIndexNotAtTheSendersNameIsLookedUpByName) {
  const sim::LocalFrame frame(35.69, -120.79);
  AgentWire w;
  w.message.sender = "uav2";
  w.message.epoch = std::make_shared<const ccs::Epoch>(ccs::Epoch{3, {"uav1", "uav2"}, {"1"}});
  w.message.member_index = 0;  // uav1's
  OwnedSample<AgentMessageMsg> sample(kAgentMessageType);
  encode(w, frame, *sample);
  EXPECT_EQ(decode(sample.value(), frame).message.member_index, -1);
  EXPECT_EQ(decode(sample.value(), frame).message.best, nullptr);
}

// A one-way link (docs/CCS.md, "Network and membership"): whom the sender lacks, and its
// relays with the relayed member's start state (across frames) and flights.
TEST(DdsCodec, AgentMessageCarriesWhomTheSenderLacksAndItsRelaysWithTheirFlights) {
  const sim::LocalFrame sender(35.69, -120.79);
  const sim::LocalFrame receiver(35.70, -120.80);
  AgentWire w;
  w.message.sender = "uav2";
  w.message.epoch =
      std::make_shared<const ccs::Epoch>(ccs::Epoch{3, {"uav1", "uav2", "uav3"}, {"1", "2"}});
  w.message.member_index = 1;
  ccs::Relay relayed;
  relayed.member_index = 0;
  relayed.age_seconds = 0.75;
  relayed.current_task_seconds = 42;
  relayed.has_start = true;
  relayed.start.pose = sim::Pose{sim::Vec2(500, -200), 0.5};
  relayed.start.speed = 18;
  ccs::Relay bare;
  bare.member_index = 2;
  w.message.links = std::make_shared<const ccs::Links>(ccs::Links{{0b100}, {relayed, bare}});
  w.relayed = {{"1", {"7", "8"}}};  // the second relay's flight: none
  OwnedSample<AgentMessageMsg> sample(kAgentMessageType);
  encode(w, sender, *sample);
  const AgentWire back = decode(sample.value(), receiver);
  ASSERT_NE(back.message.links, nullptr);
  EXPECT_EQ(back.message.links->lacks, std::vector<std::uint64_t>{0b100});
  ASSERT_EQ(back.message.links->relays.size(), 2u);
  const ccs::Relay& r = back.message.links->relays[0];
  EXPECT_EQ(r.member_index, 0);
  EXPECT_EQ(r.age_seconds, 0.75);
  EXPECT_EQ(r.current_task_seconds, 42);
  ASSERT_TRUE(r.has_start);
  EXPECT_EQ(r.start.speed, 18);
  const sim::Vec2 expected = receiver.to_local(sender.to_geo(relayed.start.pose.position).lat,
                                               sender.to_geo(relayed.start.pose.position).lon);
  EXPECT_NEAR(r.start.pose.position.x(), expected.x(), 1e-6);
  EXPECT_FALSE(back.message.links->relays[1].has_start);
  ASSERT_EQ(back.relayed.size(), 2u);
  EXPECT_EQ(back.relayed[0].flying, "1");
  EXPECT_EQ(back.relayed[0].done, (std::vector<std::string>{"7", "8"}));
  EXPECT_TRUE(back.relayed[1].flying.empty());
}

// What does not fit the sender's epoch is not taken: bits past its members, another
// number of words, as many relays as members, or links from a non-member; and a relay
// of the sender itself or with a number not finite and >= 0.
TEST(DdsCodec, AgentMessageLinksThatDoNotFitTheEpochAreDropped) {
  const sim::LocalFrame frame(35.69, -120.79);
  const auto links_of = [&](ccs::Links links, int member_index) {
    AgentWire w;
    w.message.sender = "uav2";
    w.message.epoch = std::make_shared<const ccs::Epoch>(ccs::Epoch{3, {"uav1", "uav2"}, {"1"}});
    w.message.member_index = member_index;
    w.message.links = std::make_shared<const ccs::Links>(std::move(links));
    OwnedSample<AgentMessageMsg> sample(kAgentMessageType);
    encode(w, frame, *sample);
    return decode(sample.value(), frame).message.links;
  };
  EXPECT_NE(links_of({{0b01}, {}}, 1), nullptr);
  EXPECT_EQ(links_of({{0b101}, {}}, 1), nullptr);     // a bit past the two members
  EXPECT_EQ(links_of({{0b01, 0}, {}}, 1), nullptr);   // two words for two members
  EXPECT_EQ(links_of({{}, {ccs::Relay{}, ccs::Relay{}}}, 1), nullptr);  // a relay per member
  EXPECT_EQ(links_of({{0b01}, {}}, -1), nullptr);     // not a member
  ccs::Relay of_itself;  // the sender's own index, then a NaN age: both dropped
  of_itself.member_index = 1;
  ccs::Relay nan_age;
  nan_age.age_seconds = std::numeric_limits<double>::quiet_NaN();
  const auto kept = links_of({{0b01}, {of_itself}}, 1);
  ASSERT_NE(kept, nullptr);
  EXPECT_TRUE(kept->relays.empty());
  const auto nan_kept = links_of({{0b01}, {nan_age}}, 1);
  ASSERT_NE(nan_kept, nullptr);
  EXPECT_TRUE(nan_kept->relays.empty());
}

// Which process sent a message or a report (two may use one id: dds/duplicate_watch.h),
// every bit of both numbers.
TEST(DdsCodec, AgentMessageAndTaskReportCarryTheIncarnationOfTheSendingProcess) {
  const Incarnation incarnation{1'765'880'000'123'456'789, 0xfedc'ba98'7654'3210};
  const sim::LocalFrame frame(35.69, -120.79);
  AgentWire w;
  w.message.sender = "uav2";
  w.message.epoch = std::make_shared<const ccs::Epoch>(ccs::Epoch{3, {"uav2"}, {}});
  w.incarnation = incarnation;
  OwnedSample<AgentMessageMsg> message(kAgentMessageType);
  encode(w, frame, *message);
  EXPECT_EQ(decode(message.value(), frame).incarnation, incarnation);

  TaskReport r{"uav2", 4.5, 3, true, "1", {PlanStep{"1", 0, 500}, PlanStep{"3", 1, 250}}, {"2"},
               incarnation};
  OwnedSample<TaskReportMsg> report(kTaskReportType);
  encode(r, *report);
  const TaskReport back = decode(report.value());
  EXPECT_EQ(back.incarnation, incarnation);
  EXPECT_EQ(back.vehicle, "uav2");
  EXPECT_EQ(back.send_time, 4.5);
  EXPECT_EQ(back.epoch, 3);
  EXPECT_TRUE(back.settled);
  EXPECT_EQ(back.flying, "1");
  ASSERT_EQ(back.plan.size(), 2u);
  EXPECT_EQ(back.plan[1].task, "3");
  EXPECT_EQ(back.plan[1].step, 1);
  EXPECT_EQ(back.plan[1].cost, 250);
  EXPECT_EQ(back.done, std::vector<std::string>{"2"});
}

TEST(DdsCodec, TypesHaveRos2Names) {
  EXPECT_STREQ(kTaskStateType.m_typename, "csl_msgs::msg::dds_::TaskState_");
  EXPECT_STREQ(kResourceStateType.m_typename, "csl_msgs::msg::dds_::ResourceState_");
  EXPECT_STREQ(kSignalType.m_typename, "csl_msgs::msg::dds_::Signal_");
}

TEST(DdsCodec, SignalRoundTripsWithAndWithoutAPoint) {
  for (const SignalWire& in :
       {SignalWire{"truck_seen", true, runtime::GeoPoint{35.708, -120.78}, "uav1", 12.5},
        SignalWire{"truck_seen", false, std::nullopt, "", 3}}) {
    OwnedSample<SignalMsg> sample(kSignalType);
    encode(in, *sample);
    const SignalWire back = decode(sample.value());
    EXPECT_EQ(back.name, in.name);
    EXPECT_EQ(back.value, in.value);
    EXPECT_EQ(back.point, in.point);
    EXPECT_EQ(back.source, in.source);
    EXPECT_EQ(back.send_time, in.send_time);
  }
}

TEST(DdsSignal, ASampleBecomesAnUpdateFromDdsOrDdsColonSource) {
  const SignalWire seen{"truck_seen", true, runtime::GeoPoint{35.708, -120.78}, "uav1", 0};
  EXPECT_EQ(signal_wire_error(seen), std::nullopt);
  const runtime::SignalUpdate update = signal_update_of(seen);
  EXPECT_EQ(update.name, "truck_seen");
  EXPECT_TRUE(update.value);
  EXPECT_EQ(update.point, seen.point);
  EXPECT_EQ(update.source, "dds:uav1");
  EXPECT_EQ(signal_update_of({"truck_seen", false, std::nullopt, "", 0}).source, "dds");
}

TEST(DdsSignal, RefusesWhatTheFolderAndTheServerRefuseAndOverlongStrings) {
  const double nan = std::nan(""), inf = std::numeric_limits<double>::infinity();
  const auto error = [](SignalWire w) { return signal_wire_error(w).value_or("accepted"); };
  EXPECT_EQ(error({"truck_seen", true, runtime::GeoPoint{nan, 0}, "", 0}),
            "signal 'truck_seen': lat nan is not a latitude in [-90, 90]");
  EXPECT_EQ(error({"truck_seen", true, runtime::GeoPoint{0, inf}, "", 0}),
            "signal 'truck_seen': lon inf is not a longitude in [-180, 180]");
  EXPECT_EQ(error({"truck_seen", true, runtime::GeoPoint{90.5, 0}, "", 0}),
            "signal 'truck_seen': lat 90.5 is not a latitude in [-90, 90]");
  EXPECT_EQ(error({"truck seen", true, std::nullopt, "", 0}),
            "'truck seen' is not a signal name (a letter or '_', then letters, digits and '_')");
  EXPECT_EQ(error({std::string(kMaxSignalNameBytes + 1, 'a'), true, std::nullopt, "", 0}),
            "the name '" + std::string(40, 'a') + "...' is longer than 256 bytes");
  EXPECT_EQ(error({"truck_seen", true, std::nullopt, "uav 1\n", 0}),
            "signal 'truck_seen': the source 'uav 1?' is not at most 64 letters, digits, '_', "
            "'-' and '.'");
  EXPECT_NE(error({"truck_seen", true, std::nullopt, std::string(kMaxSignalSourceBytes + 1, 'u'), 0}),
            "accepted");
  EXPECT_EQ(error({"truck_seen", true, std::nullopt, std::string(kMaxSignalSourceBytes, 'u'), 0}),
            "accepted");
  // Without has_point the coordinates are not read.
  OwnedSample<SignalMsg> sample(kSignalType);
  encode(SignalWire{"truck_seen", true, std::nullopt, "", 0}, *sample);
  sample->lat = nan;
  EXPECT_EQ(signal_wire_error(decode(sample.value())), std::nullopt);
}

TEST(DdsSignal, TheJournalKeyListsTheLastSampleOfEachWriterAndReadsBack) {
  const std::vector<SignalReader::Taken> taken = {{"0a1b", 17}, {"h2f", -3}};
  const std::string key = SignalReader::key_of(taken);
  EXPECT_EQ(key, "0a1b=17;h2f=-3");
  const auto back = SignalReader::taken_of(key);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[1].writer, "h2f");
  EXPECT_EQ(back[1].stamp, -3);
  // A key that is not one (another source's, damaged) gives nothing to skip.
  EXPECT_TRUE(SignalReader::taken_of("truck.json@12:3:4").empty());
  EXPECT_EQ(SignalReader::taken_of("x=1;=2;y=z;w=3").size(), 2u);
}

TEST(DdsConfig, TheEmbeddedConfigurationIsTheShippedFile) {
  std::ifstream in(std::string(CSL_SOURCE_DIR) + "/dds/cyclonedds-localhost.xml");
  std::ostringstream text;
  text << in.rdbuf();
  EXPECT_EQ(localhost_config(), text.str());
  EXPECT_NE(localhost_config().find("<MaxAutoParticipantIndex>32<"), std::string::npos);
  EXPECT_NE(localhost_config().find("<NetworkInterface name=\"lo\"/>"), std::string::npos);
}

}  // namespace
}  // namespace csl::dds
