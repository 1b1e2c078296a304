#include "sim/fleet/kml.h"

#include <gtest/gtest.h>
#include <libxml/parser.h>
#include <libxml/tree.h>

#include <memory>
#include <string>

#include "sim/fleet/fleet.h"
#include "tests/common/xml_query.h"

namespace csl::sim {
namespace {

using test::count_elements;
using Doc = test::XmlDoc;

Doc parse(const std::string& text) { return test::parse_xml(text, "test.kml"); }

ir::TaskRecord record(std::string id, ir::TaskStatus status, ir::Behavior behavior, int dim, int points) {
  ir::TaskRecord r;
  r.id = std::move(id);
  r.mission = "m<&>\"1\"";  // must be escaped
  r.status = status;
  ast::Primitive p;
  p.behavior = behavior;
  p.dimension = dim;
  for (int i = 0; i < points; ++i) p.points.push_back({35.7 + 0.01 * i, -120.7 + 0.01 * (i % 2), 100.0, {}});
  r.definition = p;
  return r;
}

TEST(Kml, WellFormedWithTracksAndEveryPrimitive) {
  Fleet fleet(LocalFrame(35.7, -120.7));
  fleet.join("uav&1", {Vec2(0, 0), 0});
  fleet.join("uav2", {Vec2(500, 0), 1});
  for (int i = 0; i < 30; ++i) fleet.step(1);
  ir::TaskState state;
  using ir::Behavior;
  using ir::TaskStatus;
  state.tasks = {record("t1", TaskStatus::Todo, Behavior::Travel, 0, 1),
                 record("t2", TaskStatus::Assigned, Behavior::Travel, 1, 3),
                 record("t3", TaskStatus::Done, Behavior::Travel, 2, 4),
                 record("t4", TaskStatus::Cancelled, Behavior::Track, 0, 1),
                 record("t5", TaskStatus::Todo, Behavior::Track, 1, 2),
                 record("t6", TaskStatus::Assigned, Behavior::Track, 2, 3)};
  ir::TaskRecord no_definition;
  no_definition.id = "t7";
  state.tasks.push_back(no_definition);
  const std::string kml = write_kml(kml_tracks(fleet), kml_tasks(state), "run <1>");
  const Doc doc = parse(kml);
  ASSERT_NE(doc, nullptr) << kml;
  xmlNode* root = xmlDocGetRootElement(doc.get());
  EXPECT_STREQ(reinterpret_cast<const char*>(root->name), "kml");
  EXPECT_EQ(count_elements(root, "Placemark"), 8);  // 2 tracks + 6 drawable tasks
  EXPECT_EQ(count_elements(root, "Point"), 2);
  EXPECT_EQ(count_elements(root, "LineString"), 4);
  EXPECT_EQ(count_elements(root, "Polygon"), 2);
  EXPECT_EQ(count_elements(root, "Style"), 5);
  EXPECT_NE(kml.find("#task-done"), std::string::npos);
  EXPECT_NE(kml.find("uav&amp;1"), std::string::npos);
  EXPECT_EQ(kml.find("m<&>"), std::string::npos);
}

TEST(Kml, EmptyDocumentIsWellFormed) {
  const Doc doc = parse(write_kml({}, {}));
  EXPECT_NE(doc, nullptr);
}

}  // namespace
}  // namespace csl::sim
