// Reading files: syntax detection, and the errors for files that cannot be CSL.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "frontend/load.h"
#include "tests/common/temp_dir.h"

namespace csl {
namespace {

using testing::HasSubstr;

TEST(Loader, DetectsSyntaxByExtensionThenContent) {
  EXPECT_EQ(frontend::detect_syntax("a.xml", "mcl {}"), frontend::Syntax::Xml);
  EXPECT_EQ(frontend::detect_syntax("a.csl", "<MCL/>"), frontend::Syntax::Text);
  EXPECT_EQ(frontend::detect_syntax("-", "\xEF\xBB\xBF  \n<MCL/>"), frontend::Syntax::Xml);
  EXPECT_EQ(frontend::detect_syntax("patch", "// comment\nrpl {}"), frontend::Syntax::Text);
}

TEST(Loader, MissingFileIsAnErrorAtTheFile) {
  SourceManager sources;
  Diagnostics diagnostics;
  EXPECT_FALSE(frontend::load(sources, "/nonexistent/m.xml", diagnostics));
  ASSERT_EQ(diagnostics.error_count(), 1u);
  EXPECT_THAT(diagnostics.all()[0].message, HasSubstr("cannot open '/nonexistent/m.xml'"));
}

TEST(Loader, DirectoryIsNotAFile) {
  SourceManager sources;
  Diagnostics diagnostics;
  EXPECT_FALSE(frontend::load(sources, CSL_SOURCE_DIR, diagnostics));
  EXPECT_THAT(diagnostics.all().at(0).message, HasSubstr("is not a regular file"));
}

TEST(Loader, AFileOverTheByteLimitIsRefusedBeforeReading) {
  const test::TempDir dir("csl-loader");
  const std::string big = dir.write("big.xml", "<MCL>" + std::string(2 << 20, ' ') + "</MCL>");
  SourceManager sources;
  Diagnostics diagnostics;
  frontend::ReadOptions options;
  options.max_bytes = 1 << 20;
  EXPECT_FALSE(frontend::load(sources, big, diagnostics, options));
  EXPECT_THAT(diagnostics.all().at(0).message, HasSubstr("the limit is 1.0 MiB"));
}

TEST(Loader, TheDefaultLimitsReadAHundredThousandMissionController) {
  std::string text = "mcl {\n";
  for (int i = 0; i < 100'000; ++i) {
    text += "  mission m" + std::to_string(i) + " = visit point (35, -120);\n  token k" + std::to_string(i) +
            " in m" + std::to_string(i) + ";\n";
  }
  text += "}\n";
  const test::TempDir dir("csl-loader");
  const std::string file = dir.write("big.csl", text);
  SourceManager sources;
  Diagnostics diagnostics;
  std::optional<ast::Document> document = frontend::load(sources, file, diagnostics);
  ASSERT_TRUE(document) << (diagnostics.all().empty() ? "" : diagnostics.all()[0].message);
  EXPECT_EQ(std::get<ast::MclDocument>(document->body).elements.size(), 200'000u);
}

TEST(Loader, AReadErrorIsADiagnosticNotAnException) {
  // /proc/self/mem is a regular file of size 0 whose read fails with EIO at offset 0.
  SourceManager sources;
  Diagnostics diagnostics;
  EXPECT_FALSE(frontend::load(sources, "/proc/self/mem", diagnostics));
  ASSERT_EQ(diagnostics.error_count(), 1u);
  EXPECT_THAT(diagnostics.all()[0].message, HasSubstr("cannot read '/proc/self/mem': Input/output error"));
}

TEST(Loader, ASymbolicLinkIsRefusedWhenLinksAreNotFollowed) {
  const test::TempDir dir("csl-loader");
  const std::string link = dir / "target.csl.link";
  std::filesystem::create_symlink(dir.write("target.csl", "mcl {}\n"), link);
  SourceManager sources;
  Diagnostics followed;
  EXPECT_TRUE(frontend::read_source(sources, link, followed)) << followed.all().at(0).message;
  frontend::ReadOptions options;
  options.follow_symlinks = false;
  Diagnostics refused;
  EXPECT_FALSE(frontend::read_source(sources, link, refused, options));
  EXPECT_THAT(refused.all().at(0).message, HasSubstr("is a symbolic link"));
}

TEST(Loader, AByteOrderMarkIsAcceptedInBothSyntaxes) {
  for (const char* name : {"bom.csl", "bom.xml"}) {
    std::string body = std::string(name) == "bom.csl" ? "mcl { mission 1 = visit point (1, 2); }\n"
                                                      : "<MCL><MISSION mid=\"1\"><TRAVEL DIMENSION=\"0\" REFERENCE=\"INERTIAL\"><POINT "
                                                        "LAT=\"1\" LON=\"2\"/></TRAVEL></MISSION></MCL>\n";
    const test::TempDir dir("csl-loader");
    const std::string file = dir.write(name, "\xEF\xBB\xBF" + body);
    SourceManager sources;
    Diagnostics diagnostics;
    EXPECT_TRUE(frontend::load(sources, file, diagnostics))
        << name << ": " << (diagnostics.all().empty() ? "" : diagnostics.all()[0].message);
  }
}

}  // namespace
}  // namespace csl
