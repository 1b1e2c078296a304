// State documents: round trips, validity against csl-state.dtd, and errors.
#include <gtest/gtest.h>

#include "frontend/xml/state_xml.h"
#include "xml_test_support.h"

namespace csl::frontend::testing {
namespace {

template <typename State, typename Read>
std::optional<State> read_state_text(Read read, const std::string& text, Diagnostics& d) {
  SourceManager sources;
  SourceId id = sources.add("state.xml", text);
  return read(sources, id, d);
}

ir::TaskState sample_tasks() {
  ir::TaskState state;
  state.agent_id = "publisher";
  state.send_time = 12.25;
  ir::TaskRecord open;
  open.id = "352";
  open.mission = "7";
  open.creation_time = 0;
  open.status = ir::TaskStatus::Todo;
  open.status_time = 0;
  ast::Primitive visit;
  visit.points.push_back(ast::Point{35.7163, -120.7679, 100.0, {}});
  open.definition = visit;
  ir::TaskRecord assigned;
  assigned.id = "a&b";
  assigned.mission = "patrol";
  assigned.creation_time = 1.5;
  assigned.status = ir::TaskStatus::Assigned;
  assigned.status_time = 3;
  assigned.agent_id = "uav-1";
  assigned.step = 0;
  assigned.cost = 1234.5;
  state.tasks = {open, assigned};
  return state;
}

TEST(TaskStateXml, WritesCanonicalValidText) {
  std::string text = write_task_state(sample_tasks());
  EXPECT_EQ(text,
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
            "<Task_State agent_ID=\"publisher\" send_time=\"12.25\">\n"
            "  <TASK id=\"352\" mid=\"7\" creation_time=\"0\" status=\"todo\" status_time=\"0\">\n"
            "    <TRAVEL DIMENSION=\"0\" REFERENCE=\"INERTIAL\">\n"
            "      <POINT LAT=\"35.7163\" LON=\"-120.7679\" ALT=\"100\"/>\n"
            "    </TRAVEL>\n"
            "  </TASK>\n"
            "  <TASK id=\"a&amp;b\" mid=\"patrol\" creation_time=\"1.5\" status=\"assigned\" "
            "status_time=\"3\" agent_ID=\"uav-1\" step=\"0\" cost=\"1234.5\"/>\n"
            "</Task_State>\n");
  EXPECT_EQ(xmllint_errors(text, "csl-state.dtd"), std::string{});
}

TEST(TaskStateXml, RoundTrip) {
  std::string text = write_task_state(sample_tasks());
  Diagnostics d;
  auto back = read_state_text<ir::TaskState>(read_task_state, text, d);
  ASSERT_TRUE(back);
  EXPECT_FALSE(d.has_errors());
  EXPECT_EQ(back->agent_id, "publisher");
  ASSERT_EQ(back->tasks.size(), 2u);
  EXPECT_EQ(back->tasks[1].id, "a&b");
  EXPECT_EQ(back->tasks[1].step, 0);
  EXPECT_EQ(back->tasks[0].step, -1);
  EXPECT_EQ(back->tasks[0].agent_id, "");
  ASSERT_TRUE(back->tasks[0].definition);
  EXPECT_EQ(back->tasks[0].definition->points[0].alt, 100);
  EXPECT_FALSE(back->tasks[1].definition);
  EXPECT_EQ(write_task_state(*back), text);
}

TEST(TaskStateXml, Errors) {
  Diagnostics d;
  auto bad = read_state_text<ir::TaskState>(
      read_task_state,
      "<Task_State agent_ID='x'>\n<TASK id='1' mid='m' creation_time='0' status='running' "
      "status_time='0' step='1.5'/>\n<TASK id='2'/></Task_State>",
      d);
  EXPECT_FALSE(bad);
  std::vector<std::string> messages;
  for (const auto& diagnostic : d.all()) {
    messages.push_back(std::to_string(diagnostic.location.line) + ": " + diagnostic.message);
  }
  EXPECT_EQ(messages,
            (std::vector<std::string>{
                "1: <Task_State> is missing required attribute 'send_time'",
                "2: status=\"running\" is not a task status; expected one of todo, assigned, "
                "done, cancelled",
                "2: step=\"1.5\" on <TASK> is not an integer",
                "3: <TASK> is missing required attribute 'mid'",
                "3: <TASK> is missing required attribute 'creation_time'",
                "3: <TASK> is missing required attribute 'status'",
                "3: <TASK> is missing required attribute 'status_time'"}));
  Diagnostics wrong_root;
  EXPECT_FALSE(read_state_text<ir::TaskState>(read_task_state, "<Token_State/>", wrong_root));
  ASSERT_EQ(wrong_root.all().size(), 1u);
  EXPECT_EQ(wrong_root.all()[0].message,
            "the root element <Token_State> is not a Task_State document; expected <Task_State>");
  Diagnostics bomb;
  EXPECT_FALSE(read_state_text<ir::TaskState>(
      read_task_state, "<!DOCTYPE Task_State [<!ENTITY a 'b'>]><Task_State/>", bomb));
  EXPECT_NE(bomb.all().at(0).message.find("declares entity 'a'"), std::string::npos);
}

TEST(ResourceStateXml, RoundTripAllAttributes) {
  ir::ResourceState state;
  state.agent_id = "uav-2";
  state.send_time = 4;
  ir::ResourceRecord full;
  full.agent_id = "uav-2";
  full.task_id = "352";
  full.status = ir::ResourceStatus::Assigned;
  full.status_time = 3.5;
  full.lat = 35.7;
  full.lon = -120.7;
  full.alt = 120;
  full.pitch = 1;
  full.roll = -2;
  full.yaw = 270;
  full.velocity = 22.5;
  full.fuel_level = 0.8;
  full.battery_level = 0.9;
  full.error_message = "GPS \"weak\" <5 sats>";
  ir::ResourceRecord idle;
  idle.agent_id = "uav-3";
  state.resources = {full, idle};
  std::string text = write_resource_state(state);
  EXPECT_EQ(xmllint_errors(text, "csl-state.dtd"), std::string{}) << text;
  EXPECT_NE(text.find("<RESOURCE agent_id=\"uav-3\" status=\"idle\" status_time=\"0\" lat=\"0\" "
                      "lon=\"0\" alt=\"0\"/>"),
            std::string::npos)
      << text;
  Diagnostics d;
  auto back = read_state_text<ir::ResourceState>(read_resource_state, text, d);
  ASSERT_TRUE(back);
  ASSERT_EQ(back->resources.size(), 2u);
  EXPECT_EQ(back->resources[0].error_message, full.error_message);
  EXPECT_EQ(back->resources[0].yaw, 270);
  EXPECT_FALSE(back->resources[1].task_id);
  EXPECT_EQ(write_resource_state(*back), text);
}

TEST(ResourceStateXml, Errors) {
  Diagnostics d;
  EXPECT_FALSE(read_state_text<ir::ResourceState>(
      read_resource_state,
      "<Resource_State agent_ID='a' send_time='0'><RESOURCE agent_id='u' status='busy' "
      "status_time='0' lat='x' lon='0' alt='0' colour='red'/></Resource_State>",
      d));
  std::vector<std::string> messages;
  for (const auto& diagnostic : d.all()) messages.push_back(diagnostic.message);
  EXPECT_EQ(messages, (std::vector<std::string>{
                          "unknown attribute 'colour' on <RESOURCE>; allowed: agent_id, task_id, "
                          "status, status_time, lat, lon, alt, pitch, roll, yaw, velocity, "
                          "fuel_level, battery_level, error_message",
                          "status=\"busy\" is not a resource status; expected one of idle, assigned",
                          "lat=\"x\" on <RESOURCE> is not a number"}));
}

// No NaN, no position off the globe, no unnamed or repeated agent enters the state: every
// number of a RESOURCE in its range (ir/state_vocabulary.h), each error at its attribute.
TEST(ResourceStateXml, RefusesNumbersOutOfRangeAtTheirAttribute) {
  Diagnostics d;
  EXPECT_FALSE(read_state_text<ir::ResourceState>(
      read_resource_state,
      "<Resource_State agent_ID='a' send_time='0'>\n"
      "<RESOURCE agent_id='u' status='idle' status_time='0' lat='91' lon='-180.5' alt='1e9'\n"
      "  yaw='720' velocity='-1' battery_level='101'/>\n"
      "<RESOURCE agent_id='' status='idle' status_time='0' lat='0' lon='0' alt='0'/>\n"
      "<RESOURCE agent_id='u' status='idle' status_time='0' lat='0' lon='0' alt='0'/>\n"
      "</Resource_State>",
      d));
  std::vector<std::string> messages;
  for (const auto& diagnostic : d.all()) {
    messages.push_back(std::to_string(diagnostic.location.line) + ":" +
                       std::to_string(diagnostic.location.column) + " " + diagnostic.message);
  }
  EXPECT_EQ(messages,
            (std::vector<std::string>{
                "2:54 lat=91 on <RESOURCE> is out of range; it must be in [-90, 90]",
                "2:63 lon=-180.5 on <RESOURCE> is out of range; it must be in [-180, 180]",
                "2:76 alt=1000000000 on <RESOURCE> is out of range; it must be in [-1000, 100000]",
                "3:3 yaw=720 on <RESOURCE> is out of range; it must be in [-360, 360]",
                "3:13 velocity=-1 on <RESOURCE> is out of range; it must be in [0, 1000]",
                "3:27 battery_level=101 on <RESOURCE> is out of range; it must be in [0, 100]",
                "4:11 agent_id on <RESOURCE> is empty",
                "5:1 agent_id 'u' has a RESOURCE already (line 2); one RESOURCE per agent"}));
}

TEST(TokenStateXml, RoundTrip) {
  ir::TokenState state;
  state.tokens = {{"7", "352"}, {"patrol", "t9"}};
  std::string text = write_token_state(state);
  EXPECT_EQ(text,
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
            "<Token_State>\n"
            "  <TOKEN mid=\"7\" id=\"352\"/>\n"
            "  <TOKEN mid=\"patrol\" id=\"t9\"/>\n"
            "</Token_State>\n");
  EXPECT_EQ(xmllint_errors(text, "csl-state.dtd"), std::string{});
  Diagnostics d;
  auto back = read_state_text<ir::TokenState>(read_token_state, text, d);
  ASSERT_TRUE(back);
  EXPECT_EQ(write_token_state(*back), text);
  EXPECT_EQ(write_token_state({}), "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<Token_State/>\n");
  Diagnostics bad;
  EXPECT_FALSE(read_state_text<ir::TokenState>(read_token_state,
                                               "<Token_State><TOKEN mid='m'/><TASK/></Token_State>",
                                               bad));
  EXPECT_EQ(bad.error_count(), 2u);
}

}  // namespace
}  // namespace csl::frontend::testing
