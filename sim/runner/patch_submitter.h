#pragma once
// Timed patches (cslrun --sim --patch T:FILE). A patch goes through the same path as a
// user's: at the first cycle whose time is >= T it is written into the RPL folder as the
// next N.xml (N.xml.tmp, then rename, runtime/engine/atomic_file.h), and the engine
// reads it from there at its next cycle, parses, checks and applies it, or rejects it
// with N.xml.rejected.txt beside it, and journals the outcome.
#include <cstdint>
#include <string>
#include <vector>

#include "sim/runner/sim_inputs.h"

namespace csl::sim_runner {

class PatchSubmitter {
 public:
  PatchSubmitter(std::string rpl_dir, std::vector<TimedPatch> patches);

  // Writes every patch due by `now`, in time order (ties: command-line order). false
  // with `error` if a file cannot be written.
  bool submit_due(double now, std::string& error);
  [[nodiscard]] bool pending() const { return next_ < patches_.size(); }
  // (file written, time) for the summary.
  struct Submitted {
    std::string source;
    std::string file;
    double time = 0;
  };
  [[nodiscard]] const std::vector<Submitted>& submitted() const { return submitted_; }

 private:
  // One more than the highest N of an N.xml (or N.xml.rejected.txt) in the folder.
  [[nodiscard]] std::int64_t next_number() const;

  std::string rpl_dir_;
  std::vector<TimedPatch> patches_;
  std::size_t next_ = 0;
  std::vector<Submitted> submitted_;
};

}  // namespace csl::sim_runner
