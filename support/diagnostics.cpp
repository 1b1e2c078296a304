#include "support/diagnostics.h"

#include <algorithm>

namespace csl {

Diagnostic& Diagnostics::report(Severity severity, Location location, std::string message,
                                std::string code) {
  if (severity == Severity::Error) {
    ++error_count_;
    if (error_limit_ != 0 && error_count_ > error_limit_) {
      ++dropped_;
      overflow_ = Diagnostic{};
      return overflow_;
    }
  } else if (severity == Severity::Warning) {
    ++warning_count_;
  }
  items_.push_back(Diagnostic{severity, location, std::move(message), std::move(code), {}});
  return items_.back();
}

void Diagnostics::append(const Diagnostics& other) {
  for (const Diagnostic& d : other.items_) {
    Diagnostic& copy = report(d.severity, d.location, d.message, d.code);
    copy.notes = d.notes;
  }
  dropped_ += other.dropped_;
  error_count_ += other.dropped_;
}

std::vector<Diagnostic> Diagnostics::sorted() const {
  std::vector<Diagnostic> out = items_;
  std::stable_sort(out.begin(), out.end(), [](const Diagnostic& a, const Diagnostic& b) {
    return location_less(a.location, b.location);
  });
  return out;
}

void Diagnostics::clear() {
  items_.clear();
  error_count_ = warning_count_ = dropped_ = 0;
}

}  // namespace csl
