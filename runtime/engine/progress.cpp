#include "runtime/engine/progress.h"

#include <fmt/format.h>

#include "support/numbers.h"

namespace csl::runtime {

std::string format_status(const EngineStatus& s) {
  std::string line = fmt::format(
      "cycle {} t={} s | patches {} applied, {} rejected | firings {} | tasks todo {} "
      "assigned {} done {} cancelled {}",
      s.cycle, format_number(s.time), s.applied, s.rejected, s.firings,
      s.count(ir::TaskStatus::Todo), s.count(ir::TaskStatus::Assigned),
      s.count(ir::TaskStatus::Done), s.count(ir::TaskStatus::Cancelled));
  if (!s.event.empty()) line += " | " + s.event;
  if (s.later_present) {
    line += fmt::format(" | waiting for {}.xml ({}.xml present)", s.next_rpl, *s.later_present);
  }
  return line;
}

std::string ProgressPolicy::signature(const EngineStatus& s) {
  return fmt::format("{} {} {} {} {} {} {} {} {}", s.applied, s.rejected, s.firings, s.tasks[0],
                     s.tasks[1], s.tasks[2], s.tasks[3], s.next_rpl,
                     s.later_present.value_or(0));
}

bool ProgressPolicy::due(const EngineStatus& s) {
  std::string sig = signature(s);
  bool changed = sig != last_signature_;
  bool event = !s.event.empty();
  bool second_passed = s.time - last_time_ >= 1.0 - period_ / 2;
  if (event || (changed && second_passed)) {
    last_signature_ = std::move(sig);
    last_time_ = s.time;
    return true;
  }
  return false;
}

}  // namespace csl::runtime
