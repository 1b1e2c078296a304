#include "runtime/engine/timed_patches.h"

#include <fmt/format.h>

#include <algorithm>

namespace csl::runtime {

TimedPatches::TimedPatches(std::vector<TimedPatch> patches) : patches_(std::move(patches)) {
  std::stable_sort(patches_.begin(), patches_.end(),
                   [](const TimedPatch& a, const TimedPatch& b) { return a.time < b.time; });
}

bool TimedPatches::resume(std::vector<SubmissionRecord> journaled, std::string& error) {
  for (std::size_t i = 0; i < journaled.size(); ++i) {
    const SubmissionRecord& r = journaled[i];
    if (r.index != static_cast<std::int64_t>(i) || i >= patches_.size() ||
        patches_[i].source != r.source) {
      error = fmt::format("journal: this run was started with other timed patches (it submitted "
                          "'{}' as its patch {}); restart it with the same --patch options, or "
                          "use a fresh --out",
                          r.source, r.index + 1);
      return false;
    }
  }
  submitted_ = std::move(journaled);
  return true;
}

std::vector<SubmissionRecord> TimedPatches::take_due(double now, const RplFolder& folder,
                                                     std::int64_t next_rpl) {
  // Times are sums of cycle periods: allow for rounding, as the engine's timers do.
  constexpr double kSlack = 1e-9;
  std::vector<SubmissionRecord> due;
  while (pending() && patches_[submitted_.size()].time <= now + kSlack) {
    const std::size_t i = submitted_.size();
    std::int64_t at_least = next_rpl;
    if (!submitted_.empty()) at_least = std::max(at_least, submitted_.back().number + 1);
    SubmissionRecord r{static_cast<std::int64_t>(i), folder.submit_number(at_least),
                       patches_[i].source, now};
    submitted_.push_back(r);
    due.push_back(std::move(r));
  }
  return due;
}

bool TimedPatches::write(const std::vector<SubmissionRecord>& records, const RplFolder& folder,
                         SyncMode sync, std::string& error) const {
  for (const SubmissionRecord& r : records) {
    const auto i = static_cast<std::size_t>(r.index);
    if (!folder.submit_as(r.number, patches_.at(i).text, sync, error)) {
      error = fmt::format("timed patch {}: {}", r.source, error);
      return false;
    }
  }
  return true;
}

}  // namespace csl::runtime
