#pragma once
// What the engine tells a person while it runs (cslrun prints it on stderr): one line
// when a patch is applied or rejected, else at most one line per second of run time
// when something changed (firings, task statuses, the folder's waiting state).
#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "ir/vocabulary.h"

namespace csl::runtime {

struct EngineStatus {
  std::int64_t cycle = 0;
  double time = 0;
  std::int64_t applied = 0;
  std::int64_t rejected = 0;
  std::int64_t firings = 0;
  std::array<std::int64_t, 4> tasks{};  // by ir::TaskStatus
  std::int64_t next_rpl = 1;
  std::optional<std::int64_t> later_present;  // a higher N.xml exists while next_rpl is missing
  std::string event;  // "applied 3.xml", "rejected 4.xml (see 4.xml.rejected.txt)", or empty

  [[nodiscard]] std::int64_t count(ir::TaskStatus s) const {
    return tasks[static_cast<std::size_t>(s)];
  }
};

// "cycle 40 t=10 s | patches 3 applied, 1 rejected | firings 2 | tasks todo 2 assigned 1
//  done 5 cancelled 0 | waiting for 3.xml (4.xml present)"
std::string format_status(const EngineStatus& status);

// Decides when a line is due.
class ProgressPolicy {
 public:
  explicit ProgressPolicy(double period) : period_(period) {}
  // True when `status` should be printed now.
  bool due(const EngineStatus& status);

 private:
  [[nodiscard]] static std::string signature(const EngineStatus& status);
  double period_;
  double last_time_ = -1e300;
  std::string last_signature_;
};

}  // namespace csl::runtime
