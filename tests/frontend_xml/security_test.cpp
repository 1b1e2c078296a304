// Hostile input: empty and binary files, huge and deeply nested documents, entity
// bombs and external entities. Each ends with a clear error (or success), quickly,
// without a crash, without touching the network or the file system.
#include <gtest/gtest.h>
#include <libxml/xmlerror.h>

#include <chrono>
#include <string>

#include "frontend/xml/limits.h"
#include "xml_test_support.h"

namespace csl::frontend::testing {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

TEST(HostileXml, EmptyAndBlankFiles) {
  for (std::string text : {"", "   \n\t\r\n"}) {
    ReadResult r = read_text(text);
    EXPECT_FALSE(r.document);
    EXPECT_EQ(r.messages(), std::vector<std::string>{
                                "1:1: error: empty document: expected a <MCL> or <RPL> root element"});
  }
}

TEST(HostileXml, BinaryGarbage) {
  std::string garbage;
  for (int i = 0; i < 4096; ++i) garbage += static_cast<char>((i * 131 + 7) % 256);
  ReadResult r = read_text(garbage);
  EXPECT_FALSE(r.document);
  EXPECT_TRUE(r.diagnostics.has_errors());

  std::string nul = "<MCL>";
  nul += '\0';
  nul += "<TRANSITION id='t'/></MCL>";
  ReadResult with_nul = read_text(nul);
  EXPECT_FALSE(with_nul.document);
  ASSERT_TRUE(with_nul.diagnostics.has_errors());
  EXPECT_EQ(with_nul.diagnostics.all()[0].location.line, 1u) << with_nul.all_messages();

  ReadResult in_attribute = read_text(std::string("<MCL><TRANSITION id='a\0b'/></MCL>", 33));
  EXPECT_FALSE(in_attribute.document);
  ReadResult bad_utf8 = read_text("<MCL><TRANSITION id='\xff\xfe'/></MCL>");
  EXPECT_FALSE(bad_utf8.document);
  EXPECT_TRUE(bad_utf8.diagnostics.has_errors());
}

XmlReadOptions limited(std::size_t max_bytes, std::size_t max_elements) {
  XmlReadOptions options;
  options.limits = XmlLimits{max_bytes, max_elements};
  return options;
}

TEST(HostileXml, InputOverTheByteLimitIsRefusedQuickly) {
  std::string huge = "<MCL>";
  while (huge.size() < (3u << 20)) huge += "<TRANSITION id=\"t\"/>";
  huge += "</MCL>";
  auto start = Clock::now();
  ReadResult r = read_text(std::move(huge), "test.xml", limited(2u << 20, 4'000'000));
  EXPECT_LT(seconds_since(start), 5.0);
  EXPECT_FALSE(r.document);
  ASSERT_EQ(r.diagnostics.error_count(), 1u);
  EXPECT_NE(r.error_containing("the file is too large for the XML reader"), nullptr)
      << r.all_messages();
}

TEST(HostileXml, TooManyElementsStopsTheParser) {
  std::string many = "<MCL>";
  for (int i = 0; i < 2000; ++i) many += "<TASK mid='m' id='t'/>";
  many += "</MCL>";
  ReadResult r = read_text(std::move(many), "test.xml", limited(1u << 20, 1000));
  EXPECT_FALSE(r.document);
  EXPECT_NE(r.error_containing("too many elements: the XML reader accepts at most 1000"), nullptr)
      << r.all_messages();
}

TEST(HostileXml, TheDefaultLimitsAdmitAMillionElementsAndHonestBigFiles) {
  // Size limits stop bombs (entities are refused outright), not big controllers.
  EXPECT_GE(XmlLimits{}.max_elements, 1'000'000u);
  EXPECT_GE(XmlLimits{}.max_bytes, std::size_t{100} << 20);
}

TEST(HostileXml, LargeValidDocumentIsRead) {
  std::string big = "<MCL>";
  for (int i = 0; i < 50000; ++i) big += "<TRANSITION id='t" + std::to_string(i) + "'/>\n";
  big += "</MCL>";
  auto start = Clock::now();
  ReadResult r = read_text(std::move(big));
  EXPECT_LT(seconds_since(start), 10.0);
  ASSERT_TRUE(r.document) << r.all_messages();
  const auto& mcl = std::get<ast::MclDocument>(r.document->body);
  EXPECT_EQ(mcl.elements.size(), 50000u);
  EXPECT_EQ(mcl.elements.back().location().line, 50000u);
}

TEST(HostileXml, NestingTenThousandDeep) {
  std::string deep = "<MCL>";
  for (int i = 0; i < 10000; ++i) deep += "<MISSION mid='m" + std::to_string(i) + "'>";
  for (int i = 0; i < 10000; ++i) deep += "</MISSION>";
  deep += "</MCL>";
  auto start = Clock::now();
  ReadResult r = read_text(std::move(deep));
  EXPECT_LT(seconds_since(start), 5.0);
  EXPECT_FALSE(r.document);
  EXPECT_NE(r.error_containing("elements are nested too deeply (more than 256 levels)"), nullptr)
      << r.all_messages();
}

TEST(HostileXml, NestingJustBelowTheLimitIsRead) {
  std::string deep = "<MCL>";
  for (int i = 0; i < 200; ++i) deep += "<MISSION mid='m" + std::to_string(i) + "'>";
  for (int i = 0; i < 200; ++i) deep += "</MISSION>";
  deep += "</MCL>";
  ReadResult r = read_text(std::move(deep));
  EXPECT_TRUE(r.document) << r.all_messages();
}

TEST(HostileXml, BillionLaughsIsRejectedNotExpanded) {
  auto start = Clock::now();
  ReadResult r = read_data("billion_laughs.xml");
  EXPECT_LT(seconds_since(start), 5.0);  // expanded, it would not end (nor fit in memory)
  EXPECT_FALSE(r.document);
  EXPECT_EQ(r.messages(),
            std::vector<std::string>{
                "3:21: error: the DOCTYPE declares entity 'lol'; CSL documents may not declare "
                "entities (entities are never expanded or fetched)"});
}

TEST(HostileXml, ExternalEntitiesAreNeverFetched) {
  ReadResult file = read_data("external_entity.xml");
  EXPECT_FALSE(file.document);
  for (const Diagnostic& d : file.diagnostics.all()) {
    EXPECT_EQ(d.message.find("root:"), std::string::npos) << d.message;
  }
  EXPECT_NE(file.error_containing("declares entity 'secret'"), nullptr) << file.all_messages();

  auto start = Clock::now();
  ReadResult remote = read_data("external_parameter_entity.xml");
  EXPECT_LT(seconds_since(start), 5.0);  // a fetch would wait on the network
  EXPECT_FALSE(remote.document);
  EXPECT_NE(remote.error_containing("declares entity 'remote'"), nullptr) << remote.all_messages();
}

TEST(HostileXml, ExternalSubsetIsNotLoaded) {
  ReadResult r = read_data("external_subset.xml");
  EXPECT_FALSE(r.document);
  EXPECT_NE(r.error_containing("undeclared"), nullptr) << r.all_messages();
  // A DOCTYPE naming an external DTD but using no entity is fine: the CSL DTD is used.
  ReadResult plain =
      read_text("<!DOCTYPE MCL SYSTEM \"file:///etc/passwd\"><MCL><TRANSITION id='t'/></MCL>");
  EXPECT_TRUE(plain.document) << plain.all_messages();
}

TEST(HostileXml, InternalSubsetIsIgnoredWithAWarning) {
  ReadResult r = read_text(
      "<!DOCTYPE MCL [<!ELEMENT MCL ANY><!ATTLIST TRANSITION extra CDATA 'x'>]>"
      "<MCL><TRANSITION id='t'/></MCL>");
  ASSERT_TRUE(r.document) << r.all_messages();
  EXPECT_EQ(r.diagnostics.warning_count(), 1u);
  ReadResult invalid = read_text("<!DOCTYPE MCL [<!ELEMENT MCL ANY>]><MCL><FOO/></MCL>");
  EXPECT_FALSE(invalid.document);  // our DTD, not the document's, decides
}

int g_foreign_calls = 0;
void foreign_handler(void*, xmlErrorPtr) { ++g_foreign_calls; }

TEST(HostileXml, ErrorHandlersAreRestored) {
  int marker = 0;
  xmlSetStructuredErrorFunc(&marker, foreign_handler);
  g_foreign_calls = 0;
  ReadResult r = read_data("bad_many_errors.xml");
  ReadResult m = read_data("malformed.xml");
  EXPECT_FALSE(r.document);
  EXPECT_EQ(g_foreign_calls, 0);
  EXPECT_EQ(xmlStructuredError, foreign_handler);
  EXPECT_EQ(xmlStructuredErrorContext, &marker);
  xmlSetStructuredErrorFunc(nullptr, nullptr);
}

}  // namespace
}  // namespace csl::frontend::testing
