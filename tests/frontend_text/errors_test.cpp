// Error classes not covered by the golden files (which hold one file per class): all
// errors of one run are reported, with locations and the file name.
#include <gtest/gtest.h>

#include "text_test_support.h"

namespace csl::frontend::testing {
namespace {

TEST(Errors, EveryErrorOfARunIsReported) {
  Parsed parsed = parse(
      "mcl {\n"
      "  transition 4\n"
      "  mission 7 = visit area (1, 2);\n"
      "  mission 8 = visit point (1, 2) radius 1 radius 2;\n"
      "  mission 20 { token 1 in 7; }\n"
      "}\n");
  EXPECT_FALSE(parsed.document);
  EXPECT_EQ(parsed.errors,
            "2:15: expected ';' after transition 4\n"
            "3:21: expected 'point' or 'line', found 'area' in mission 7\n"
            "4:43: radius given twice for mission 8\n"
            "5:22: token 1 cannot be inside composite mission 20: tokens and tasks belong at the top level of "
            "'mcl' (or in an RPL 'add')\n");
}

TEST(Errors, UpdateOfTransitionOrOutputArcSaysDeleteThenAdd) {
  EXPECT_EQ(parse("rpl { update transition 4; }").errors,
            "1:14: cannot update transition 4: only primitive missions and input arcs can be updated; "
            "use delete then add\n");
  EXPECT_EQ(parse("rpl {\n  update oarc 6: 4 -> 8;\n}").errors,
            "2:10: cannot update oarc 6: only primitive missions and input arcs can be updated; "
            "use delete then add\n");
}

TEST(Errors, DiagnosticsNameTheFile) {
  SourceManager sources;
  SourceId id = sources.add("patch.csl", "rpl { delete 7 }");
  Diagnostics diagnostics;
  EXPECT_FALSE(read_text(sources, id, diagnostics));
  ASSERT_EQ(diagnostics.all().size(), 1u);
  const Diagnostic& d = diagnostics.all()[0];
  EXPECT_EQ(d.location.file, id);
  EXPECT_EQ(d.location.line, 1u);
  EXPECT_EQ(d.location.column, 16u);
  EXPECT_EQ(d.message, "expected ';', found '}' in delete 7");
}

TEST(Errors, UnterminatedStringStillParsesTheRest) {
  EXPECT_EQ(parse("mcl {\n  transition \"abc\n;\n  transition 5\n}").errors,
            "2:14: unterminated string: missing '\"' before the end of the line\n"
            "4:15: expected ';' after transition 5\n");
}

}  // namespace
}  // namespace csl::frontend::testing
