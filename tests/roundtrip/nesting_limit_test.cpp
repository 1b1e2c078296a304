// A controller nesting missions exactly as deep as the checker allows (ir/net_limits.h)
// is written and read back by both syntaxes: what the engine writes it can read again.
#include <gtest/gtest.h>

#include <string>

#include "frontend/load.h"
#include "frontend/text/text_printer.h"
#include "frontend/xml/xml_writer.h"
#include "ir/ast_dump.h"
#include "ir/checker.h"
#include "ir/net_limits.h"
#include "support/diagnostic_printer.h"

namespace csl {
namespace {

// Composites n0 > n1 > ... nesting `levels` missions; the deepest is a primitive with a
// point, inside a scope that also holds a transition and arcs.
ast::MclDocument nested(std::size_t levels) {
  auto ref = [](std::string s) { return ast::Ref{std::move(s), {}}; };
  ast::Mission leaf;
  leaf.mid = ref("n" + std::to_string(levels - 1));
  ast::Primitive p;
  p.points.push_back(ast::Point{35.0, -120.0, {}, {}});
  leaf.primitive = p;
  ast::Mission scope;
  scope.mid = ref("n" + std::to_string(levels - 2));
  scope.children.push_back(ast::Element{ast::Transition{ref("t"), {}}});
  ast::InputArc in;
  in.id = ref("i");
  in.mission = leaf.mid;
  in.transition = ref("t");
  in.condition.test = ast::StatusCondition{ir::TaskStatus::Done, ir::Scope::Task};
  scope.children.push_back(ast::Element{in});
  scope.children.push_back(ast::Element{ast::OutputArc{ref("o"), ref("t"), leaf.mid, {}}});
  scope.children.push_back(ast::Element{leaf});
  ast::Element inner{std::move(scope)};
  for (std::size_t i = levels - 2; i-- > 0;) {
    ast::Mission m;
    m.mid = ref("n" + std::to_string(i));
    m.children.push_back(std::move(inner));
    inner = ast::Element{std::move(m)};
  }
  ast::MclDocument doc;
  doc.elements.push_back(std::move(inner));
  return doc;
}

// Checks the document, writes its controller in the syntax and reads and checks it back,
// all with the depth limit `max_depth` (--max-depth).
void expect_round_trip(frontend::Syntax syntax, std::size_t max_depth = ir::kDefaultMaxMissionDepth) {
  Diagnostics diagnostics;
  std::optional<ir::LoadedController> loaded = ir::check_mcl(nested(max_depth), diagnostics, max_depth);
  ASSERT_TRUE(loaded);
  ast::Document written{ir::to_document(loaded->net)};
  std::string text = syntax == frontend::Syntax::Xml ? frontend::write_xml(written) : frontend::write_text(written);
  SourceManager sources;
  SourceId id = sources.add("deep", std::move(text));
  frontend::ReadOptions options;
  options.max_depth = max_depth;
  std::optional<ast::Document> read = frontend::parse(sources, id, diagnostics, syntax, options);
  std::ostringstream shown;
  print_diagnostics(shown, sources, diagnostics);
  ASSERT_TRUE(read) << shown.str();
  const auto& mcl = std::get<ast::MclDocument>(read->body);
  ASSERT_TRUE(ir::check_mcl(mcl, diagnostics, max_depth)) << shown.str();
  EXPECT_EQ(ast::dump(*read, false), ast::dump(written, false));
}

TEST(MissionNesting, AControllerAtExactlyTheLimitRoundTripsThroughTheXmlWriterAndReader) {
  expect_round_trip(frontend::Syntax::Xml);
}

TEST(MissionNesting, AControllerAtExactlyTheLimitRoundTripsThroughTheTextWriterAndReader) {
  expect_round_trip(frontend::Syntax::Text);
}

// --max-depth 1000 (the option's maximum): the readers' nesting limits follow it, past
// libxml2's own 256 levels, and no writer or reader runs out of stack.
TEST(MissionNesting, AControllerAtTheLargestDepthOptionRoundTripsInBothSyntaxes) {
  expect_round_trip(frontend::Syntax::Xml, ir::kMaxMissionDepthOption);
  expect_round_trip(frontend::Syntax::Text, ir::kMaxMissionDepthOption);
}

TEST(MissionNesting, TheReadersRefuseNestingPastTheDepthOptionWithALocatedError) {
  Diagnostics diagnostics;
  std::optional<ir::LoadedController> loaded = ir::check_mcl(nested(300), diagnostics, 300);
  ASSERT_TRUE(loaded);
  const std::string xml = frontend::write_xml(ast::Document{ir::to_document(loaded->net)});
  for (std::size_t limit : {std::size_t{250}, std::size_t{280}}) {
    SourceManager sources;
    Diagnostics read_errors;
    frontend::ReadOptions options;
    options.max_depth = limit;
    EXPECT_FALSE(frontend::parse(sources, sources.add("deep.xml", xml), read_errors, frontend::Syntax::Xml, options));
    std::ostringstream shown;
    print_diagnostics(shown, sources, read_errors);
    EXPECT_NE(shown.str().find("elements are nested too deeply (more than " + std::to_string(limit + 6) + " levels)"),
              std::string::npos)
        << shown.str();
    // Located at the element (a line), not at the file.
    EXPECT_NE(shown.str().find("deep.xml:"), std::string::npos) << shown.str();
    EXPECT_EQ(shown.str().find("deep.xml:0:"), std::string::npos) << shown.str();
  }
}

}  // namespace
}  // namespace csl
