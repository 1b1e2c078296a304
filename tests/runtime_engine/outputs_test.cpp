// The output documents (outputs.h): a file is rewritten only when its text changed, and a
// text once handed out (to the operator server's snapshots) never changes.
#include <gtest/gtest.h>

#include <map>

#include "frontend/load.h"
#include "runtime/engine/outputs.h"
#include "tests/runtime_engine/engine_fixture.h"

namespace csl::runtime {
namespace {

// Counts the writes of each file and keeps nothing.
class CountingWriter final : public FileWriter {
 public:
  using FileWriter::write_atomic;
  WriteResult write_atomic(const std::string& path, std::string_view, mode_t) override {
    ++writes[std::filesystem::path(path).filename().string()];
    return {};
  }
  std::map<std::string, int> writes;
};

CslState state_of(const std::string& text) {
  SourceManager sources;
  Diagnostics diags;
  auto doc = frontend::parse(sources, sources.add("t.csl", text), diags, frontend::Syntax::Text);
  EXPECT_TRUE(doc) << text;
  auto state = CslState::load(std::get<ast::MclDocument>(doc->body), 0, diags);
  EXPECT_TRUE(state) << text;
  return std::move(*state);
}

TEST(OutputWriter, RewritesADocumentOnlyWhenItsTextChanged) {
  CountingWriter writer;
  OutputWriter outputs("out", writer);
  const CslState one = state_of("mcl {\n  mission A = visit point (35.7, -120.7);\n}\n");
  std::string error;
  ASSERT_TRUE(outputs.write_all(one, 0, error)) << error;
  EXPECT_EQ(writer.writes["controller.xml"], 1);
  ASSERT_TRUE(outputs.refresh(one, 0, {true, true}, error)) << error;
  EXPECT_EQ(writer.writes["controller.xml"], 1) << "the same text was written again";
  EXPECT_EQ(writer.writes["tasks.xml"], 1);
  EXPECT_EQ(writer.writes["resources.xml"], 1);
  const CslState two = state_of(
      "mcl {\n  mission A = visit point (35.7, -120.7);\n  mission B = visit point (35.8, -120.7);\n}\n");
  ASSERT_TRUE(outputs.refresh(two, 0, {true, false}, error)) << error;
  EXPECT_EQ(writer.writes["controller.xml"], 2) << "a changed controller was not written";
  EXPECT_EQ(writer.writes["resources.xml"], 1);
}

TEST(OutputWriter, LeavesATextItHandedOutAsItWasWhenTheDocumentChanges) {
  CountingWriter writer;
  OutputWriter outputs("out", writer);
  std::string error;
  ASSERT_TRUE(outputs.write_all(state_of("mcl {\n  mission A = visit point (35.7, -120.7);\n}\n"), 0,
                                error))
      << error;
  const OutputWriter::Text before = outputs.controller_text();
  const std::string copy = *before;
  const OutputWriter::Text tasks = outputs.tasks_text();
  ASSERT_TRUE(outputs.refresh(
      state_of("mcl {\n  mission B = visit point (35.8, -120.7);\n}\n"), 0, {true, false}, error))
      << error;
  EXPECT_EQ(*before, copy) << "a shared controller text changed";
  EXPECT_NE(*outputs.controller_text(), copy);
  EXPECT_EQ(outputs.tasks_text(), tasks) << "an unchanged text was replaced";
}

}  // namespace
}  // namespace csl::runtime
