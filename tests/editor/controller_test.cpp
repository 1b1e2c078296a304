// RPL patches resolve their ids against a controller: the nearest MCL file, or the one
// the editor names (initializationOptions.controller).
#include <gtest/gtest.h>

#include <filesystem>

#include "editor/document_analysis.h"
#include "tests/common/temp_dir.h"

namespace csl::editor {
namespace {

namespace fs = std::filesystem;

// A temporary folder (tests/common/temp_dir.h) with a patches/ folder in it.
struct TempFolder : test::TempDir {
  TempFolder() : test::TempDir("csl-editor-test") { fs::create_directories(path() / "patches"); }
};

const char* kController = "mcl {\n  mission 7 = visit point (1, 2);\n}\n";
const char* kPatch = "rpl {\n  delete 7;\n}\n";

bool mentions(const AnalysedDocument& doc, const std::string& text) {
  for (const Diagnostic& d : doc.diagnostics) {
    if (d.message.find(text) != std::string::npos) return true;
  }
  return false;
}

TEST(Controller, IsTheNearestMclFileAboveThePatch) {
  TempFolder dir;
  const std::string controller = dir.write("b-controller.csl", kController);
  dir.write("a-patch.csl", kPatch);  // an RPL file first by name: not a controller
  const std::string patch = dir.write("patches/1.csl", kPatch);
  EXPECT_EQ(find_controller(patch), controller);
  auto doc = analyse_document(patch, kPatch, {});
  EXPECT_EQ(doc->controller_path, controller);
  EXPECT_TRUE(doc->diagnostics.empty()) << doc->diagnostics.front().message;
  ASSERT_NE(doc->index.declaration(IdSpace::Element, "7"), nullptr);
}

TEST(Controller, NamedByTheEditorWinsAndItsIdsAreChecked) {
  TempFolder dir;
  dir.write("near.csl", kController);
  const std::string other = dir.write("other.csl", "mcl {\n  mission 8 = visit point (1, 2);\n}\n");
  const std::string patch = dir.write("patches/1.csl", kPatch);
  AnalysisSettings settings;
  settings.controller = other;
  auto doc = analyse_document(patch, kPatch, settings);
  EXPECT_EQ(doc->controller_path, other);
  EXPECT_TRUE(mentions(*doc, "7")) << "7 is not in the named controller";
}

}  // namespace
}  // namespace csl::editor
