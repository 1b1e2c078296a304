// Bad documents: every problem reported in one pass, located, with a clear message.
#include <gtest/gtest.h>

#include "xml_test_support.h"

namespace csl::frontend::testing {
namespace {

void expect_error(const ReadResult& r, const std::string& part, std::uint32_t line,
                  std::uint32_t column = 0) {
  const Diagnostic* d = r.error_containing(part);
  ASSERT_NE(d, nullptr) << "no error containing '" << part << "' in:\n" << r.all_messages();
  EXPECT_EQ(d->location.line, line) << part;
  if (column != 0) {
    EXPECT_EQ(d->location.column, column) << part;
  }
  EXPECT_EQ(d->location.file.index, 0);
}

TEST(BadXml, UnknownAttribute) {
  ReadResult r = read_data("bad_unknown_attribute.xml");
  EXPECT_FALSE(r.document);
  EXPECT_EQ(r.messages(), std::vector<std::string>{
                              "2:20: error: unknown attribute 'colour' on <MISSION>; allowed: mid, name"});
}

TEST(BadXml, WrongEnumeration) {
  ReadResult r = read_data("bad_status.xml");
  EXPECT_FALSE(r.document);
  EXPECT_EQ(r.messages(),
            std::vector<std::string>{"4:16: error: onStatus=\"finished\" is not a task status; "
                                     "expected one of todo, assigned, done, cancelled"});
}

TEST(BadXml, UpdateOfTransitionSaysWhatToDo) {
  ReadResult r = read_data("bad_update_transition.xml");
  EXPECT_FALSE(r.document);
  ASSERT_EQ(r.diagnostics.error_count(), 1u) << r.all_messages();  // no DTD noise
  expect_error(r, "only primitive missions (MISSION with TRAVEL or TRACK) and input arcs (IARC) "
                  "can be updated; use DELETE_ACTION then ADD_ACTION",
               3, 5);
  EXPECT_NE(r.error_containing("cannot update a TRANSITION"), nullptr);
}

TEST(BadXml, UpdateOfOtherKindsAndComposites) {
  for (std::string kind : {"OARC id='o' transition='t' mission='m'", "TOKEN mid='m' id='k'",
                           "TASK mid='m' id='k'"}) {
    ReadResult r = read_text("<RPL>\n<UPDATE_ACTION id='x'><" + kind + "/></UPDATE_ACTION></RPL>");
    EXPECT_FALSE(r.document);
    expect_error(r, "use DELETE_ACTION then ADD_ACTION", 2);
    EXPECT_EQ(r.diagnostics.error_count(), 1u) << r.all_messages();
  }
  ReadResult composite = read_text(
      "<RPL><UPDATE_ACTION id='c'><MISSION mid='c'><TRANSITION id='t'/></MISSION>"
      "</UPDATE_ACTION></RPL>");
  expect_error(composite, "cannot update the composite MISSION 'c'", 1);
}

TEST(BadXml, UpdateIdMustMatch) {
  ReadResult r = read_text(
      "<RPL><UPDATE_ACTION id='a'><IARC id='b' mission='m' transition='t'>"
      "<CONDITION timer='1'/></IARC></UPDATE_ACTION></RPL>");
  expect_error(r, "<UPDATE_ACTION> id=\"a\" does not match the <IARC> it carries (\"b\")", 1, 21);
}

TEST(BadXml, MissingRequiredAttributes) {
  ReadResult r = read_text("<MCL>\n  <IARC id='a'>\n    <CONDITION onStatus='done'/>\n  </IARC>\n"
                           "  <TOKEN/>\n</MCL>\n");
  EXPECT_FALSE(r.document);
  expect_error(r, "<IARC> is missing required attribute 'mission'", 2, 3);
  expect_error(r, "<IARC> is missing required attribute 'transition'", 2, 3);
  expect_error(r, "<TOKEN> is missing required attribute 'mid'", 5, 3);
  expect_error(r, "<TOKEN> is missing required attribute 'id'", 5, 3);
  EXPECT_EQ(r.diagnostics.error_count(), 4u) << r.all_messages();
}

TEST(BadXml, AllProblemsInOnePass) {
  ReadResult r = read_data("bad_many_errors.xml");
  EXPECT_FALSE(r.document);
  EXPECT_EQ(r.messages(),
            (std::vector<std::string>{
                "2:3: error: <MISSION> is missing required attribute 'mid'",
                "3:13: error: DIMENSION=\"3\" is not a dimension; expected one of 0, 1, 2",
                "3:27: error: REFERENCE=\"GPS\" is not a reference frame; expected INERTIAL",
                "4:14: error: LAT=\"north\" on <POINT> is not a number",
                "8:5: error: <CONDITION> must have exactly one of onStatus, timer and signal, not several",
                "9:13: error: remove=\"some\" is not a remove action; expected one of one, all",
                "11:3: error: <OARC> is missing required attribute 'mission'",
                "12:3: error: unknown element <WAYPOINT> in <MCL>; allowed: MISSION, "
                "TRANSITION, IARC, OARC, TOKEN, TASK",
                "13:3: error: <DELETE_ACTION> is not allowed in <MCL>; allowed: MISSION, "
                "TRANSITION, IARC, OARC, TOKEN, TASK"}));
}

TEST(BadXml, ConditionNeedsExactlyOneTest) {
  ReadResult none = read_text("<MCL><IARC id='a' mission='m' transition='t'><CONDITION/></IARC></MCL>");
  expect_error(none,
               "<CONDITION> must have exactly one of onStatus (a task status), timer (seconds) and signal",
               1, 46);
  ReadResult scope = read_text(
      "<MCL><IARC id='a' mission='m' transition='t'><CONDITION timer='5' scope='task'/></IARC></MCL>");
  expect_error(scope, "scope applies only to onStatus conditions", 1, 67);
  ReadResult timer = read_text(
      "<MCL><IARC id='a' mission='m' transition='t'><CONDITION timer='soon'/></IARC></MCL>");
  expect_error(timer, "timer=\"soon\" on <CONDITION> is not a number", 1);
  ReadResult bad_scope = read_text(
      "<MCL><IARC id='a' mission='m' transition='t'><CONDITION onStatus='done' scope='all'/>"
      "</IARC></MCL>");
  expect_error(bad_scope, "scope=\"all\" is not a condition scope; expected one of task, mission", 1);
}

TEST(BadXml, InputArcContent) {
  ReadResult missing = read_text("<MCL>\n<IARC id='a' mission='m' transition='t'/></MCL>");
  expect_error(missing, "<IARC> 'a' has no <CONDITION>", 2, 1);
  ReadResult order = read_text(
      "<MCL><IARC id='a' mission='m' transition='t'><ACTION/><CONDITION timer='1'/>"
      "<CONDITION timer='2'/></IARC></MCL>");
  expect_error(order, "<CONDITION> must come before <ACTION>", 1);
  expect_error(order, "this is a second one", 1);
}

TEST(BadXml, MissionContent) {
  ReadResult mixed = read_text(
      "<MCL><MISSION mid='m'><TRANSITION id='t'/><TRAVEL DIMENSION='0' REFERENCE='INERTIAL'>"
      "<POINT LAT='1' LON='2'/></TRAVEL></MISSION></MCL>");
  expect_error(mixed, "MISSION 'm' mixes a TRAVEL primitive with composite children", 1, 6);
  EXPECT_EQ(mixed.diagnostics.error_count(), 1u) << mixed.all_messages();
  ReadResult two = read_text(
      "<MCL><MISSION mid='m'><TRACK DIMENSION='0' REFERENCE='INERTIAL'><POINT LAT='1' LON='2'/>"
      "</TRACK><TRACK DIMENSION='0' REFERENCE='INERTIAL'><POINT LAT='1' LON='2'/></TRACK>"
      "</MISSION></MCL>");
  expect_error(two, "MISSION 'm' has more than one TRAVEL/TRACK", 1);
  ReadResult no_points = read_text(
      "<MCL><MISSION mid='m'><TRACK DIMENSION='0' REFERENCE='INERTIAL'/></MISSION></MCL>");
  expect_error(no_points, "<TRACK> has no POINT; it needs at least one", 1, 23);
  ReadResult token_inside = read_text("<MCL><MISSION mid='m'><TOKEN mid='m' id='1'/></MISSION></MCL>");
  expect_error(token_inside, "<TOKEN> is not allowed in <MISSION>", 1, 23);
}

TEST(BadXml, AddActionNeedsExactlyOneElement) {
  ReadResult empty = read_text("<RPL><ADD_ACTION/></RPL>");
  expect_error(empty, "<ADD_ACTION> has nothing to add", 1, 6);
  ReadResult two = read_text("<RPL><ADD_ACTION><TRANSITION id='a'/><TRANSITION id='b'/></ADD_ACTION></RPL>");
  expect_error(two, "<ADD_ACTION> adds exactly one element", 1, 38);
  EXPECT_EQ(two.diagnostics.error_count(), 1u) << two.all_messages();
  ReadResult kind = read_text("<RPL><DELETE_ACTION id='x' kind='ARC'/></RPL>");
  expect_error(kind, "kind=\"ARC\" is not an element kind", 1, 28);
}

TEST(BadXml, RootMustBeMclOrRpl) {
  ReadResult r = read_text("<MISSION mid='m'/>");
  EXPECT_FALSE(r.document);
  EXPECT_EQ(r.messages(), std::vector<std::string>{
                              "1:1: error: the root element <MISSION> is not a CSL document; "
                              "expected <MCL> (a controller) or <RPL> (a patch program)"});
}

TEST(BadXml, TextNamespacesAndRootAttributes) {
  ReadResult text = read_text("<MCL>\n  hello <TRANSITION id='t'/></MCL>");
  expect_error(text, "unexpected text \"hello \" in <MCL>", 2);
  ReadResult ns = read_text("<MCL xmlns:x='urn:x'><x:TRANSITION id='t'/></MCL>");
  expect_error(ns, "unknown attribute 'xmlns:x' on <MCL>; allowed: none", 1, 6);
  expect_error(ns, "element <x:TRANSITION> is in XML namespace 'urn:x'", 1, 22);
  ReadResult cdata = read_text("<MCL><![CDATA[ ]]></MCL>");
  expect_error(cdata, "unexpected CDATA section in <MCL>", 1);
  EXPECT_EQ(cdata.diagnostics.error_count(), 1u) << cdata.all_messages();
  ReadResult attribute = read_text("<RPL version='2'/>");
  expect_error(attribute, "unknown attribute 'version' on <RPL>; allowed: none", 1, 6);
}

TEST(BadXml, MalformedXml) {
  ReadResult r = read_data("malformed.xml");
  EXPECT_FALSE(r.document);
  expect_error(r, "Opening and ending tag mismatch: TRAVEL line 3 and MISSION", 4, 13);
  ReadResult attribute = read_text("<MCL><TRANSITION id=t/></MCL>");
  expect_error(attribute, "AttValue", 1);
  ReadResult unclosed = read_text("<MCL>");
  EXPECT_FALSE(unclosed.document);
  EXPECT_TRUE(unclosed.diagnostics.has_errors());
  ReadResult two_roots = read_text("<MCL/><RPL/>");
  expect_error(two_roots, "Extra content at the end of the document", 1);
}

TEST(BadXml, EveryErrorIsLocatedInTheFile) {
  for (const char* name : {"bad_unknown_attribute.xml", "bad_status.xml",
                           "bad_update_transition.xml", "bad_many_errors.xml", "malformed.xml",
                           "billion_laughs.xml", "external_entity.xml"}) {
    ReadResult r = read_data(name);
    EXPECT_FALSE(r.document) << name;
    for (const Diagnostic& d : r.diagnostics.all()) {
      EXPECT_TRUE(d.location.known()) << name << ": " << d.message;
    }
  }
}

}  // namespace
}  // namespace csl::frontend::testing
