// The canonical printer: exact output for hand-built documents, and for every golden
// input the fixed point write(read(write(d))) == write(d) and the AST equality
// dump(canonical order of d) == dump(read(write(d))).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "frontend/text/text_printer.h"
#include "text_test_support.h"

namespace csl::frontend::testing {
namespace {

int rank(ir::ElementKind k) {
  switch (k) {
    case ir::ElementKind::Transition: return 0;
    case ir::ElementKind::InputArc: return 1;
    case ir::ElementKind::OutputArc: return 2;
    case ir::ElementKind::Mission: return 3;
    case ir::ElementKind::Token: return 4;
    case ir::ElementKind::Task: return 5;
  }
  return 6;
}

// The document with its elements in the canonical order (what the printer writes).
void canonical_order(std::vector<ast::Element>& elements) {
  std::stable_sort(elements.begin(), elements.end(),
                   [](const ast::Element& a, const ast::Element& b) { return rank(a.kind()) < rank(b.kind()); });
  for (ast::Element& e : elements) {
    if (auto* m = std::get_if<ast::Mission>(&e.node)) canonical_order(m->children);
  }
}
ast::Document canonical_order(ast::Document d) {
  if (auto* mcl = std::get_if<ast::MclDocument>(&d.body)) canonical_order(mcl->elements);
  if (auto* rpl = std::get_if<ast::RplProgram>(&d.body)) {
    for (ast::Command& c : rpl->commands) {
      if (auto* add = std::get_if<ast::AddCommand>(&c.action)) {
        if (auto* m = std::get_if<ast::Mission>(&add->element.node)) canonical_order(m->children);
      }
    }
  }
  return d;
}

void expect_round_trip(const ast::Document& document) {
  std::string printed = write_text(document);
  Parsed reread = parse(printed);
  ASSERT_TRUE(reread.document) << reread.errors << printed;
  EXPECT_EQ(write_text(*reread.document), printed);
  EXPECT_EQ(ast::dump(canonical_order(document), false), ast::dump(*reread.document, false));
}

// The text inputs of the golden to-text cases (tests/golden/to-text/*.csl).
TEST(Printer, RoundTripsEveryGoldenInput) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(CSL_SOURCE_DIR) + "/tests/golden/to-text")) {
    if (entry.path().extension() != ".csl") continue;
    SCOPED_TRACE(entry.path().string());
    Parsed parsed = parse(slurp(entry.path().string()));
    ASSERT_TRUE(parsed.document) << parsed.errors;
    expect_round_trip(*parsed.document);
    ++files;
  }
  EXPECT_GE(files, 8);
}

TEST(Printer, CanonicalInputPrintsItselfAndDumpsEqual) {
  const std::string text =
      "mcl {\n"
      "  transition 4;\n"
      "  iarc 5: 7 -> 4 when done scope mission remove all;\n"
      "  oarc 6: 4 -> 8;\n"
      "  mission 7 \"Survey\" = visit point (35.7163, -120.7679);\n"
      "  mission 8 = patrol line (35.71, -120.76) (35.72, -120.75 alt 120) radius 50;\n"
      "  token 352 in 7;\n"
      "  task 353 in 7;\n"
      "}\n";
  Parsed parsed = parse(text);
  ASSERT_TRUE(parsed.document) << parsed.errors;
  EXPECT_EQ(write_text(*parsed.document), text);
  Parsed reread = parse(write_text(*parsed.document));
  ASSERT_TRUE(reread.document);
  EXPECT_EQ(ast::dump(*parsed.document, false), ast::dump(*reread.document, false));
}

ast::Ref ref(std::string text) { return ast::Ref{std::move(text), {}}; }

