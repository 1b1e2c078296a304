#include <gtest/gtest.h>

#include "editor/document_analysis.h"

namespace csl::editor {
namespace {

const char* kController =
    "mcl {\n"
    "  transition 4;\n"
    "  iarc 5: 7 -> 4 when done scope task remove one;\n"
    "  oarc 6: 4 -> 20;\n"
    "  mission 7 = loiter point (35.7, -120.7) radius 50;\n"
    "  mission 20 {\n"
    "    transition 21;\n"
    "    oarc 22: 21 -> \"sector 9\";\n"
    "    mission \"sector 9\" = visit point (1, 2);\n"
    "  }\n"
    "  token 352 in 7;\n"
    "}\n";

TEST(SymbolIndex, FindsTheDeclarationAndEveryUseOfAMission) {
  auto doc = analyse_document("a.csl", kController, {"", false});
  const SymbolIndex& index = doc->index;
  const Occurrence* use = index.occurrence_at(doc->file, 3, 11);  // the 7 of `iarc 5: 7`
  ASSERT_NE(use, nullptr);
  EXPECT_EQ(use->id, "7");
  const Declaration* d = index.declaration(IdSpace::Element, "7");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(index.occurrence(d->occurrence).location.line, 5u);
  EXPECT_EQ(index.occurrences(IdSpace::Element, "7").size(), 3u);  // declaration, iarc, token
}

TEST(SymbolIndex, ResolvesIdsAcrossCompositeScopesAndQuotedIds) {
  auto doc = analyse_document("a.csl", kController, {"", false});
  const std::vector<const Occurrence*> uses = doc->index.occurrences(IdSpace::Element, "sector 9");
  ASSERT_EQ(uses.size(), 2u);
  EXPECT_EQ(uses[0]->length, 10u);  // "sector 9" with its quotes
  const Declaration* d = doc->index.declaration(IdSpace::Element, "sector 9");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->parent, std::optional<std::string>("20"));
}

TEST(SymbolIndex, TasksHaveTheirOwnIdSpace) {
  auto doc = analyse_document("a.csl", kController, {"", false});
  EXPECT_NE(doc->index.declaration(IdSpace::Task, "352"), nullptr);
  EXPECT_EQ(doc->index.declaration(IdSpace::Element, "352"), nullptr);
}

TEST(SymbolIndex, HoverSaysWhatAnIdIs) {
  auto doc = analyse_document("a.csl", kController, {"", false});
  EXPECT_NE(doc->index.describe(IdSpace::Element, "7")->find("loiter point"), std::string::npos);
  const std::string transition = *doc->index.describe(IdSpace::Element, "4");
  EXPECT_NE(transition.find("iarc 5: 7 -> 4"), std::string::npos) << transition;
  EXPECT_NE(transition.find("oarc 6: 4 -> 20"), std::string::npos) << transition;
  EXPECT_NE(doc->index.describe(IdSpace::Task, "352")->find("mission 7"), std::string::npos);
}

TEST(SymbolIndex, XmlIdsAreTheAttributeValues) {
  auto doc = analyse_document("a.xml",
                              "<MCL>\n  <TRANSITION id=\"4\"/>\n  <MISSION mid=\"7\">\n"
                              "    <TRAVEL DIMENSION=\"0\" REFERENCE=\"INERTIAL\"><POINT LAT=\"1\" LON=\"2\"/></TRAVEL>\n  </MISSION>\n"
                              "  <TOKEN mid=\"7\" id=\"1\"/>\n</MCL>\n",
                              {"", false});
  const std::vector<const Occurrence*> uses = doc->index.occurrences(IdSpace::Element, "7");
  ASSERT_EQ(uses.size(), 2u);
  EXPECT_EQ(uses[0]->location.line, 3u);
  EXPECT_EQ(uses[0]->location.column, 17u);  // inside mid="..."
  EXPECT_EQ(uses[0]->length, 1u);
}

TEST(DocumentAnalysis, ReportsCheckErrorsAndAnalysisWarnings) {
  auto doc = analyse_document("a.csl", "mcl {\n  oarc 6: 4 -> 99;\n  transition 4;\n}\n", {"", true});
  ASSERT_FALSE(doc->diagnostics.empty());
  EXPECT_EQ(doc->diagnostics[0].location.line, 2u);
  EXPECT_NE(doc->diagnostics[0].message.find("99"), std::string::npos);

  auto dead = analyse_document("b.csl",
                               "mcl {\n  transition 4;\n  iarc 5: 7 -> 4 when done;\n"
                               "  mission 7 = visit point (1, 2);\n}\n",
                               {"", true});
  bool warning = false;
  for (const Diagnostic& d : dead->diagnostics) warning = warning || d.severity == Severity::Warning;
  EXPECT_TRUE(warning) << "a controller without tokens has dead transitions";
}

}  // namespace
}  // namespace csl::editor
