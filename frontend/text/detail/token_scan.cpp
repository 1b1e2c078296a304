#include "frontend/text/detail/token_scan.h"

#include <fmt/format.h>

#include "CSLLexer.h"
#include "frontend/text/detail/lexical.h"

namespace csl::frontend::detail {
namespace {

using csl::grammar::CSLLexer;

// Shows a run of bad characters readably: as written when it is printable UTF-8,
// else byte by byte (\x00). Long runs are cut.
std::string show_characters(std::string_view text) {
  constexpr std::size_t kShown = 16;
  bool cut = text.size() > kShown;
  std::string_view shown = text.substr(0, kShown);
  bool printable = valid_utf8(shown);
  for (char c : shown) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) printable = false;
  }
  std::string out;
  if (printable) {
    out = std::string(shown);
  } else {
    for (char c : shown) {
      auto b = static_cast<unsigned char>(c);
      if (b >= 0x20 && b < 0x7f) out += c;
      else out += fmt::format("\\x{:02X}", b);
    }
  }
  return "'" + out + (cut ? "...'" : "'");
}

// Collects adjacent ERROR_CHAR tokens into one diagnostic.
class BadRun {
 public:
  explicit BadRun(ErrorSink& sink) : sink_(sink) {}
  void add(const antlr4::Token& t) {
    if (active_ && t.getStartIndex() == stop_ + 1) {
      text_ += t.getText();
      stop_ = t.getStopIndex();
      return;
    }
    flush();
    active_ = true;
    location_ = sink_.at(t.getLine(), t.getCharPositionInLine());
    text_ = t.getText();
    stop_ = t.getStopIndex();
  }
  void flush() {
    if (!active_) return;
    active_ = false;
    sink_.error(location_, fmt::format("unexpected {} {}", text_.size() == 1 ? "character" : "characters",
                                       show_characters(text_)));
  }

 private:
  ErrorSink& sink_;
  bool active_ = false;
  Location location_;
  std::string text_;
  std::size_t stop_ = 0;
};

}  // namespace

ScanResult scan_tokens(antlr4::Lexer& lexer, const ScanLimits& limits, ErrorSink& sink) {
  ScanResult result;
  BadRun bad(sink);
  std::size_t depth = 0;
  bool any = false;
  for (;;) {
    std::unique_ptr<antlr4::Token> token = lexer.nextToken();
    const std::size_t type = token->getType();
    if (type == CSLLexer::ERROR_CHAR) {
      bad.add(*token);
      continue;
    }
    bad.flush();
    Location where = sink.at(token->getLine(), token->getCharPositionInLine());
    if (type == CSLLexer::BAD_COMMENT) {
      sink.error(where, "unterminated comment: '/*' without '*/'");
      continue;
    }
    if (type == CSLLexer::BAD_STRING) sink.error(where, "unterminated string: missing '\"' before the end of the line");
    if (type == CSLLexer::LBRACE && ++depth > limits.max_depth) {
      sink.error(where, fmt::format("nesting too deep: more than {} levels of '{{' (the limit of the text reader)",
                                    limits.max_depth));
      result.stopped = true;
      return result;
    }
    if (type == CSLLexer::RBRACE && depth > 0) --depth;
    if (type == antlr4::Token::EOF) {
      result.empty = !any;
      result.tokens.push_back(std::move(token));
      return result;
    }
    any = true;
    if (result.tokens.size() >= limits.max_tokens) {
      sink.error(where, fmt::format("too many tokens: the text reader accepts at most {}", limits.max_tokens));
      result.stopped = true;
      return result;
    }
    result.tokens.push_back(std::move(token));
  }
}

}  // namespace csl::frontend::detail
