// The conservative stand-in for DTD validation (frontend/xml/dtd_precheck.h): whenever
// it says a document is plainly valid, libxml2's validation finds nothing; and it says
// so for the documents the writer produces (the common case it exists for).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "frontend/xml/dtd.h"
#include "frontend/xml/dtd_precheck.h"
#include "frontend/xml/libxml_ptr.h"
#include "frontend/xml/xml_writer.h"
#include "xml_test_support.h"
#include "tests/common/random_edits.h"

namespace csl::frontend::testing {
namespace {

using xml_detail::DocPtr;
using xml_detail::DtdPtr;
using xml_detail::ValidCtxtPtr;

void count_error(void* errors, xmlErrorPtr) { ++*static_cast<int*>(errors); }
void ignore(void*, const char*, ...) {}

DtdPtr load_dtd(std::string_view text) {
  xmlParserInputBufferPtr buffer =
      xmlParserInputBufferCreateMem(text.data(), static_cast<int>(text.size()), XML_CHAR_ENCODING_UTF8);
  return DtdPtr(xmlIOParseDTD(nullptr, buffer, XML_CHAR_ENCODING_UTF8));
}

struct Verdict {
  bool parsed = false;
  bool plain = false;      // plainly_valid
  bool valid = false;      // xmlValidateDtd
  int messages = 0;        // what xmlValidateDtd reported (errors and warnings)
};

Verdict judge(const std::string& text, std::string_view dtd_text) {
  Verdict v;
  int errors = 0;
  xml_detail::ErrorHandlerGuard guard(&errors, count_error);
  xmlSetGenericErrorFunc(nullptr, ignore);
  DocPtr doc(xmlReadMemory(text.data(), static_cast<int>(text.size()), "t.xml", nullptr,
                           XML_PARSE_NONET | XML_PARSE_BIG_LINES | XML_PARSE_COMPACT));
  if (!doc || xmlDocGetRootElement(doc.get()) == nullptr) return v;
  v.parsed = true;
  DtdPtr dtd = load_dtd(dtd_text);
  v.plain = xml_detail::plainly_valid(doc.get(), dtd.get());
  errors = 0;
  ValidCtxtPtr validator(xmlNewValidCtxt());
  validator->error = nullptr;
  validator->warning = nullptr;
  v.valid = xmlValidateDtd(validator.get(), doc.get(), dtd.get()) == 1;
  v.messages = errors;
  return v;
}

void expect_sound(const std::string& text, std::string_view dtd) {
  Verdict v = judge(text, dtd);
  if (v.plain) {
    EXPECT_TRUE(v.valid) << text;
    EXPECT_EQ(v.messages, 0) << text;
  }
}

std::string canonical() {
  ast::MclDocument mcl;
  auto ref = [](std::string s) { return ast::Ref{std::move(s), {}}; };
  ast::Mission a;
  a.mid = ref("a");
  a.name = "first";
  ast::Primitive p;
  p.points.push_back(ast::Point{35.0, -120.0, 10.0, {}});
  p.radius = 5;
  a.primitive = p;
  ast::Mission composite;
  composite.mid = ref("c");
  composite.children.push_back({ast::Transition{ref("t"), {}}});
  ast::InputArc in;
  in.id = ref("i");
  in.mission = ref("a");
  in.transition = ref("t");
  composite.children.push_back({in});
  ast::InputArc timer = in;
  timer.id = ref("j");
  timer.condition.test = ast::TimerCondition{3};
  composite.children.push_back({timer});
  composite.children.push_back({ast::OutputArc{ref("o"), ref("t"), ref("a"), {}}});
  composite.children.push_back({a});
  mcl.elements.push_back({composite});
  mcl.elements.push_back({ast::Token{ref("a"), ref("k"), {}}});
  mcl.elements.push_back({ast::Task{ref("a"), ref("q"), {}}});
  return write_xml(ast::Document{mcl});
}

TEST(DtdPrecheck, WrittenDocumentsArePlainlyValid) {
  Verdict v = judge(canonical(), csl_dtd());
  EXPECT_TRUE(v.plain);
  EXPECT_TRUE(v.valid);
  EXPECT_EQ(v.messages, 0);
}

TEST(DtdPrecheck, NeverSaysValidWhenLibxml2Disagrees) {
  int files = 0;
  for (const char* dir : {"examples", "tests", "docs"}) {
    std::filesystem::path root = std::filesystem::path(CSL_SOURCE_DIR) / dir;
    if (!std::filesystem::exists(root)) continue;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
      if (entry.path().extension() != ".xml") continue;
      SCOPED_TRACE(entry.path().string());
      std::string text = read_file(entry.path().string());
      expect_sound(text, csl_dtd());
      expect_sound(text, csl_state_dtd());
      ++files;
    }
  }
  EXPECT_GT(files, 10);
}

TEST(DtdPrecheck, SoundOnHandWrittenEdgeCases) {
  const std::string head = "<MCL>";
  const std::vector<std::string> cases = {
      "<MCL/>",
      "<MCL> </MCL>",
      "<MCL><TRANSITION id=\"t\"> </TRANSITION></MCL>",
      "<MCL><TRANSITION id=\"t\"><!-- c --></TRANSITION></MCL>",
      "<MCL><!-- c --><TRANSITION id=\"t\"/></MCL>",
      "<MCL><TRANSITION/></MCL>",
      "<MCL><TRANSITION id=\"\"/></MCL>",
      "<MCL><TRANSITION id=\"t\" x=\"1\"/></MCL>",
      "<MCL><MISSION mid=\"m\"/></MCL>",
      "<MCL><MISSION mid=\"m\"><TRAVEL DIMENSION=\"0\" REFERENCE=\"INERTIAL\"/></MISSION></MCL>",
      "<MCL><MISSION mid=\"m\"><TRAVEL DIMENSION=\"3\" REFERENCE=\"INERTIAL\"><POINT LAT=\"1\" LON=\"2\"/></TRAVEL></MISSION></MCL>",
      "<MCL><MISSION mid=\"m\"><TRAVEL DIMENSION=\" 0\" REFERENCE=\"INERTIAL\"><POINT LAT=\"1\" LON=\"2\"/></TRAVEL></MISSION></MCL>",
      "<MCL><MISSION mid=\"m\"><TRAVEL DIMENSION=\"0\" REFERENCE=\"INERTIAL\"><POINT LAT=\"1\" LON=\"2\"/></TRAVEL><TRACK DIMENSION=\"0\" REFERENCE=\"INERTIAL\"><POINT LAT=\"1\" LON=\"2\"/></TRACK></MISSION></MCL>",
      "<MCL><MISSION mid=\"m\"><TRAVEL DIMENSION=\"0\" REFERENCE=\"INERTIAL\"><POINT LAT=\"1\" LON=\"2\"/></TRAVEL><TRANSITION id=\"t\"/></MISSION></MCL>",
      "<MCL><IARC id=\"i\" mission=\"m\" transition=\"t\"/></MCL>",
      "<MCL><IARC id=\"i\" mission=\"m\" transition=\"t\"><ACTION/><CONDITION/></IARC></MCL>",
      "<MCL><IARC id=\"i\" mission=\"m\" transition=\"t\"><CONDITION/><ACTION/><ACTION/></IARC></MCL>",
      "<MCL><IARC id=\"i\" mission=\"m\" transition=\"t\"><CONDITION onStatus=\"DONE\"/></IARC></MCL>",
      "<MCL><IARC id=\"i\" mission=\"m\" transition=\"t\"><CONDITION onStatus=\"done\" scope=\"task\"/><ACTION remove=\"all\"/></IARC></MCL>",
      "<MCL><TOKEN mid=\"m\" id=\"k\">x</TOKEN></MCL>",
      "<MCL><TOKEN mid=\"m\" id=\"k\"><![CDATA[x]]></TOKEN></MCL>",
      "<MCL xmlns=\"urn:x\"><TOKEN mid=\"m\" id=\"k\"/></MCL>",
      "<MCL xmlns:a=\"urn:x\"><a:TOKEN mid=\"m\" id=\"k\"/></MCL>",
      "<MCL><TOKEN xml:lang=\"en\" mid=\"m\" id=\"k\"/></MCL>",
      "<?xml version=\"1.0\" standalone=\"yes\"?><MCL> <TOKEN mid=\"m\" id=\"k\"/> </MCL>",
      "<!DOCTYPE MCL><MCL/>",
      "<!DOCTYPE X [<!ELEMENT MCL ANY>]><MCL>text</MCL>",
      "<MCL><TOKEN mid=\"a&amp;b\" id=\"k\"/></MCL>",
      "<MCL><TOKEN mid=\"m\" id=\"k\"/>text</MCL>",
      "<MCL><POINT LAT=\"1\" LON=\"2\"/></MCL>",
      "<POINT LAT=\"1\" LON=\"2\"/>",
      "<RPL><ADD_ACTION><TOKEN mid=\"m\" id=\"k\"/></ADD_ACTION></RPL>",
      "<RPL><DELETE_ACTION id=\"x\" kind=\"MISSION\"/><UPDATE_ACTION id=\"i\"><IARC id=\"i\" mission=\"m\" transition=\"t\"><CONDITION timer=\"1\"/></IARC></UPDATE_ACTION></RPL>",
      "<UNKNOWN/>",
  };
  int plain = 0;
  for (const std::string& text : cases) {
    SCOPED_TRACE(text);
    expect_sound(text, csl_dtd());
    if (judge(text, csl_dtd()).plain) ++plain;
  }
  EXPECT_GT(plain, 3);
}

// Random edits of a valid document (insertions of markup fragments, deletions,
// duplications): the precheck never claims validity libxml2 would deny.
TEST(DtdPrecheck, SoundOnRandomEdits) {
  const std::string seed = canonical();
  const std::vector<std::string> fragments = {
      " ", "\n", "x", "<!-- c -->", "<POINT LAT=\"1\" LON=\"2\"/>", "<ACTION/>", "<CONDITION/>",
      "<TRANSITION id=\"z\"/>", " DIMENSION=\"1\"", " scope=\"mission\"", " id=\"q\"", "&amp;", "<?pi x?>"};
  csl::testing::TestRandom random(7);
  int plain = 0;
  for (int round = 0; round < 1500; ++round) {
    std::string text = csl::testing::random_markup_edit(seed, fragments, random);
    Verdict v = judge(text, csl_dtd());
    if (v.plain) {
      ++plain;
      EXPECT_TRUE(v.valid) << text;
      EXPECT_EQ(v.messages, 0) << text;
    }
  }
  EXPECT_GT(plain, 20);
}

}  // namespace
}  // namespace csl::frontend::testing
