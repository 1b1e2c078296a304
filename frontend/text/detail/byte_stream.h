#pragma once
// Internal (includes ANTLR): a CharStream that hands the lexer the bytes of a source
// text as they are, one symbol per byte. ANTLR's own ANTLRInputStream decodes UTF-8 (and
// throws on invalid input) and counts columns in code points; with bytes, token columns
// are byte columns, as in csl::Location, and no input can make the stream throw. UTF-8
// inside strings passes through unchanged (and is validated by the builder).
#include <string>
#include <string_view>

#include "antlr4-runtime.h"

namespace csl::frontend::detail {

class ByteStream final : public antlr4::CharStream {
 public:
  ByteStream(std::string_view text, std::string name) : text_(text), name_(std::move(name)) {
    // A UTF-8 byte-order mark at the start reads as three blanks (columns count bytes).
    if (text_.substr(0, 3) == "\xEF\xBB\xBF") bom_ = 3;
  }

  void consume() override;
  size_t LA(ssize_t i) override;
  ssize_t mark() override { return -1; }
  void release(ssize_t) override {}
  size_t index() override { return position_; }
  void seek(size_t index) override { position_ = index < text_.size() ? index : text_.size(); }
  size_t size() override { return text_.size(); }
  std::string getSourceName() const override { return name_; }
  std::string getText(const antlr4::misc::Interval& interval) override;
  std::string toString() const override { return std::string(text_); }

 private:
  std::string_view text_;
  std::string name_;
  size_t position_ = 0;
  size_t bom_ = 0;
};

}  // namespace csl::frontend::detail
