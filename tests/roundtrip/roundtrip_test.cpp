// Round trips across the two syntaxes, on every example and every valid golden input:
//   XML -> text -> XML gives the canonical XML;  text -> XML -> text gives the canonical text.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "frontend/load.h"
#include "frontend/text/text_printer.h"
#include "frontend/text/text_reader.h"
#include "frontend/xml/xml_reader.h"
#include "frontend/xml/xml_writer.h"
#include "support/diagnostic_printer.h"

namespace csl {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> inputs() {
  std::vector<std::string> files;
  for (const char* dir : {"examples", "tests/golden/to-xml"}) {
    for (const auto& e : fs::recursive_directory_iterator(fs::path(CSL_SOURCE_DIR) / dir)) {
      std::string ext = e.path().extension().string();
      // examples/fleets holds Resource_State documents (fleets), not MCL/RPL.
      if (e.path().parent_path().filename() == "fleets") continue;
      if (e.is_regular_file() && (ext == ".xml" || ext == ".csl")) files.push_back(e.path().string());
    }
  }
  return files;
}

// Parses `text` in the given syntax; fails the test with the diagnostics if it does not parse.
ast::Document parse(std::string text, frontend::Syntax syntax, const std::string& what) {
  SourceManager sources;
  Diagnostics diagnostics;
  SourceId id = sources.add(what, std::move(text));
  std::optional<ast::Document> document = frontend::parse(sources, id, diagnostics, syntax);
  if (!document) {
    std::ostringstream message;
    print_diagnostics(message, sources, diagnostics);
    ADD_FAILURE() << what << " does not parse:\n" << message.str();
    return {};
  }
  return *document;
}

using Writer = std::string (*)(const ast::Document&);

// For every input: its canonical form in `canonical` syntax, written in the `other` syntax
// and read back, gives the same canonical form.
void expect_round_trip(Writer canonical, frontend::Syntax canonical_syntax, Writer other,
                       frontend::Syntax other_syntax) {
  for (const std::string& path : inputs()) {
    SCOPED_TRACE(path);
    SourceManager sources;
    Diagnostics diagnostics;
    std::optional<ast::Document> original = frontend::load(sources, path, diagnostics);
    ASSERT_TRUE(original) << path;
    std::string first = canonical(*original);
    std::string middle = other(parse(first, canonical_syntax, "first"));
    EXPECT_EQ(first, canonical(parse(middle, other_syntax, "middle")));
  }
}

TEST(RoundTrip, XmlThroughTextGivesCanonicalXml) {
  expect_round_trip(&frontend::write_xml, frontend::Syntax::Xml, &frontend::write_text,
                    frontend::Syntax::Text);
}

TEST(RoundTrip, TextThroughXmlGivesCanonicalText) {
  expect_round_trip(&frontend::write_text, frontend::Syntax::Text, &frontend::write_xml,
                    frontend::Syntax::Xml);
}

TEST(RoundTrip, BothSyntaxesOfAnExampleSayTheSame) {
  int pairs = 0;
  for (const std::string& path : inputs()) {
    if (fs::path(path).extension() != ".xml") continue;
    std::string twin = fs::path(path).replace_extension(".csl").string();
    if (!fs::exists(twin)) continue;
    ++pairs;
    SCOPED_TRACE(path);
    SourceManager sources;
    Diagnostics diagnostics;
    std::optional<ast::Document> xml = frontend::load(sources, path, diagnostics);
    std::optional<ast::Document> text = frontend::load(sources, twin, diagnostics);
    ASSERT_TRUE(xml && text);
    EXPECT_EQ(frontend::write_xml(*xml), frontend::write_xml(*text));
  }
  EXPECT_GE(pairs, 10);  // the examples and the golden to-xml cases come in both syntaxes
}

}  // namespace
}  // namespace csl
