// The lexical helpers shared by printer and reader agree with the generated lexer.
#include <gtest/gtest.h>

#include <cctype>
#include <set>

#include "CSLLexer.h"
#include "frontend/text/detail/lexical.h"

namespace csl::frontend::detail {
namespace {

TEST(Lexical, KeywordListMatchesTheGrammar) {
  std::set<std::string> from_grammar;
  antlr4::ANTLRInputStream input("");
  grammar::CSLLexer lexer(&input);
  const antlr4::dfa::Vocabulary& vocabulary = lexer.getVocabulary();
  for (size_t type = 1; type <= vocabulary.getMaxTokenType(); ++type) {
    std::string literal = vocabulary.getLiteralName(type);
    if (literal.size() > 2 && std::isalpha(static_cast<unsigned char>(literal[1]))) {
      from_grammar.insert(literal.substr(1, literal.size() - 2));
    }
  }
  std::set<std::string> listed(keywords().begin(), keywords().end());
  EXPECT_EQ(from_grammar, listed);
}

TEST(Lexical, NumberTokens) {
  for (const char* yes : {"7", "007", "-1", "+2", "1.5", ".5", "-.5", "1e5", "1E+20", "2.5e-07"}) {
    EXPECT_TRUE(is_number_token(yes)) << yes;
  }
  for (const char* no : {"", "-", "1.", ".", "1e", "1e+", "e5", "1.2.3", "0x10", "1 ", "inf", "nan"}) {
    EXPECT_FALSE(is_number_token(no)) << no;
  }
}

TEST(Lexical, FormatId) {
  EXPECT_EQ(format_id("border"), "border");
  EXPECT_EQ(format_id("_a1"), "_a1");
  EXPECT_EQ(format_id("1a"), "\"1a\"");
  EXPECT_EQ(format_id("done"), "\"done\"");
  EXPECT_EQ(format_id("INERTIAL"), "INERTIAL");
  EXPECT_EQ(format_id(""), "\"\"");
}

TEST(Lexical, QuoteAndUnquoteAreInverse) {
  const std::string text = "a\"b\\c\nd\re\tf \x01 \xc3\xa9";
  std::string quoted = quote(text);
  Unquoted back = unquote(std::string_view(quoted).substr(1, quoted.size() - 2));
  EXPECT_FALSE(back.error);
  EXPECT_EQ(back.text, text);
  EXPECT_TRUE(unquote("\\u").error.has_value());
  EXPECT_TRUE(unquote("\xff").error.has_value());
}

TEST(Lexical, Utf8Validation) {
  EXPECT_TRUE(valid_utf8("plain \xc3\xa9 \xe7\x9b\xa3 \xf0\x9f\x9a\x81"));
  std::size_t at = 0;
  EXPECT_FALSE(valid_utf8("ab\xc0\xaf", &at));  // overlong
  EXPECT_EQ(at, 2u);
  EXPECT_FALSE(valid_utf8("\xed\xa0\x80"));      // surrogate
  EXPECT_FALSE(valid_utf8("\xe2\x82"));          // truncated
}

}  // namespace
}  // namespace csl::frontend::detail
