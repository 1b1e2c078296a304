#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "editor/format.h"

namespace csl::editor {
namespace {

std::optional<std::string> format(const std::string& path, const std::string& text, Diagnostics& diagnostics) {
  SourceManager sources;
  return format_source(sources, sources.add(path, text), diagnostics);
}

std::string format_ok(const std::string& path, const std::string& text) {
  Diagnostics diagnostics;
  std::optional<std::string> out = format(path, text, diagnostics);
  EXPECT_TRUE(out.has_value()) << path;
  EXPECT_FALSE(diagnostics.has_errors());
  return out.value_or("");
}

TEST(Format, KeepsEveryCommentNextToItsElement) {
  const std::string in =
      "// header\n"
      "mcl { // after mcl\n"
      "    mission 7 = loiter point (35.7, -120.7) radius 50;   // the loiter\n"
      "  /* before transition */ transition 4 ;\n"
      "  mission 20 {\n"
      "    // own line in 20\n"
      "    transition 21;\n"
      "    // closing 20\n"
      "  } // end of 20\n"
      "}\n"
      "// trailing\n";
  EXPECT_EQ(format_ok("a.csl", in),
            "// header\n"
            "mcl { // after mcl\n"
            "  /* before transition */\n"
            "  transition 4;\n"
            "  mission 7 = loiter point (35.7, -120.7) radius 50; // the loiter\n"
            "  mission 20 {\n"
            "    // own line in 20\n"
            "    transition 21;\n"
            "    // closing 20\n"
            "  } // end of 20\n"
            "}\n"
            "// trailing\n");
}

TEST(Format, ACommentInsideAnElementGoesToTheEndOfItsLine) {
  EXPECT_EQ(format_ok("a.csl", "mcl {\n  mission 8 = visit point\n    // why\n    (1, 2);\n}\n"),
            "mcl {\n  mission 8 = visit point (1, 2); // why\n}\n");
}

TEST(Format, KeepsCommentsOfRplCommands) {
  EXPECT_EQ(format_ok("p.csl", "rpl {\n// first\nadd transition 5; // five\n  delete 7;// gone\n}\n"),
            "rpl {\n  // first\n  add transition 5; // five\n  delete 7; // gone\n}\n");
}

TEST(Format, AStringWithSlashesIsNotAComment) {
  EXPECT_EQ(format_ok("a.csl", "mcl { mission 7 \"a // b\" = visit point (1, 2); }\n"),
            "mcl {\n  mission 7 \"a // b\" = visit point (1, 2);\n}\n");
}

TEST(Format, RefusesAFileThatDoesNotParse) {
  Diagnostics diagnostics;
  EXPECT_FALSE(format("a.csl", "mcl { transition 4 }\n", diagnostics));
  EXPECT_TRUE(diagnostics.has_errors());
}

TEST(Format, XmlKeepsCommentsOrderAndAttributesAndNormalisesLayout) {
  const std::string in =
      "<?xml version=\"1.0\"?>\n<!-- top -->\n<MCL>\n<MISSION mid=\"7\"   name=\"a&amp;b\">"
      "<TRAVEL DIMENSION=\"0\" REFERENCE=\"INERTIAL\"><POINT LAT=\"1\" LON=\"2\" /></TRAVEL></MISSION>\n"
      "      <!-- the transition -->\n   <TRANSITION id=\"4\"></TRANSITION>\n</MCL>\n";
  EXPECT_EQ(format_ok("a.xml", in),
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<!-- top -->\n<MCL>\n"
            "  <MISSION mid=\"7\" name=\"a&amp;b\">\n"
            "    <TRAVEL DIMENSION=\"0\" REFERENCE=\"INERTIAL\">\n"
            "      <POINT LAT=\"1\" LON=\"2\"/>\n"
            "    </TRAVEL>\n"
            "  </MISSION>\n"
            "  <!-- the transition -->\n"
            "  <TRANSITION id=\"4\"/>\n"
            "</MCL>\n");
}

// Every file of examples/ (both syntaxes): formatting twice gives what formatting once gave.
TEST(Format, IsIdempotentOnEveryExample) {
  int files = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(std::string(CSL_SOURCE_DIR) + "/examples")) {
    const std::string ext = entry.path().extension().string();
    if (ext != ".csl" && ext != ".xml") continue;
    std::ifstream in(entry.path(), std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    Diagnostics diagnostics;
    std::optional<std::string> once = format(entry.path().string(), text.str(), diagnostics);
    if (!once) continue;  // not a CSL document (e.g. a fleet file): nothing to format
    ++files;
    EXPECT_EQ(format_ok(entry.path().string(), *once), *once) << entry.path();
  }
  EXPECT_GE(files, 10);
}

}  // namespace
}  // namespace csl::editor
