#pragma once
// Internal: where every stage of the text reader reports its errors. It turns ANTLR's
// positions (1-based line, 0-based byte column) into csl::Locations and stops the run
// (by throwing ErrorLimitReached, caught by read_text) after too many errors, so that
// garbage input cannot produce millions of diagnostics.
#include <cstddef>
#include <string>

#include "support/diagnostics.h"

namespace csl::frontend::detail {

struct ErrorLimitReached {};

class ErrorSink {
 public:
  ErrorSink(Diagnostics& diagnostics, SourceId file, std::size_t max_errors)
      : diagnostics_(diagnostics), file_(file), max_errors_(max_errors) {}

  // Reports an error; throws ErrorLimitReached once max_errors have been reported.
  void error(Location location, std::string message);
  // A location from an ANTLR token position: line 1-based, column 0-based.
  [[nodiscard]] Location at(std::size_t line, std::size_t column0) const;
  [[nodiscard]] std::size_t count() const { return count_; }
  [[nodiscard]] SourceId file() const { return file_; }
  [[nodiscard]] Diagnostics& diagnostics() { return diagnostics_; }

 private:
  Diagnostics& diagnostics_;
  SourceId file_;
  std::size_t max_errors_;
  std::size_t count_ = 0;
};

}  // namespace csl::frontend::detail
