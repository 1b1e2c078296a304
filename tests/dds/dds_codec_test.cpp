// The codecs between the CSL records and the DDS messages, and the shipped configuration.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "dds/codec.h"
#include "dds/config.h"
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
  w.message.claims = {ccs::Claim{"1", "uav1", 40.0, 0}};
  w.message.bids = {ccs::Bid{"uav2", "2", 55.0}};
  w.flying = "4";
  w.done = {"3"};
  OwnedSample<AgentMessageMsg> sample(kAgentMessageType);
  const sim::LocalFrame frame(35.69, -120.79);
  encode(w, frame, *sample);
  const AgentWire back = decode(sample.value(), frame);
  EXPECT_EQ(*back.message.epoch, *w.message.epoch);
  ASSERT_EQ(back.message.claims.size(), 1u);
  EXPECT_EQ(back.message.claims[0].agent, "uav1");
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

TEST(DdsCodec, TypesHaveRos2Names) {
  EXPECT_STREQ(kTaskStateType.m_typename, "csl_msgs::msg::dds_::TaskState_");
  EXPECT_STREQ(kResourceStateType.m_typename, "csl_msgs::msg::dds_::ResourceState_");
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
