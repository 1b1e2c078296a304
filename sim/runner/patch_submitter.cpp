#include "sim/runner/patch_submitter.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <system_error>

#include "runtime/engine/atomic_file.h"

namespace csl::sim_runner {

PatchSubmitter::PatchSubmitter(std::string rpl_dir, std::vector<TimedPatch> patches)
    : rpl_dir_(std::move(rpl_dir)), patches_(std::move(patches)) {
  std::stable_sort(patches_.begin(), patches_.end(),
                   [](const TimedPatch& a, const TimedPatch& b) { return a.time < b.time; });
}

std::int64_t PatchSubmitter::next_number() const {
  std::int64_t highest = 0;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(rpl_dir_, ec)) {
    const std::string name = entry.path().filename().string();
    std::int64_t n = 0;
    auto [ptr, err] = std::from_chars(name.data(), name.data() + name.size(), n);
    if (err != std::errc() || ptr == name.data()) continue;
    const std::string_view rest(ptr, static_cast<std::size_t>(name.data() + name.size() - ptr));
    if (rest == ".xml" || rest == ".xml.rejected.txt") highest = std::max(highest, n);
  }
  return highest + 1;
}

bool PatchSubmitter::submit_due(double now, std::string& error) {
  // Times are sums of cycle periods: allow for rounding, as the engine's timers do.
  constexpr double kSlack = 1e-9;
  while (next_ < patches_.size() && patches_[next_].time <= now + kSlack) {
    const TimedPatch& patch = patches_[next_];
    std::error_code ec;
    std::filesystem::create_directories(rpl_dir_, ec);
    const std::string file = fmt::format("{}.xml", next_number());
    const std::string path = (std::filesystem::path(rpl_dir_) / file).string();
    runtime::WriteResult written = runtime::write_file_atomic(path, patch.text);
    if (!written.ok) {
      error = fmt::format("--patch {}: cannot submit it: {}", patch.path, written.error);
      return false;
    }
    submitted_.push_back(Submitted{patch.path, file, now});
    ++next_;
  }
  return true;
}

}  // namespace csl::sim_runner
