// Canonical output: exact text, order, escaping, validity (xmllint) and the fixed point
// write(read(write(d))) == write(d).
#include <gtest/gtest.h>

#include <filesystem>

#include "frontend/xml/dtd.h"
#include "frontend/xml/xml_writer.h"
#include "xml_test_support.h"

namespace csl::frontend::testing {
namespace {

std::string canonical(const std::string& text) {
  ReadResult r = read_text(text);
  EXPECT_TRUE(r.document) << r.all_messages();
  return r.document ? write_xml(*r.document) : std::string{};
}

TEST(WriteXml, PaperExample) {
  ReadResult r = read_data("paper_example.xml");
  ASSERT_TRUE(r.document);
  EXPECT_EQ(write_xml(*r.document),
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
            "<MCL>\n"
            "  <MISSION mid=\"7\">\n"
            "    <TRAVEL DIMENSION=\"0\" REFERENCE=\"INERTIAL\">\n"
            "      <POINT LAT=\"35.7163\" LON=\"-120.7679\"/>\n"
            "    </TRAVEL>\n"
            "  </MISSION>\n"
            "  <TOKEN mid=\"7\" id=\"352\"/>\n"
            "</MCL>\n");
}

TEST(WriteXml, CanonicalOrderAttributesAndDefaults) {
  EXPECT_EQ(canonical("<MCL><TASK id='k' mid='m'/><TOKEN id='j' mid='m'/>"
                      "<MISSION name='n' mid='c'><MISSION mid='x'/><OARC mission='m' "
                      "transition='t' id='o'/><IARC transition='t' mission='m' id='a'>"
                      "<CONDITION onStatus='todo'/></IARC><TRANSITION id='t'/></MISSION>"
                      "<OARC mission='m' transition='t' id='o2'/><TRANSITION id='t2'/>"
                      "<TRANSITION id='t1'/></MCL>"),
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
            "<MCL>\n"
            "  <TRANSITION id=\"t2\"/>\n"
            "  <TRANSITION id=\"t1\"/>\n"
            "  <OARC id=\"o2\" transition=\"t\" mission=\"m\"/>\n"
            "  <MISSION mid=\"c\" name=\"n\">\n"
            "    <TRANSITION id=\"t\"/>\n"
            "    <IARC id=\"a\" mission=\"m\" transition=\"t\">\n"
            "      <CONDITION onStatus=\"todo\" scope=\"task\"/>\n"
            "      <ACTION remove=\"one\"/>\n"
            "    </IARC>\n"
            "    <OARC id=\"o\" transition=\"t\" mission=\"m\"/>\n"
            "    <MISSION mid=\"x\"/>\n"
            "  </MISSION>\n"
            "  <TOKEN mid=\"m\" id=\"j\"/>\n"
            "  <TASK mid=\"m\" id=\"k\"/>\n"
            "</MCL>\n");
}

TEST(WriteXml, RplKeepsCommandOrder) {
  EXPECT_EQ(canonical("<RPL><DELETE_ACTION kind='TASK' id='b'/><ADD_ACTION parent='p'>"
                      "<TRANSITION id='t'/></ADD_ACTION><UPDATE_ACTION id='a'><IARC id='a' "
                      "mission='m' transition='t'><CONDITION timer='2.5'/></IARC>"
                      "</UPDATE_ACTION><DELETE_ACTION id='a'/></RPL>"),
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
            "<RPL>\n"
            "  <DELETE_ACTION id=\"b\" kind=\"TASK\"/>\n"
            "  <ADD_ACTION parent=\"p\">\n"
            "    <TRANSITION id=\"t\"/>\n"
            "  </ADD_ACTION>\n"
            "  <UPDATE_ACTION id=\"a\">\n"
            "    <IARC id=\"a\" mission=\"m\" transition=\"t\">\n"
            "      <CONDITION timer=\"2.5\"/>\n"
            "      <ACTION remove=\"one\"/>\n"
            "    </IARC>\n"
            "  </UPDATE_ACTION>\n"
            "  <DELETE_ACTION id=\"a\"/>\n"
            "</RPL>\n");
  EXPECT_EQ(canonical("<RPL/>"), "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<RPL/>\n");
}

TEST(WriteXml, NumbersAreFormattedCanonically) {
  std::string out = canonical(
      "<MCL><MISSION mid='m'><TRACK DIMENSION='2' REFERENCE='INERTIAL' RADIUS='1.50' "
      "WIDTH='1e1'><POINT LAT='+01.250' LON='-0' ALT='100.0'/><POINT LAT='0.1' LON='2'/>"
      "<POINT LAT='3' LON='4'/></TRACK></MISSION></MCL>");
  EXPECT_NE(out.find("<TRACK DIMENSION=\"2\" REFERENCE=\"INERTIAL\" RADIUS=\"1.5\" WIDTH=\"10\">"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("<POINT LAT=\"1.25\" LON=\"0\" ALT=\"100\"/>"), std::string::npos) << out;
}

TEST(WriteXml, EscapingRoundTrips) {
  ast::MclDocument mcl;
  ast::Mission mission;
  mission.mid.text = "a<b>&\"c'\td\ne";
  mission.name = std::string("bell\x07 and \xff bad utf8, caf\xc3\xa9");
  mcl.elements.push_back(ast::Element{mission});
  std::string out = write_xml(ast::Document{mcl});
  EXPECT_NE(out.find("mid=\"a&lt;b&gt;&amp;&quot;c'&#9;d&#10;e\""), std::string::npos) << out;
  EXPECT_EQ(xmllint_errors(out), std::string{});
  ReadResult r = read_text(out);
  ASSERT_TRUE(r.document) << r.all_messages();
  const auto& back = std::get<ast::Mission>(std::get<ast::MclDocument>(r.document->body).elements[0].node);
  EXPECT_EQ(back.mid.text, mission.mid.text);
  EXPECT_EQ(*back.name, "bell\xef\xbf\xbd and \xef\xbf\xbd bad utf8, caf\xc3\xa9");
  EXPECT_EQ(write_xml(*r.document), out);
}

// Every valid document in tests/frontend_xml/data and examples/: canonical output is
// valid against the DTD file (xmllint) and a fixed point.
TEST(WriteXml, ExamplesAreValidAndFixedPoints) {
  namespace fs = std::filesystem;
  std::vector<fs::path> files;
  for (const char* dir : {"/tests/frontend_xml/data", "/examples"}) {
    fs::path root = fs::path(CSL_SOURCE_DIR) / fs::path(dir).relative_path();
    if (!fs::exists(root)) continue;
    for (const auto& entry : fs::recursive_directory_iterator(root)) {
      if (entry.path().extension() == ".xml") files.push_back(entry.path());
    }
  }
  int checked = 0;
  for (const fs::path& file : files) {
    ReadResult r = read_text(read_file(file.string()), file.string());
    if (!r.document) continue;  // the bad_ inputs
    ++checked;
    std::string once = write_xml(*r.document);
    EXPECT_EQ(xmllint_errors(once), std::string{}) << file;
    ReadResult again = read_text(once);
    ASSERT_TRUE(again.document) << file << "\n" << again.all_messages();
    EXPECT_EQ(write_xml(*again.document), once) << file;
    // The input itself is valid for xmllint too (the DTD is what users validate with).
    EXPECT_EQ(xmllint_errors(read_file(file.string())), std::string{}) << file;
  }
  EXPECT_GE(checked, 3);
}

TEST(WriteXml, EmbeddedDtdsAreTheRepositoryFiles) {
  EXPECT_EQ(csl_dtd(), read_file(std::string(CSL_SOURCE_DIR) + "/frontend/xml/csl.dtd"));
  EXPECT_EQ(csl_state_dtd(),
            read_file(std::string(CSL_SOURCE_DIR) + "/frontend/xml/csl-state.dtd"));
}

}  // namespace
}  // namespace csl::frontend::testing
