#pragma once
// The lexical rules of the text syntax that the printer and the reader share, without
// ANTLR: reserved keywords, when an id needs quotes, and string quoting/unquoting.
// They mirror the lexer rules of grammar/CSL.g4 (a test checks the keyword list
// against the generated vocabulary).
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace csl::frontend::detail {

// The characters of NUMBER and IDENT tokens (inline: the fast reader tests every byte).
[[nodiscard]] inline bool is_digit(char c) { return c >= '0' && c <= '9'; }
[[nodiscard]] inline bool is_ident_start(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}

// Every reserved word of the syntax, in grammar order.
std::span<const std::string_view> keywords();
[[nodiscard]] bool is_keyword(std::string_view word);

// True when `text` is exactly one NUMBER token (7, -1.5, .5, 1e+20).
[[nodiscard]] bool is_number_token(std::string_view text);
// True when `text` is exactly one IDENT token that is not a keyword.
[[nodiscard]] bool is_plain_identifier(std::string_view text);

// An id as the printer writes it: bare when it reads back as the same id, else quoted.
std::string format_id(std::string_view id);
// A string literal with \\ \" \n \r \t escaped.
std::string quote(std::string_view text);

// The result of decoding the inside of a string literal (without its quotes).
struct Unquoted {
  std::string text;
  // On failure: a message and the byte offset (in the inside text) of the problem.
  std::optional<std::string> error;
  std::size_t error_offset = 0;
};
Unquoted unquote(std::string_view inside);

// True when `text` is well-formed UTF-8; `bad_offset` receives the first bad byte.
bool valid_utf8(std::string_view text, std::size_t* bad_offset = nullptr);

}  // namespace csl::frontend::detail
