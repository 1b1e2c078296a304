// Reading files: syntax detection, and the errors for files that cannot be CSL.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "frontend/load.h"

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

TEST(Loader, HundredMegabyteFileIsRefusedBeforeParsing) {
  std::filesystem::path big = std::filesystem::temp_directory_path() / ("csl_loader_100mb_" + std::to_string(::getpid()) + ".xml");
  {
    std::ofstream out(big, std::ios::binary);
    out << "<MCL>";
    std::string chunk(1 << 20, ' ');
    for (int i = 0; i < 100; ++i) out << chunk;
    out << "</MCL>";
  }
  SourceManager sources;
  Diagnostics diagnostics;
  EXPECT_FALSE(frontend::load(sources, big.string(), diagnostics));
  EXPECT_THAT(diagnostics.all().at(0).message, HasSubstr("the limit is 64.0 MiB"));
  std::filesystem::remove(big);
}

}  // namespace
}  // namespace csl
