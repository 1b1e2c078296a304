// RPL patches resolve their ids against a controller: the nearest MCL file, or the one
// the editor names (initializationOptions.controller).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "editor/document_analysis.h"

namespace csl::editor {
namespace {

namespace fs = std::filesystem;

// A per-process temporary folder, removed at the end of the test.
class TempFolder {
 public:
  TempFolder() : path_(fs::temp_directory_path() / ("csl_editor_test_" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_ / "patches");
  }
  ~TempFolder() { fs::remove_all(path_); }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path_ / name, std::ios::binary) << text;
    return (path_ / name).string();
  }

 private:
  fs::path path_;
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
