#include "frontend/text/detail/byte_stream.h"

namespace csl::frontend::detail {

void ByteStream::consume() {
  if (position_ >= text_.size()) throw antlr4::IllegalStateException("cannot consume EOF");
  ++position_;
}

size_t ByteStream::LA(ssize_t i) {
  if (i == 0) return 0;  // undefined, as in ANTLRInputStream
  auto position = static_cast<ssize_t>(position_);
  ssize_t at = i > 0 ? position + i - 1 : position + i;
  if (at < 0 || at >= static_cast<ssize_t>(text_.size())) return antlr4::IntStream::EOF;
  if (static_cast<size_t>(at) < bom_) return ' ';
  return static_cast<unsigned char>(text_[static_cast<size_t>(at)]);
}

std::string ByteStream::getText(const antlr4::misc::Interval& interval) {
  if (interval.a < 0 || interval.b < interval.a) return {};
  auto start = static_cast<size_t>(interval.a);
  if (start >= text_.size()) return {};
  size_t stop = static_cast<size_t>(interval.b);
  if (stop >= text_.size()) stop = text_.size() - 1;
  return std::string(text_.substr(start, stop - start + 1));
}

}  // namespace csl::frontend::detail
