#include "frontend/text/detail/lexical.h"

#include <algorithm>
#include <array>
#include <cstdint>

#include <fmt/format.h>

namespace csl::frontend::detail {
namespace {

constexpr std::array<std::string_view, 37> kKeywords = {
    "mcl",    "rpl",    "mission", "transition", "iarc",     "oarc",   "token",
    "task",   "visit",  "sweep",   "loiter",     "patrol",   "point",  "line",
    "area",   "alt",    "radius",  "width",      "reference", "when",  "scope",
    "timer",  "remove", "one",     "all",        "todo",     "assigned", "done",
    "cancelled", "in",  "add",     "into",       "delete",   "update", "signal", "at", "clear"};


// Consumes DIGIT+ at `i`; false when there is none.
bool digits(std::string_view s, std::size_t& i) {
  std::size_t start = i;
  while (i < s.size() && is_digit(s[i])) ++i;
  return i > start;
}

}  // namespace

std::span<const std::string_view> keywords() { return kKeywords; }

bool is_keyword(std::string_view word) {
  return std::find(kKeywords.begin(), kKeywords.end(), word) != kKeywords.end();
}

// NUMBER : [+-]? ( DIGIT+ ('.' DIGIT+)? | '.' DIGIT+ ) ([eE] [+-]? DIGIT+)? ;
bool is_number_token(std::string_view s) {
  std::size_t i = 0;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  if (i < s.size() && s[i] == '.') {
    ++i;
    if (!digits(s, i)) return false;
  } else {
    if (!digits(s, i)) return false;
    if (i < s.size() && s[i] == '.') {
      ++i;
      if (!digits(s, i)) return false;
    }
  }
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    if (!digits(s, i)) return false;
  }
  return i == s.size();
}

bool is_plain_identifier(std::string_view s) {
  if (s.empty() || !is_ident_start(s.front())) return false;
  bool rest = std::all_of(s.begin() + 1, s.end(), [](char c) { return is_ident_start(c) || is_digit(c); });
  return rest && !is_keyword(s);
}

std::string format_id(std::string_view id) {
  if (is_number_token(id) || is_plain_identifier(id)) return std::string(id);
  return quote(id);
}

std::string quote(std::string_view text) {
  std::string out;
  out.reserve(text.size() + 2);
  out += '"';
  for (char c : text) {
    switch (c) {
      case '\\': out += "\\\\"; break;
      case '"': out += "\\\""; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default: out += c; break;
    }
  }
  out += '"';
  return out;
}

Unquoted unquote(std::string_view inside) {
  Unquoted result;
  result.text.reserve(inside.size());
  for (std::size_t i = 0; i < inside.size(); ++i) {
    char c = inside[i];
    if (c != '\\') {
      result.text += c;
      continue;
    }
    if (i + 1 >= inside.size()) {  // only in an unterminated string
      result.error = "a string cannot end with '\\'";
      result.error_offset = i;
      return result;
    }
    char e = inside[++i];
    switch (e) {
      case '\\': result.text += '\\'; break;
      case '"': result.text += '"'; break;
      case 'n': result.text += '\n'; break;
      case 'r': result.text += '\r'; break;
      case 't': result.text += '\t'; break;
      default: {
        bool printable = static_cast<unsigned char>(e) >= 0x20 && static_cast<unsigned char>(e) < 0x7f;
        result.error = fmt::format("unknown escape sequence '\\{}' in string (use \\\\, \\\", \\n, \\r or \\t)",
                                   printable ? std::string(1, e) : fmt::format("x{:02X}", static_cast<unsigned char>(e)));
        result.error_offset = i - 1;
        return result;
      }
    }
  }
  std::size_t bad = 0;
  if (!valid_utf8(result.text, &bad)) {
    result.error = "invalid UTF-8 in string";
    result.error_offset = 0;
  }
  return result;
}

bool valid_utf8(std::string_view s, std::size_t* bad_offset) {
  std::size_t i = 0;
  auto fail = [&](std::size_t at) {
    if (bad_offset) *bad_offset = at;
    return false;
  };
  while (i < s.size()) {
    auto c = static_cast<unsigned char>(s[i]);
    std::size_t len = 0;
    std::uint32_t cp = 0;
    if (c < 0x80) { ++i; continue; }
    if (c >= 0xC2 && c <= 0xDF) { len = 2; cp = c & 0x1Fu; }
    else if (c >= 0xE0 && c <= 0xEF) { len = 3; cp = c & 0x0Fu; }
    else if (c >= 0xF0 && c <= 0xF4) { len = 4; cp = c & 0x07u; }
    else return fail(i);
    if (i + len > s.size()) return fail(i);
    for (std::size_t k = 1; k < len; ++k) {
      auto cc = static_cast<unsigned char>(s[i + k]);
      if ((cc & 0xC0u) != 0x80u) return fail(i);
      cp = (cp << 6) | (cc & 0x3Fu);
    }
    if ((len == 3 && cp < 0x800) || (len == 4 && (cp < 0x10000 || cp > 0x10FFFF)) ||
        (cp >= 0xD800 && cp <= 0xDFFF)) {
      return fail(i);
    }
    i += len;
  }
  return true;
}

}  // namespace csl::frontend::detail
