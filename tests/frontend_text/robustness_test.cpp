// Hostile input: empty files, binary garbage with NUL bytes, a 100 MB input, nesting
// 10,000 deep, floods of errors. Each case must end quickly with clear diagnostics and
// no crash, no hang, no exception.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <random>
#include <sstream>

#include "text_test_support.h"

namespace csl::frontend::testing {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

TEST(Robustness, EmptyFileIsAnError) {
  EXPECT_EQ(parse("").errors, "1:1: empty file: expected 'mcl {' or 'rpl {'\n");
  EXPECT_EQ(parse(" \n\t\r\n").errors, "1:1: empty file: expected 'mcl {' or 'rpl {'\n");
  EXPECT_EQ(parse("// nothing\n/* at all */\n").errors, "1:1: empty file: expected 'mcl {' or 'rpl {'\n");
}

TEST(Robustness, UnterminatedBlockComment) {
  EXPECT_EQ(parse("mcl {\n  transition 4; /* never\n ends").errors,
            "2:17: unterminated comment: '/*' without '*/'\n"
            "2:16: missing '}' at end of file to close 'mcl {'\n");
}

TEST(Robustness, NulBytesAndBinaryGarbage) {
  Parsed nul = parse(std::string("mcl {\0\0\0 }", 10));
  EXPECT_FALSE(nul.document);
  EXPECT_EQ(nul.errors, "1:6: unexpected characters '\\x00\\x00\\x00'\n");

  Parsed invalid_utf8 = parse("\xff\xfe\x80 mcl {}");
  EXPECT_FALSE(invalid_utf8.document);
  EXPECT_EQ(invalid_utf8.errors, "1:1: unexpected characters '\\xFF\\xFE\\x80'\n");

  std::mt19937 random(12345);
  for (int round = 0; round < 200; ++round) {
    std::string garbage(static_cast<std::size_t>(random() % 4096), '\0');
    for (char& c : garbage) c = static_cast<char>(random() & 0xff);
    Parsed parsed = parse(garbage);
    EXPECT_FALSE(parsed.document);
    EXPECT_FALSE(parsed.errors.empty());
  }
}

// Each diagnostic line is "LINE:COL: message" with a position inside the text.
void expect_located(const std::string& errors, const std::string& text) {
  const auto lines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1;
  std::istringstream in(errors);
  for (std::string line; std::getline(in, line);) {
    std::size_t line_number = 0, column = 0;
    char colon1 = 0, colon2 = 0;
    std::istringstream fields(line);
    fields >> line_number >> colon1 >> column >> colon2;
    EXPECT_TRUE(fields && colon1 == ':' && colon2 == ':') << line;
    EXPECT_GE(line_number, 1u) << line;
    EXPECT_LE(line_number, lines) << line;
    EXPECT_GE(column, 1u) << line;
  }
}

TEST(Robustness, GarbageMadeOfValidWordsEndsWithLocatedErrors) {
  const char* words[] = {"mcl", "rpl", "{", "}", "(", ")", ";", ":", "->", "mission", "iarc", "7", "\"s",
                         "=", "visit", "point", "when", "done", "update", "add", "into", ",", "\"x\""};
  std::mt19937 random(7);
  for (int round = 0; round < 300; ++round) {
    std::string text;
    for (int i = 0; i < 200; ++i) text += std::string(words[random() % std::size(words)]) + " ";
    Parsed parsed = parse(text);
    // 200 random words are never a document: the reader must say why, at positions in
    // the text, and stop at the error limit (50, then "too many errors").
    EXPECT_FALSE(parsed.document) << text;
    const auto errors = std::count(parsed.errors.begin(), parsed.errors.end(), '\n');
    EXPECT_GE(errors, 1) << text;
    EXPECT_LE(errors, 51) << text;
    expect_located(parsed.errors, text);
  }
}

TEST(Robustness, InputOverTheByteLimitIsRejectedQuickly) {
  std::string big = "mcl {\n";
  while (big.size() < (std::size_t{3} << 20)) big += "  mission 1 = visit point (1, 2);\n";
  big += "}\n";
  TextLimits limits;
  limits.max_bytes = std::size_t{2} << 20;
  auto start = Clock::now();
  Parsed parsed = parse(std::move(big), limits);
  EXPECT_LT(seconds_since(start), 5.0);
  EXPECT_FALSE(parsed.document);
  EXPECT_NE(parsed.errors.find("1:1: input too large: "), std::string::npos) << parsed.errors;
  EXPECT_NE(parsed.errors.find("at most 2097152 bytes"), std::string::npos) << parsed.errors;
}

TEST(Robustness, TheDefaultLimitsAdmitHonestBigFiles) {
  // A 100,000-mission controller is about 20 MB of text.
  EXPECT_GE(TextLimits{}.max_bytes, std::size_t{100} << 20);
  EXPECT_GE(TextLimits{}.max_tokens, std::size_t{20'000'000});
}

TEST(Robustness, LargeValidInputParsesInBoundedTime) {
  std::string text = "mcl {\n";
  for (int i = 0; text.size() < (std::size_t{4} << 20); ++i) {
    text += "  mission m" + std::to_string(i) + " = visit point (35.7163, -120.7679);\n";
  }
  text += "}\n";
  auto start = Clock::now();
  Parsed parsed = parse(text);
  EXPECT_LT(seconds_since(start), 60.0);  // ~1 s unloaded; generous for busy CI
  ASSERT_TRUE(parsed.document) << parsed.errors.substr(0, 500);
  EXPECT_GT(std::get<ast::MclDocument>(parsed.document->body).elements.size(), 70000u);
}

TEST(Robustness, TenThousandOpenBracesDoNotOverflowTheStack) {
  std::string text = "mcl ";
  for (int i = 0; i < 10000; ++i) text += "{";
  Parsed parsed = parse(text);
  EXPECT_FALSE(parsed.document);
  EXPECT_EQ(parsed.errors, "1:261: nesting too deep: more than 256 levels of '{' (the limit of the text reader)\n");
}

TEST(Robustness, TenThousandNestedMissionsAreRejected) {
  std::string text = "mcl {\n";
  for (int i = 0; i < 10000; ++i) text += "mission " + std::to_string(i) + " {\n";
  for (int i = 0; i < 10000; ++i) text += "}\n";
  text += "}\n";
  auto start = Clock::now();
  Parsed parsed = parse(text);
  EXPECT_LT(seconds_since(start), 5.0);
  EXPECT_FALSE(parsed.document);
  EXPECT_EQ(parsed.errors, "257:13: nesting too deep: more than 256 levels of '{' (the limit of the text reader)\n");
}

TEST(Robustness, NestingAtTheLimitIsAccepted) {
  std::string text = "mcl {";
  for (int i = 0; i < 255; ++i) text += " mission " + std::to_string(i) + " {";
  for (int i = 0; i < 256; ++i) text += " }";
  Parsed parsed = parse(text);
  EXPECT_TRUE(parsed.document) << parsed.errors;
}

TEST(Robustness, ManyClosingBracesAndSemicolons) {
  Parsed braces = parse("mcl {}" + std::string(100000, '}'));
  EXPECT_FALSE(braces.document);
  EXPECT_EQ(braces.errors, "1:7: expected end of file after '}', found '}'\n");
  auto start = Clock::now();
  Parsed semicolons = parse("mcl {" + std::string(1'000'000, ';') + "}");
  EXPECT_LT(seconds_since(start), 10.0);
  EXPECT_FALSE(semicolons.document);
}

TEST(Robustness, ErrorFloodStopsAtTheLimit) {
  std::string text = "mcl {\n";
  for (int i = 0; i < 10000; ++i) text += "  transition " + std::to_string(i) + "\n";
  text += "}\n";
  SourceManager sources;
  SourceId id = sources.add("flood.csl", text);
  Diagnostics diagnostics;
  EXPECT_FALSE(read_text(sources, id, diagnostics));
  EXPECT_EQ(diagnostics.error_count(), 51u);  // 50 errors and "too many errors"
  EXPECT_EQ(diagnostics.all().back().message, "too many errors (50); stopping");
}

TEST(Robustness, LimitsAreConfigurable) {
  TextLimits limits;
  limits.max_depth = 2;
  EXPECT_EQ(parse("mcl { mission 1 { mission 2 {} } }", limits).errors,
            "1:29: nesting too deep: more than 2 levels of '{' (the limit of the text reader)\n");
  limits = TextLimits{};
  limits.max_tokens = 5;
  EXPECT_EQ(parse("mcl { transition 1; transition 2; }", limits).errors,
            "1:21: too many tokens: the text reader accepts at most 5\n");
  limits = TextLimits{};
  limits.max_bytes = 4;
  EXPECT_EQ(parse("mcl {}", limits).errors,
            "1:1: input too large: 6 bytes; the text reader accepts at most 4 bytes\n");
}

TEST(Robustness, InvalidSourceIdIsReportedNotThrown) {
  SourceManager sources;
  Diagnostics diagnostics;
  EXPECT_FALSE(read_text(sources, SourceId{3}, diagnostics));
  EXPECT_TRUE(diagnostics.has_errors());
}

}  // namespace
}  // namespace csl::frontend::testing
