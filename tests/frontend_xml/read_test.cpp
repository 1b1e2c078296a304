// Reading valid documents: the paper's example as written, composite controllers, RPL
// programs, and the locations on nodes and references.
#include <gtest/gtest.h>

#include "xml_test_support.h"

namespace csl::frontend::testing {
namespace {

TEST(ReadXml, PaperExampleAsWritten) {
  ReadResult r = read_data("paper_example.xml");
  ASSERT_TRUE(r.document) << r.all_messages();
  EXPECT_TRUE(r.diagnostics.all().empty()) << r.all_messages();
  ASSERT_TRUE(r.document->is_mcl());
  const auto& mcl = std::get<ast::MclDocument>(r.document->body);
  ASSERT_EQ(mcl.elements.size(), 2u);

  const auto& mission = std::get<ast::Mission>(mcl.elements[0].node);
  EXPECT_EQ(mission.mid.text, "7");
  ASSERT_TRUE(mission.is_primitive());
  EXPECT_EQ(mission.primitive->behavior, ir::Behavior::Travel);
  EXPECT_EQ(mission.primitive->dimension, 0);
  EXPECT_EQ(mission.primitive->reference, "INERTIAL");
  ASSERT_EQ(mission.primitive->points.size(), 1u);
  EXPECT_DOUBLE_EQ(mission.primitive->points[0].lat, 35.7163);
  EXPECT_DOUBLE_EQ(mission.primitive->points[0].lon, -120.7679);
  EXPECT_FALSE(mission.primitive->points[0].alt);

  const auto& token = std::get<ast::Token>(mcl.elements[1].node);
  EXPECT_EQ(token.mission.text, "7");
  EXPECT_EQ(token.task.text, "352");
}

TEST(ReadXml, LocationsOnEveryNodeAndRef) {
  // One line: every column is distinct, so the columns show the reader pairs each
  // element and attribute with its own start tag.
  ReadResult r = read_data("paper_example.xml");
  ASSERT_TRUE(r.document);
  const auto& mcl = std::get<ast::MclDocument>(r.document->body);
  EXPECT_EQ(mcl.location.line, 1u);
  EXPECT_EQ(mcl.location.column, 1u);
  const auto& mission = std::get<ast::Mission>(mcl.elements[0].node);
  EXPECT_EQ(mission.location.column, 6u);   // <MISSION
  EXPECT_EQ(mission.mid.location.column, 15u);  // mid=
  EXPECT_EQ(mission.primitive->location.column, 23u);
  EXPECT_EQ(mission.primitive->points[0].location.column, 66u);
  const auto& token = std::get<ast::Token>(mcl.elements[1].node);
  EXPECT_EQ(token.location.column, 124u);
  EXPECT_EQ(token.mission.location.column, 131u);
  EXPECT_EQ(token.task.location.column, 139u);
  EXPECT_TRUE(token.task.location.known());
}

TEST(ReadXml, MultiLineLocations) {
  ReadResult r = read_data("patrol_loop.xml");
  ASSERT_TRUE(r.document) << r.all_messages();
  const auto& mcl = std::get<ast::MclDocument>(r.document->body);
  EXPECT_EQ(mcl.location.line, 4u);
  const auto& token = std::get<ast::Token>(mcl.elements[0].node);
  EXPECT_EQ(token.location.line, 5u);
  EXPECT_EQ(token.location.column, 3u);
  const auto& survey = std::get<ast::Mission>(mcl.elements[1].node);
  EXPECT_EQ(survey.location.line, 6u);
  EXPECT_EQ(survey.name, "Survey & patrol");
  ASSERT_EQ(survey.children.size(), 7u);
  const auto& arc = std::get<ast::InputArc>(survey.children[3].node);
  EXPECT_EQ(arc.location.line, 20u);
  EXPECT_EQ(arc.transition.location.line, 20u);
  EXPECT_EQ(arc.transition.location.column, 35u);
  EXPECT_EQ(arc.condition.location.line, 21u);
}

TEST(ReadXml, CompositeControllerContent) {
  ReadResult r = read_data("patrol_loop.xml");
  ASSERT_TRUE(r.document) << r.all_messages();
  const auto& mcl = std::get<ast::MclDocument>(r.document->body);
  ASSERT_EQ(mcl.elements.size(), 7u);
  const auto& survey = std::get<ast::Mission>(mcl.elements[1].node);
  EXPECT_FALSE(survey.is_primitive());
  const auto& a1 = std::get<ast::InputArc>(survey.children[3].node);
  const auto& status = std::get<ast::StatusCondition>(a1.condition.test);
  EXPECT_EQ(status.status, ir::TaskStatus::Done);
  EXPECT_EQ(status.scope, ir::Scope::Task);  // default
  EXPECT_EQ(a1.action, ir::RemoveAction::One);
  EXPECT_FALSE(a1.action_written);  // default
  const auto& a2 = std::get<ast::InputArc>(mcl.elements[3].node);
  EXPECT_DOUBLE_EQ(std::get<ast::TimerCondition>(a2.condition.test).seconds, 300);
  EXPECT_EQ(a2.action, ir::RemoveAction::All);
  EXPECT_TRUE(a2.action_written);
  const auto& sweep = std::get<ast::Mission>(survey.children[2].node);
  EXPECT_EQ(sweep.primitive->kind(), ir::PrimitiveKind::SweepArea);
  EXPECT_EQ(sweep.primitive->width, 25);
  const auto& patrol = std::get<ast::Mission>(survey.children[6].node);
  EXPECT_EQ(patrol.primitive->kind(), ir::PrimitiveKind::PatrolLine);
  EXPECT_EQ(patrol.primitive->radius, 50);
  EXPECT_EQ(mcl.elements[5].kind(), ir::ElementKind::Task);
}

TEST(ReadXml, RplProgram) {
  ReadResult r = read_data("patch.xml");
  ASSERT_TRUE(r.document) << r.all_messages();
  ASSERT_FALSE(r.document->is_mcl());
  const auto& rpl = std::get<ast::RplProgram>(r.document->body);
  ASSERT_EQ(rpl.commands.size(), 6u);
  const auto& add = std::get<ast::AddCommand>(rpl.commands[0].action);
  ASSERT_TRUE(add.parent);
  EXPECT_EQ(add.parent->text, "survey");
  EXPECT_EQ(add.parent->location.line, 3u);
  EXPECT_EQ(add.element.kind(), ir::ElementKind::Mission);
  EXPECT_FALSE(std::get<ast::AddCommand>(rpl.commands[1].action).parent);
  const auto& update = std::get<ast::UpdateCommand>(rpl.commands[2].action);
  EXPECT_EQ(update.target.text, "a1");
  const auto& arc = std::get<ast::InputArc>(update.replacement);
  EXPECT_EQ(std::get<ast::StatusCondition>(arc.condition.test).scope, ir::Scope::Mission);
  const auto& mission_update = std::get<ast::UpdateCommand>(rpl.commands[3].action);
  EXPECT_TRUE(std::get<ast::Mission>(mission_update.replacement).is_primitive());
  const auto& remove = std::get<ast::DeleteCommand>(rpl.commands[4].action);
  EXPECT_EQ(remove.target.text, "o2");
  EXPECT_EQ(remove.kind, ir::ElementKind::OutputArc);
  EXPECT_FALSE(std::get<ast::DeleteCommand>(rpl.commands[5].action).kind);
}

TEST(ReadXml, EmptyRootsAndCommentsAndDoctypeWithoutEntities) {
  EXPECT_TRUE(read_text("<MCL/>").document);
  EXPECT_TRUE(read_text("<RPL></RPL>").document);
  ReadResult r = read_text(
      "<?xml version=\"1.0\"?>\n<!DOCTYPE MCL SYSTEM \"csl.dtd\">\n<!-- <MISSION mid=\"x\"> -->\n"
      "<MCL><?pi <TOKEN?><!--<![CDATA[--><TRANSITION id='t &amp; &#65;'/></MCL>\n");
  ASSERT_TRUE(r.document) << r.all_messages();
  const auto& mcl = std::get<ast::MclDocument>(r.document->body);
  const auto& transition = std::get<ast::Transition>(mcl.elements.at(0).node);
  EXPECT_EQ(transition.id.text, "t & A");
  EXPECT_EQ(transition.location.line, 4u);
  EXPECT_EQ(transition.location.column, 35u);  // comments, PIs, CDATA are skipped
}

TEST(ReadXml, NumbersAcceptedByParseNumber) {
  ReadResult r = read_text(
      "<MCL><MISSION mid='m'><TRACK DIMENSION='0' REFERENCE='INERTIAL' RADIUS='1e2'>"
      "<POINT LAT=' -1.5 ' LON='+2' ALT='0.25'/></TRACK></MISSION></MCL>");
  ASSERT_TRUE(r.document) << r.all_messages();
  const auto& m = std::get<ast::Mission>(std::get<ast::MclDocument>(r.document->body).elements[0].node);
  EXPECT_DOUBLE_EQ(m.primitive->points[0].lat, -1.5);
  EXPECT_DOUBLE_EQ(m.primitive->points[0].lon, 2);
  EXPECT_EQ(m.primitive->radius, 100);
}

}  // namespace
}  // namespace csl::frontend::testing
