// The fast path of the text reader (frontend/text/detail/fast_reader.h) against the
// ANTLR path: on every input, the same result, the same diagnostics, and the same AST
// down to the location of every reference. Valid inputs with every lexical form must
// take the fast path; anything invalid must fall back to ANTLR.
#include <gtest/gtest.h>

#include <filesystem>
#include <fmt/format.h>

#include "frontend/text/detail/fast_reader.h"
#include "tests/common/ast_full_dump.h"
#include "text_test_support.h"
#include "tests/common/random_edits.h"

namespace csl::frontend::testing {
namespace {

using csl::testing::full_dump;

// Both paths on one input: same diagnostics, same AST. Returns whether the fast path
// alone accepted the input.
bool same_both_ways(const std::string& text, const TextLimits& limits = {}) {
  TextLimits slow_limits = limits;
  slow_limits.fast_path = false;
  Parsed fast = parse(text, limits);
  Parsed slow = parse(text, slow_limits);
  EXPECT_EQ(fast.errors, slow.errors);
  EXPECT_EQ(full_dump(fast.document), full_dump(slow.document));
  SourceManager sources;
  SourceId id = sources.add("input.csl", text);
  return detail::fast_read(sources.file(id), id, limits).has_value();
}

TEST(FastPath, EveryCslFileOfTheRepositoryReadsTheSameBothWays) {
  int files = 0;
  for (const char* dir : {"examples", "tests", "docs"}) {
    std::filesystem::path root = std::filesystem::path(CSL_SOURCE_DIR) / dir;
    if (!std::filesystem::exists(root)) continue;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
      if (entry.path().extension() != ".csl") continue;
      SCOPED_TRACE(entry.path().string());
      same_both_ways(slurp(entry.path().string()));
      ++files;
    }
  }
  EXPECT_GT(files, 10);
}

TEST(FastPath, TakesEveryLexicalFormOfValidInput) {
  const char* valid[] = {
      "mcl { }",
      "mcl{}",
      "\xef\xbb\xbfmcl { }",  // a byte order mark is an error: falls back
      "// comment\nmcl { /* block\n comment */ transition t; }\n// end",
      "mcl {\r\n  transition t1;\r\n\ttransition \"a b\";\f transition 7; transition -1.5e+3;\r\n}",
      "mcl { mission m \"the \\\"name\\\"\\n\\t\\\\\" = visit point (1, 2); }",
      "mcl { mission m = visit point (+1.5, -.5 alt 1e2) radius 3 width 4 reference INERTIAL; }",
      "mcl { mission m = visit point (1,2) reference \"INERTIAL\"; }",
      "mcl { mission m = visit line (1,2) (3,4); mission n = sweep area (0,0) (0,1) (1,1) width 5; }",
      "mcl { mission m = loiter point (1,2) radius 50; mission n = patrol line (0,0)(1,1); }",
      "mcl { mission m = patrol area (0,0) (0,1) (1,1); }",
      "mcl { mission c \"comp\" { transition t; mission a = visit point (1,2); mission b { } "
      "iarc i: a -> t when todo; oarc o: t -> a; } }",
      "mcl { iarc i: a -> t when done scope mission remove all; iarc j: a -> t when timer 5 remove one;"
      " iarc k: a -> t when cancelled scope task; iarc l: a -> t when assigned; }",
      "mcl { token k in m; task \"x\" in \"m\"; token 1 in 2; }",
      "mcl { transition missions; transition t_1; transition _x; transition mcl2; }",
      "mcl { mission m = visit point (1.5e3,2E-2); mission n = visit point (1e5 , 2.25); }",
      "mcl { mission \"\xc3\xa9t\xc3\xa9\" = visit point (1, 2); }",
      "mcl { mission m = visit point (1,2); } ",
      "mcl { mission m = visit point at signal s radius 3; mission n = loiter point at signal \"x\"; "
      "iarc i: m -> t when signal s remove one clear; iarc j: m -> t when signal s clear; }",
  };
  for (const char* text : valid) {
    SCOPED_TRACE(text);
    // Every form, a leading byte-order mark included, takes the fast path.
    EXPECT_TRUE(same_both_ways(text));
  }
}

TEST(FastPath, FallsBackOnAnythingElse) {
  const char* other[] = {
      "",
      "   // only a comment",
      "rpl { delete m; }",
      "mcl { transition t }",
      "mcl { transition t; ",
      "mcl { transition t; } extra",
      "mcl { transition t; } }",
      "mcl { transition \"unterminated; }",
      "mcl { transition \"bad \\q escape\"; }",
      "mcl { transition \"\xff\"; }",
      "mcl { transition t; /* unterminated",
      "mcl { transition t; } /",
      "mcl { transition t#; }",
      "mcl { transition 1.; }",
      "mcl { transition .; }",
      "mcl { transition -; }",
      "mcl { transition 1e; }",
      "mcl { transition 1e+; }",
      "mcl { transition mission; }",
      "mcl { mission m = visit point (1e999, 2); }",
      "mcl { mission m = visit area (1, 2); }",
      "mcl { mission m = visit point; }",
      "mcl { mission m = visit point (1, 2) radius 1 radius 2; }",
      "mcl { mission m = visit point (1, 2) width 1 width 2; }",
      "mcl { mission m = visit point (1, 2) reference A; }",
      "mcl { mission m = visit point (1, 2) reference INERTIAL reference INERTIAL; }",
      "mcl { mission c { token k in m; } }",
      "mcl { mission c { task k in m; } }",
      "mcl { iarc i: a -> t when timer 5 scope task; }",
      "mcl { iarc i: a -> t when done scope one; }",
      "mcl { iarc i: a -> t when done remove task; }",
      "mcl { iarc i: a -> t; }",
      "mcl { oarc o: t -> ; }",
      "mcl { mission m \"name\" ; }",
      "mcl { \x01 }",
      "mcl { transition t; }\xc3",
  };
  for (const char* text : other) {
    SCOPED_TRACE(text);
    EXPECT_FALSE(same_both_ways(text));
  }
}

TEST(FastPath, KeepsTheLimitsOfTheAntlrPath) {
  TextLimits depth;
  depth.max_depth = 2;
  EXPECT_TRUE(same_both_ways("mcl { mission a { } }", depth));
  EXPECT_FALSE(same_both_ways("mcl { mission a { mission b { } } }", depth));
  TextLimits tokens;
  tokens.max_tokens = 6;
  EXPECT_TRUE(same_both_ways("mcl { transition t; }", tokens));
  tokens.max_tokens = 5;
  EXPECT_FALSE(same_both_ways("mcl { transition t; }", tokens));
}

// Random edits of valid documents: whatever the fast path accepts, it reads as ANTLR does.
TEST(FastPath, AgreesWithAntlrOnRandomEdits) {
  const std::string seeds[] = {
      "mcl {\n  mission c \"n\" { transition t; mission a = visit point (1.5, -2 alt 3) radius 4;\n"
      "  iarc i: a -> t when done scope mission remove all; oarc o: t -> a; }\n  token k in a;\n}\n",
      "mcl { mission m = sweep area (0,0) (0,1) (1,1) width 5 reference INERTIAL; // c\n"
      "iarc j: m -> t when timer 2.5e1; /* x */ task \"q\\\"r\" in m; transition t; }",
  };
  const std::string alphabet = " \n\r\t{}();:,=->\"\\/*+-.eE0123456789amtsx_\x01\xc3\xa9";
  csl::testing::TestRandom rng(12345);
  auto random = [&](std::size_t n) { return rng.below(n); };
  int accepted = 0;
  for (const std::string& seed : seeds) {
    for (int round = 0; round < 600; ++round) {
      std::string text = seed;
      for (int edits = 1 + static_cast<int>(random(3)); edits > 0; --edits) {
        std::size_t at = random(text.size() + 1);
        switch (random(3)) {
          case 0: text.insert(at, 1, alphabet[random(alphabet.size())]); break;
          case 1: if (at < text.size()) text.erase(at, 1 + random(3)); break;
          default: text.insert(at, text.substr(random(text.size()), random(8))); break;
        }
      }
      SCOPED_TRACE(text);
      if (same_both_ways(text)) ++accepted;
    }
  }
  EXPECT_GT(accepted, 50);  // the edits keep some documents valid
}

}  // namespace
}  // namespace csl::frontend::testing