TEST(Printer, HandBuiltDocumentQuotesOnlyWhatNeedsQuotes) {
  ast::MclDocument mcl;
  for (const char* id : {"7", "border", "a b", "mission", "", "x-y", "1.", "-0.5", "1e+20", "Überall", "q\"\\"}) {
    mcl.elements.push_back(ast::Element{ast::Transition{ref(id), {}}});
  }
  EXPECT_EQ(write_text(ast::Document{mcl}),
            "mcl {\n  transition 7;\n  transition border;\n  transition \"a b\";\n  transition \"mission\";\n"
            "  transition \"\";\n  transition \"x-y\";\n  transition \"1.\";\n  transition -0.5;\n"
            "  transition 1e+20;\n  transition \"Überall\";\n  transition \"q\\\"\\\\\";\n}\n");
  expect_round_trip(ast::Document{mcl});
}

TEST(Printer, WritesScopeAndActionAlwaysAndFormatsNumbers) {
  ast::InputArc arc;
  arc.id = ref("5");
  arc.mission = ref("7");
  arc.transition = ref("4");
  arc.condition.test = ast::StatusCondition{ir::TaskStatus::Assigned, ir::Scope::Task};
  ast::InputArc timer = arc;
  timer.id = ref("6");
  timer.condition.test = ast::TimerCondition{0.25};
  timer.action = ir::RemoveAction::All;
  ast::Mission m;
  m.mid = ref("m");
  m.name = "line1\nline2\ttab\r";
  ast::Primitive p;
  p.behavior = ir::Behavior::Track;
  p.dimension = 0;
  p.radius = 1e-7;
  p.points.push_back(ast::Point{-0.0, 180, 1e21, {}});
  m.primitive = p;
  ast::MclDocument mcl;
  mcl.elements = {ast::Element{m}, ast::Element{arc}, ast::Element{timer}};
  EXPECT_EQ(write_text(ast::Document{mcl}),
            "mcl {\n"
            "  iarc 5: 7 -> 4 when assigned scope task remove one;\n"
            "  iarc 6: 7 -> 4 when timer 0.25 remove all;\n"
            "  mission m \"line1\\nline2\\ttab\\r\" = loiter point (0, 180 alt 1e+21) radius 1e-07;\n"
            "}\n");
  expect_round_trip(ast::Document{mcl});
}

TEST(Printer, RplCommandsKeepTheirOrder) {
  ast::RplProgram rpl;
  rpl.commands.push_back(ast::Command{ast::DeleteCommand{ref("9"), ir::ElementKind::OutputArc, {}}});
  ast::Mission composite;
  composite.mid = ref("c");
  composite.children.push_back(ast::Element{ast::Mission{ref("p"), {}, ast::Primitive{}, {}, {}}});
  std::get<ast::Mission>(composite.children[0].node).primitive->points.push_back(ast::Point{1, 2, {}, {}});
  composite.children.push_back(ast::Element{ast::Transition{ref("t"), {}}});
  rpl.commands.push_back(ast::Command{ast::AddCommand{ref("parent"), ast::Element{composite}, {}}});
  rpl.commands.push_back(ast::Command{ast::DeleteCommand{ref("all"), std::nullopt, {}}});
  EXPECT_EQ(write_text(ast::Document{rpl}),
            "rpl {\n"
            "  delete oarc 9;\n"
            "  add into parent: mission c {\n"
            "    transition t;\n"
            "    mission p = visit point (1, 2);\n"
            "  }\n"
            "  delete \"all\";\n"
            "}\n");
  expect_round_trip(ast::Document{rpl});
}

TEST(Printer, EmptyDocuments) {
  EXPECT_EQ(write_text(ast::Document{ast::MclDocument{}}), "mcl {}\n");
  EXPECT_EQ(write_text(ast::Document{ast::RplProgram{}}), "rpl {}\n");
}

TEST(Printer, DeepButAllowedNestingRoundTrips) {
  std::string text = "mcl {";
  for (int i = 0; i < 200; ++i) text += " mission m" + std::to_string(i) + " {";
  text += " transition t;";
  for (int i = 0; i < 200; ++i) text += " }";
  text += " }";
  Parsed parsed = parse(text);
  ASSERT_TRUE(parsed.document) << parsed.errors;
  expect_round_trip(*parsed.document);
}

}  // namespace
}  // namespace csl::frontend::testing
