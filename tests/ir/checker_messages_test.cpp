// The words and hints of checker messages: each syntax gets its own words, and "did you
// mean" only for a near miss (docs/SYNTAX.md, "Checker messages").
#include "ir/checker_messages.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "ir/checker.h"
#include "tests/ir/ast_builders.h"

namespace csl::ir {
namespace {
using namespace csl::testing;
using ::testing::HasSubstr;
using ::testing::Not;

std::string suggestion(std::string_view wrong, const std::vector<std::string>& known) {
  const std::string* best = closest_name(wrong, known);
  return best == nullptr ? "(none)" : *best;
}

TEST(DidYouMean, AOneCharacterIdGetsNoSuggestion) {
  EXPECT_EQ(suggestion("4", {"1"}), "(none)");
  EXPECT_EQ(known_ids_hint("missions", "4", {"1"}), "; missions here are: 1");
}

TEST(DidYouMean, ATwoCharacterIdGetsNoSuggestion) {
  EXPECT_EQ(suggestion("99", {"9", "98"}), "(none)");
  EXPECT_EQ(suggestion("T2", {"T1", "T3"}), "(none)");
}

TEST(DidYouMean, ANearMissIsSuggested) {
  EXPECT_EQ(suggestion("patroll", {"loiter", "patrol", "sweep"}), "patrol");
  EXPECT_EQ(known_ids_hint("missions", "patroll", {"patrol", "sweep"}),
            "; missions here are: patrol, sweep; did you mean 'patrol'?");
}

TEST(DidYouMean, SwappedNeighboursAreOneEdit) {
  EXPECT_EQ(edit_distance("T12", "T21", 3), 1u);
  EXPECT_EQ(suggestion("T12", {"T21", "T99"}), "T21");
}

TEST(DidYouMean, TheAllowedDistanceGrowsWithTheLength) {
  EXPECT_EQ(suggestion("abc", {"xyc"}), "(none)");        // 2 edits, 3 characters: at most 1
  EXPECT_EQ(suggestion("abcdef", {"xycdef"}), "xycdef");  // 2 edits, 6 characters: at most 2
  EXPECT_EQ(suggestion("abcdef", {"xyzdef"}), "(none)");  // 3 edits
}

TEST(DidYouMean, TheNearestWinsAndTiesGoToTheFirstInNaturalOrder) {
  EXPECT_EQ(suggestion("survey10", {"survey-2", "survey1"}), "survey1");  // 1 edit beats 2
  EXPECT_EQ(suggestion("area10", {"area12", "area11"}), "area11");
  EXPECT_EQ(suggestion("area10", {"area11", "area12"}), "area11");
}

TEST(DidYouMean, EditDistanceIsCapped) {
  EXPECT_EQ(edit_distance("abc", "xyz", 1), 2u);
  EXPECT_EQ(edit_distance("kitten", "sitting", 5), 3u);
}

TEST(Words, EachSyntaxHasItsWords) {
  const Words xml(ast::Syntax::Xml);
  const Words text(ast::Syntax::Text);
  EXPECT_EQ(xml.element(ElementKind::InputArc), "IARC");
  EXPECT_EQ(text.element(ElementKind::InputArc), "iarc");
  EXPECT_EQ(xml.point(2), "POINT 3");
  EXPECT_EQ(text.point(2), "point 3");
  EXPECT_EQ(text.either("DIMENSION", "dimension"), "dimension");
}

std::string errors_of(ast::MclDocument doc, ast::Syntax syntax) {
  doc.syntax = syntax;
  Diagnostics d;
  EXPECT_FALSE(check_mcl(doc, d));
  return messages(d);
}

// The XML names that must not appear in a message about a .csl file.
void expect_no_xml_words(const std::string& message) {
  for (const char* word : {"TRAVEL", "TRACK", "DIMENSION", "POINT", "MISSION", "IARC", "OARC", "TRANSITION",
                           "TOKEN", "TASK", "LAT", "LON", "RADIUS", "WIDTH"}) {
    EXPECT_THAT(message, Not(HasSubstr(word))) << word;
  }
}

TEST(TextWording, AVisitLineWithOnePointSaysSoInTextWords) {
  const auto doc = mcl({mission("1", primitive(Behavior::Travel, 1, {{1, 2}}))});
  const std::string text = errors_of(doc, ast::Syntax::Text);
  EXPECT_EQ(text, "mission '1': a visit line needs at least 2 points, not 1\n");
  EXPECT_EQ(errors_of(doc, ast::Syntax::Xml),
            "TRAVEL of mission '1': a visit line (DIMENSION 1) needs at least 2 POINTs, not 1\n");
}

TEST(TextWording, EveryStructureErrorOfATextDocumentUsesTextWords) {
  ast::Primitive bad = primitive(Behavior::Track, 0, {{95, 200}, {1, 2}});
  bad.radius = -1;
  bad.width = 0;
  ast::Primitive polygon = primitive(Behavior::Travel, 2, {{0, 0}, {0, 1}, {1, 1}, {0, 0}});
  const auto doc = mcl({mission("1", bad), mission("2", polygon), composite("20", {token("1", "5")}),
                        transition("4"), iarc("5", "20", "4"), iarc("6", "1", "1"),
                        timer_arc("7", "1", "4", 0), oarc("8", "9", "1"), token("20", "t1"),
                        task("nowhere", "t1"), transition("2")});
  const std::string text = errors_of(doc, ast::Syntax::Text);
  expect_no_xml_words(text);
  EXPECT_THAT(text, HasSubstr("mission '1': point 1 has latitude 95; latitude must be in [-90, 90]"));
  EXPECT_THAT(text, HasSubstr("mission '1': radius must be positive (metres), not -1"));
  EXPECT_THAT(text, HasSubstr("mission '2': the last point repeats the first"));
  EXPECT_THAT(text, HasSubstr("iarc '5' connects composite mission '20'"));
  EXPECT_THAT(text, HasSubstr("'1' in iarc '6' is a mission, not a transition"));
  EXPECT_THAT(text, HasSubstr("iarc '7': the timer must be a positive number of seconds"));
  EXPECT_THAT(text, HasSubstr("unknown transition '9' in oarc '8'"));
  EXPECT_THAT(text, HasSubstr("token '5' is not allowed inside mission '20'"));
  EXPECT_THAT(text, HasSubstr("token 't1' is in composite mission '20'"));
  EXPECT_THAT(text, HasSubstr("duplicate task id 't1': already used by token"));
  EXPECT_THAT(text, HasSubstr("duplicate id '2': already used by transition"));
  // The same document in XML keeps the XML names.
  const std::string xml = errors_of(doc, ast::Syntax::Xml);
  EXPECT_THAT(xml, HasSubstr("TRACK of mission '1': POINT 1 has LAT 95"));
  EXPECT_THAT(xml, HasSubstr("unknown transition '9' in OARC '8'"));
}

TEST(TextWording, RplStandaloneErrorsOfATextPatchUseTextWords) {
  ast::RplProgram patch = rpl({add(token("1", "3"), std::string("10")),
                               add(mission("2", primitive(Behavior::Travel, 0, {}))),
                               update("6", timer_node("6", "1", "4", -1))});
  patch.syntax = ast::Syntax::Text;
  Diagnostics d;
  EXPECT_FALSE(check_rpl_standalone(patch, d));
  const std::string text = messages(d);
  expect_no_xml_words(text);
  EXPECT_THAT(text, HasSubstr("'add into' a mission cannot add a token"));
  EXPECT_THAT(text, HasSubstr("mission '2': a visit point has exactly 1 point, not 0"));
  EXPECT_THAT(text, HasSubstr("iarc '6': the timer must be a positive number of seconds"));
}

}  // namespace
}  // namespace csl::ir
