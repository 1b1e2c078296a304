#include "support/diagnostics.h"

#include <algorithm>

namespace csl {

Diagnostic& Diagnostics::report(Severity severity, Location location, std::string message,
                                std::string code) {
  bool dropped = false;
  if (severity == Severity::Error) {
    ++error_count_;
    dropped = limit_ != 0 && error_count_ > limit_;
    if (dropped) ++dropped_errors_;
  } else if (severity == Severity::Warning) {
    ++warning_count_;
    dropped = limit_ != 0 && warning_count_ > limit_;
    if (dropped) ++dropped_warnings_;
  }
  if (dropped) {
    overflow_ = Diagnostic{};
    return overflow_;
  }
  items_.push_back(Diagnostic{severity, location, std::move(message), std::move(code), {}});
  return items_.back();
}

void Diagnostics::append(const Diagnostics& other) {
  for (const Diagnostic& d : other.items_) {
    Diagnostic& copy = report(d.severity, d.location, d.message, d.code);
    copy.notes = d.notes;
  }
  dropped_errors_ += other.dropped_errors_;
  error_count_ += other.dropped_errors_;
  dropped_warnings_ += other.dropped_warnings_;
  warning_count_ += other.dropped_warnings_;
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
  error_count_ = warning_count_ = dropped_errors_ = dropped_warnings_ = 0;
}

std::string_view severity_name(Severity severity) {
  switch (severity) {
    case Severity::Note: return "note";
    case Severity::Warning: return "warning";
    case Severity::Error: return "error";
  }
  return "error";
}

}  // namespace csl
