// POST /api/v1/convert (server/convert_route.h, docs/SERVER.md "API"): the page's one way
// between the text syntax and XML, the same writers as cslc to-xml / to-text.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "server/convert_route.h"

namespace csl::server {
namespace {

constexpr const char* kController = R"(mcl {
  transition t1;
  iarc a1: visit1 -> t1 when done scope task remove one;
  oarc o1: t1 -> line1;
  mission visit1 = visit point (35.71, -120.77);
  mission line1 = visit line (35.7, -120.76) (35.71, -120.75);
  token k1 in visit1;
}
)";

TEST(ConvertRoute, WritesAControllerAsXmlAndThatXmlBackAsTheSameText) {
  const ConvertAnswer xml = convert_document(kController, "text/plain", "xml", {});
  ASSERT_EQ(xml.status, 200) << xml.body;
  EXPECT_EQ(xml.content_type, "application/xml");
  EXPECT_NE(xml.body.find("<MISSION mid=\"visit1\">"), std::string::npos) << xml.body;
  EXPECT_NE(xml.body.find("<TOKEN mid=\"visit1\" id=\"k1\"/>"), std::string::npos) << xml.body;
  const ConvertAnswer text = convert_document(xml.body, "application/xml", "text", {});
  ASSERT_EQ(text.status, 200) << text.body;
  EXPECT_EQ(text.body, kController);
}

TEST(ConvertRoute, ConvertsAPatchWithItsCommandsInOrder) {
  const ConvertAnswer xml = convert_document(
      "rpl {\n  delete mission 1;\n  add into C: transition t2;\n}\n", "text/x-csl", "xml", {});
  ASSERT_EQ(xml.status, 200) << xml.body;
  EXPECT_LT(xml.body.find("<DELETE_ACTION"), xml.body.find("<ADD_ACTION parent=\"C\">"))
      << xml.body;
}

TEST(ConvertRoute, RefusesADocumentThatDoesNotCheckWithTheLineOfTheError) {
  const ConvertAnswer answer = convert_document(
      "mcl {\n  mission m = visit point (1, 2);\n  token k in nope;\n}\n", "text/plain", "xml", {});
  EXPECT_EQ(answer.status, 422);
  const auto body = nlohmann::json::parse(answer.body);
  ASSERT_FALSE(body["diagnostics"].empty()) << answer.body;
  EXPECT_EQ(body["diagnostics"][0]["line"], 3) << answer.body;
}

TEST(ConvertRoute, RefusesAnUnknownTargetOrContentType) {
  EXPECT_EQ(convert_document(kController, "text/plain", "dot", {}).status, 400);
  EXPECT_EQ(convert_document(kController, "application/json", "xml", {}).status, 415);
}

}  // namespace
}  // namespace csl::server
