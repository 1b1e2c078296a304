// Each construct of the syntax parses to the expected AST (compared as ast::dump text),
// and every node and Ref carries its line and column.
#include <gtest/gtest.h>

#include "text_test_support.h"

namespace csl::frontend::testing {
namespace {

std::string dump_of(const std::string& text) {
  Parsed parsed = parse(text);
  EXPECT_EQ(parsed.errors, "");
  return parsed.document ? ast::dump(*parsed.document, false) : "<no document>";
}

TEST(Reader, PrimitiveMissionWithName) {
  EXPECT_EQ(dump_of("mcl { mission 7 \"Survey\" = visit point (35.7163, -120.7679); }"),
            "MCL\n"
            "  MISSION mid=7 name=\"Survey\" primitive\n"
            "    TRAVEL dimension=0 (visit point) reference=INERTIAL\n"
            "      POINT lat=35.7163 lon=-120.7679\n");
}

TEST(Reader, EveryTableOneName) {
  const std::pair<const char*, const char*> cases[] = {
      {"visit point", "TRAVEL dimension=0 (visit point)"}, {"visit line", "TRAVEL dimension=1 (visit line)"},
      {"sweep area", "TRAVEL dimension=2 (sweep area)"},   {"loiter point", "TRACK dimension=0 (loiter point)"},
      {"patrol line", "TRACK dimension=1 (patrol line)"},  {"patrol area", "TRACK dimension=2 (patrol area)"}};
  for (const auto& [words, expected] : cases) {
    std::string dump = dump_of(std::string("mcl { mission 1 = ") + words + " (1, 2); }");
    EXPECT_NE(dump.find(expected), std::string::npos) << words << "\n" << dump;
  }
}

TEST(Reader, PointAltitudeRadiusWidthReference) {
  EXPECT_EQ(dump_of("mcl { mission 8 = patrol area (1, 2 alt 120) (3, 4) (5, 6) width 30 radius 50 "
                    "reference INERTIAL; }"),
            "MCL\n"
            "  MISSION mid=8 primitive\n"
            "    TRACK dimension=2 (patrol area) reference=INERTIAL radius=50 width=30\n"
            "      POINT lat=1 lon=2 alt=120\n"
            "      POINT lat=3 lon=4\n"
            "      POINT lat=5 lon=6\n");
}

TEST(Reader, CompositeMissionWithNestedElements) {
  EXPECT_EQ(dump_of("mcl { mission 20 \"c\" { transition 21; mission 22 { } oarc 23: 21 -> 22; } }"),
            "MCL\n"
            "  MISSION mid=20 name=\"c\" composite\n"
            "    TRANSITION id=21\n"
            "    MISSION mid=22 composite\n"
            "    OARC id=23 transition=21 mission=22\n");
}

TEST(Reader, InputArcsConditionsAndActions) {
  EXPECT_EQ(dump_of("mcl { iarc 5: 7 -> 4 when done scope mission remove all;"
                    " iarc 9: 8 -> 4 when timer 300; iarc 10: 8 -> 4 when cancelled; }"),
            "MCL\n"
            "  IARC id=5 mission=7 transition=4 remove=all\n"
            "    CONDITION onStatus=done scope=mission\n"
            "  IARC id=9 mission=8 transition=4 remove=one\n"
            "    CONDITION timer=300\n"
            "  IARC id=10 mission=8 transition=4 remove=one\n"
            "    CONDITION onStatus=cancelled scope=task\n");
}

TEST(Reader, ActionWrittenIsRecorded) {
  Parsed parsed = parse("mcl { iarc 1: 2 -> 3 when done; iarc 4: 2 -> 3 when done remove one; }");
  ASSERT_TRUE(parsed.document);
  const auto& elements = std::get<ast::MclDocument>(parsed.document->body).elements;
  EXPECT_FALSE(std::get<ast::InputArc>(elements[0].node).action_written);
  EXPECT_TRUE(std::get<ast::InputArc>(elements[1].node).action_written);
}

TEST(Reader, OutputArcTokenTask) {
  EXPECT_EQ(dump_of("mcl { oarc 6: 4 -> 8; token 352 in 7; task 353 in 7; }"),
            "MCL\n"
            "  OARC id=6 transition=4 mission=8\n"
            "  TOKEN mid=7 id=352\n"
            "  TASK mid=7 id=353\n");
}

TEST(Reader, RplCommands) {
  EXPECT_EQ(dump_of("rpl { add mission 9 = visit point (35.7, -120.7); add into 20: transition 23;"
                    " delete 7; delete mission 7; delete iarc 5;"
                    " update mission 8 = patrol line (1, 2) (3, 4);"
                    " update iarc 5: 7 -> 4 when timer 60 remove one; }"),
            "RPL\n"
            "  ADD\n"
            "    MISSION mid=9 primitive\n"
            "      TRAVEL dimension=0 (visit point) reference=INERTIAL\n"
            "        POINT lat=35.7 lon=-120.7\n"
            "  ADD parent=20\n"
            "    TRANSITION id=23\n"
            "  DELETE id=7\n"
            "  DELETE id=7 kind=MISSION\n"
            "  DELETE id=5 kind=IARC\n"
            "  UPDATE id=8\n"
            "    MISSION mid=8 primitive\n"
            "      TRACK dimension=1 (patrol line) reference=INERTIAL\n"
            "        POINT lat=1 lon=2\n"
            "        POINT lat=3 lon=4\n"
            "  UPDATE id=5\n"
            "    IARC id=5 mission=7 transition=4 remove=one\n"
            "      CONDITION timer=60\n");
}

TEST(Reader, DeleteKinds) {
  EXPECT_EQ(dump_of("rpl { delete transition 1; delete oarc 2; delete token 3; delete task 4; }"),
            "RPL\n  DELETE id=1 kind=TRANSITION\n  DELETE id=2 kind=OARC\n"
            "  DELETE id=3 kind=TOKEN\n  DELETE id=4 kind=TASK\n");
}

TEST(Reader, IdsAreStrings) {
  EXPECT_EQ(dump_of("mcl { transition 7; transition border; transition \"a b\"; transition \"mission\";"
                    " transition 007; transition \"\"; transition \"q\\\"\\\\\"; }"),
            "MCL\n  TRANSITION id=7\n  TRANSITION id=border\n  TRANSITION id=a b\n"
            "  TRANSITION id=mission\n  TRANSITION id=007\n  TRANSITION id=\n  TRANSITION id=q\"\\\n");
}

TEST(Reader, StringEscapesInNames) {
  Parsed parsed = parse("mcl { mission 1 \"a\\tb\\nc\\rd\\\\e\\\"f\" = visit point (0, 0); }");
  ASSERT_TRUE(parsed.document) << parsed.errors;
  const auto& m = std::get<ast::Mission>(std::get<ast::MclDocument>(parsed.document->body).elements[0].node);
  EXPECT_EQ(*m.name, "a\tb\nc\rd\\e\"f");
}

TEST(Reader, LocationsOnEveryNodeAndRef) {
  Parsed parsed = parse("mcl {\n  iarc 5: 7 -> 4 when done;\n  token \"t 1\" in m;\n}\n");
  ASSERT_TRUE(parsed.document) << parsed.errors;
  const auto& doc = std::get<ast::MclDocument>(parsed.document->body);
  EXPECT_EQ(doc.location.line, 1u);
  EXPECT_EQ(doc.location.column, 1u);
  const auto& arc = std::get<ast::InputArc>(doc.elements[0].node);
  EXPECT_EQ(arc.location.line, 2u);
  EXPECT_EQ(arc.location.column, 3u);
  EXPECT_EQ(arc.id.location.column, 8u);
  EXPECT_EQ(arc.mission.location.column, 11u);
  EXPECT_EQ(arc.transition.location.column, 16u);
  EXPECT_EQ(arc.condition.location.column, 23u);
  const auto& token = std::get<ast::Token>(doc.elements[1].node);
  EXPECT_EQ(token.location.line, 3u);
  EXPECT_EQ(token.task.location.column, 9u);
  EXPECT_EQ(token.mission.location.column, 18u);
  EXPECT_TRUE(token.mission.location.file.valid());
}

TEST(Reader, AddParentAndUpdateTargetLocations) {
  Parsed parsed = parse("rpl {\n add into 20: transition 23;\n update iarc 5: 7 -> 4 when done;\n}");
  ASSERT_TRUE(parsed.document) << parsed.errors;
  const auto& commands = std::get<ast::RplProgram>(parsed.document->body).commands;
  const auto& add = std::get<ast::AddCommand>(commands[0].action);
  EXPECT_EQ(add.location.column, 2u);
  EXPECT_EQ(add.parent->location.column, 11u);
  const auto& update = std::get<ast::UpdateCommand>(commands[1].action);
  EXPECT_EQ(update.target.text, "5");
  EXPECT_EQ(update.target.location.line, 3u);
  EXPECT_EQ(update.target.location.column, 14u);
}

TEST(Reader, ColumnsAreBytesAfterUtf8) {
  // "é" is two bytes: the column of `transition` counts bytes, as csl::Location does.
  Parsed parsed = parse("mcl { mission 1 \"é\" = visit point (0, 0); transition 2; }");
  ASSERT_TRUE(parsed.document) << parsed.errors;
  const auto& elements = std::get<ast::MclDocument>(parsed.document->body).elements;
  EXPECT_EQ(elements[1].location().column, 44u);
}

TEST(Reader, CrLfLineEndings) {
  Parsed parsed = parse("mcl {\r\n  transition 4;\r\n  transition 5\r\n}\r\n");
  EXPECT_EQ(parsed.errors, "3:15: expected ';' after transition 5\n");
}

}  // namespace
}  // namespace csl::frontend::testing
