// The fast path of the XML reader (frontend/xml/fast_mcl_reader.h) against the full
// path (tree, DTD validation, converters): on every input the same result, the same
// diagnostics and the same AST, down to the location of every reference. Plainly valid
// documents must take the fast path; anything else must fall back.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "frontend/xml/fast_mcl_reader.h"
#include "frontend/xml/xml_reader.h"
#include "frontend/xml/xml_writer.h"
#include "tests/common/ast_full_dump.h"
#include "xml_test_support.h"
#include "tests/common/random_edits.h"

namespace csl::frontend::testing {
namespace {

using csl::testing::full_dump;

struct Both {
  std::string diagnostics;
  std::string dump;
};

Both read_with(const std::string& text, bool fast) {
  SourceManager sources;
  SourceId id = sources.add("input.xml", text);
  Diagnostics diagnostics;
  XmlReadOptions options;
  options.fast_path = fast;
  std::optional<ast::Document> document = read_xml(sources, id, diagnostics, options);
  Both out;
  for (const Diagnostic& d : diagnostics.all()) {
    out.diagnostics += fmt::format("{}:{}: {} {}\n", d.location.line, d.location.column,
                                   static_cast<int>(d.severity), d.message);
  }
  out.dump = full_dump(document);
  return out;
}

// Returns whether the fast path alone accepted the text.
bool same_both_ways(const std::string& text) {
  Both fast = read_with(text, true);
  Both full = read_with(text, false);
  EXPECT_EQ(fast.diagnostics, full.diagnostics);
  EXPECT_EQ(fast.dump, full.dump);
  SourceManager sources;
  SourceId id = sources.add("input.xml", text);
  return xml_detail::fast_read_mcl(sources, id).has_value();
}

TEST(XmlFastPath, EveryXmlFileOfTheRepositoryReadsTheSameBothWays) {
  int files = 0;
  int fast = 0;
  for (const char* dir : {"examples", "tests", "docs"}) {
    std::filesystem::path root = std::filesystem::path(CSL_SOURCE_DIR) / dir;
    if (!std::filesystem::exists(root)) continue;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
      if (entry.path().extension() != ".xml") continue;
      SCOPED_TRACE(entry.path().string());
      if (same_both_ways(read_file(entry.path().string()))) ++fast;
      ++files;
    }
  }
  EXPECT_GT(files, 10);
  EXPECT_GT(fast, 3);
}

std::string written() {
  ast::MclDocument mcl;
  auto ref = [](std::string s) { return ast::Ref{std::move(s), {}}; };
  ast::Mission a;
  a.mid = ref("a");
  a.name = "first one";
  ast::Primitive p;
  p.points.push_back(ast::Point{35.5, -120.25, 10.0, {}});
  p.radius = 5;
  a.primitive = p;
  ast::Mission b;
  b.mid = ref("b");
  ast::Primitive area;
  area.behavior = ir::Behavior::Track;
  area.dimension = 2;
  area.width = 3;
  area.points = {ast::Point{0, 0, {}, {}}, ast::Point{0, 1, {}, {}}, ast::Point{1, 1, {}, {}}};
  b.primitive = area;
  ast::Mission composite;
  composite.mid = ref("c");
  composite.children.push_back({ast::Transition{ref("t"), {}}});
  ast::InputArc in;
  in.id = ref("i");
  in.mission = ref("a");
  in.transition = ref("t");
  in.condition.test = ast::StatusCondition{ir::TaskStatus::Cancelled, ir::Scope::Mission};
  in.action = ir::RemoveAction::All;
  composite.children.push_back({in});
  ast::InputArc timer = in;
  timer.id = ref("j");
  timer.condition.test = ast::TimerCondition{3};
  composite.children.push_back({timer});
  composite.children.push_back({ast::OutputArc{ref("o"), ref("t"), ref("a"), {}}});
  composite.children.push_back({a});
  composite.children.push_back({b});
  ast::Mission empty;
  empty.mid = ref("e");
  composite.children.push_back({empty});
  mcl.elements.push_back({composite});
  mcl.elements.push_back({ast::Token{ref("a"), ref("k"), {}}});
  mcl.elements.push_back({ast::Task{ref("b"), ref("q"), {}}});
  return write_xml(ast::Document{mcl});
}

TEST(XmlFastPath, TakesWrittenDocuments) {
  std::string text = written();
  EXPECT_TRUE(same_both_ways(text)) << text;
}

TEST(XmlFastPath, TakesPlainHandWrittenDocuments) {
  const std::vector<std::string> plain = {
      "<MCL/>",
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<MCL>\n</MCL>\n",
      "<MCL><MISSION mid=\"m\"/></MCL>",
      "<MCL>\r\n\t<TRANSITION id=\"t\"\n  /><TOKEN id='k' mid='m'/><TASK mid=\"m\" id=\"x y\"/></MCL>",
      "<MCL><MISSION mid=\"m\" name=\"n\"><TRACK DIMENSION=\"1\" REFERENCE=\"INERTIAL\" RADIUS=\"1e2\">"
      "<POINT LAT=\"1\" LON=\"2\" ALT=\"3\"/><POINT LON=\"-2.5\" LAT=\".5\"/></TRACK></MISSION></MCL>",
      "<MCL><IARC id=\"i\" mission=\"m\" transition=\"t\"><CONDITION timer=\"5\"/></IARC>"
      "<IARC id=\"j\" mission=\"m\" transition=\"t\"><CONDITION onStatus=\"todo\"/><ACTION/></IARC></MCL>",
      "<MCL><OARC mission=\"m\" id=\"o\" transition=\"t\"></OARC></MCL>",
  };
  for (const std::string& text : plain) {
    SCOPED_TRACE(text);
    EXPECT_TRUE(same_both_ways(text));
  }
}

TEST(XmlFastPath, FallsBackOnAnythingElse) {
  const std::vector<std::string> other = {
      "", "  ", "<RPL/>", "<MISSION mid=\"m\"/>", "<MCL x=\"1\"/>", "<MCL><!-- c --></MCL>",
      "<!DOCTYPE MCL><MCL/>", "<MCL><?pi x?></MCL>", "<MCL>text</MCL>", "<MCL><![CDATA[ ]]></MCL>",
      "<MCL><TRANSITION id=\"a&amp;b\"/></MCL>", "<MCL><TRANSITION id=\"&#65;\"/></MCL>",
      "<MCL><TRANSITION/></MCL>", "<MCL><TRANSITION id=\"t\" x=\"1\"/></MCL>",
      "<MCL><TRANSITION id=\"t\"> </TRANSITION></MCL>", "<MCL xmlns=\"urn:x\"/>",
      "<MCL><TRANSITION xml:lang=\"en\" id=\"t\"/></MCL>",
      "<?xml version=\"1.0\" standalone=\"yes\"?><MCL/>",
      "<MCL><MISSION mid=\"m\"><TOKEN mid=\"m\" id=\"k\"/></MISSION></MCL>",
      "<MCL><MISSION mid=\"m\"><TRAVEL DIMENSION=\"0\" REFERENCE=\"INERTIAL\"/></MISSION></MCL>",
      "<MCL><MISSION mid=\"m\"><TRAVEL DIMENSION=\"3\" REFERENCE=\"INERTIAL\"><POINT LAT=\"1\" LON=\"2\"/></TRAVEL></MISSION></MCL>",
      "<MCL><MISSION mid=\"m\"><TRAVEL DIMENSION=\"0\" REFERENCE=\"X\"><POINT LAT=\"1\" LON=\"2\"/></TRAVEL></MISSION></MCL>",
      "<MCL><MISSION mid=\"m\"><TRAVEL DIMENSION=\"0\" REFERENCE=\"INERTIAL\"><POINT LAT=\"x\" LON=\"2\"/></TRAVEL></MISSION></MCL>",
      "<MCL><MISSION mid=\"m\"><TRAVEL DIMENSION=\"0\" REFERENCE=\"INERTIAL\"><POINT LAT=\"1\" LON=\"2\"/></TRAVEL>"
      "<TRANSITION id=\"t\"/></MISSION></MCL>",
      "<MCL><MISSION mid=\"m\"><TRANSITION id=\"t\"/><TRACK DIMENSION=\"0\" REFERENCE=\"INERTIAL\"><POINT LAT=\"1\" LON=\"2\"/></TRACK></MISSION></MCL>",
      "<MCL><IARC id=\"i\" mission=\"m\" transition=\"t\"/></MCL>",
      "<MCL><IARC id=\"i\" mission=\"m\" transition=\"t\"><ACTION/><CONDITION timer=\"1\"/></IARC></MCL>",
      "<MCL><IARC id=\"i\" mission=\"m\" transition=\"t\"><CONDITION timer=\"1\" onStatus=\"done\"/></IARC></MCL>",
      "<MCL><IARC id=\"i\" mission=\"m\" transition=\"t\"><CONDITION timer=\"1\" scope=\"task\"/></IARC></MCL>",
      "<MCL><IARC id=\"i\" mission=\"m\" transition=\"t\"><CONDITION/></IARC></MCL>",
      "<MCL><IARC id=\"i\" mission=\"m\" transition=\"t\"><CONDITION onStatus=\"DONE\"/></IARC></MCL>",
      "<MCL><IARC id=\"i\" mission=\"m\" transition=\"t\"><CONDITION timer=\"1\"/><ACTION remove=\"x\"/></IARC></MCL>",
      "<MCL><TRANSITION id=\"t\"/>", "<MCL></MCL><MCL/>", "<MCL><TRANSITION id=\"t\"/></mcl>",
      "<MCL><TRANSITION id=\"t\" id=\"u\"/></MCL>",
  };
  for (const std::string& text : other) {
    SCOPED_TRACE(text);
    EXPECT_FALSE(same_both_ways(text));
  }
}

// Random edits of a valid document: whatever the fast path accepts, it reads as the
// full path does, and what it refuses the full path reads (or reports) as before.
TEST(XmlFastPath, AgreesWithTheFullPathOnRandomEdits) {
  std::string seed = written();
  const std::vector<std::string> fragments = {
      " ", "\n", "x", "<!-- c -->", "<POINT LAT=\"1\" LON=\"2\"/>", "<ACTION/>", "<CONDITION timer=\"2\"/>",
      "<TRANSITION id=\"z\"/>", " DIMENSION=\"1\"", " scope=\"mission\"", " id=\"q\"", "\"", "/>", "<MISSION mid=\"w\">"};
  csl::testing::TestRandom random(99);
  int fast = 0;
  for (int round = 0; round < 800; ++round) {
    std::string text = csl::testing::random_markup_edit(seed, fragments, random);
    SCOPED_TRACE(text);
    if (same_both_ways(text)) ++fast;
  }
  EXPECT_GT(fast, 20);
}

}  // namespace
}  // namespace csl::frontend::testing
