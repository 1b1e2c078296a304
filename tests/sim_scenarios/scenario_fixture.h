#pragma once
// Runs `cslrun --sim` in-process (driver::run_cslrun with the simulator plugin) on a
// fresh folder with the simulated clock, then reads the task history from the journal.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/runner/summary.h"
#include "tests/common/temp_dir.h"

namespace csl::sim_runner::testing {

struct ScenarioRun {
  int code = -1;
  std::string out, err;
  std::filesystem::path dir;
  // The folder run_sim_scenario made for the run, removed with the last copy of the run.
  std::shared_ptr<const test::TempDir> owned_dir;
  std::vector<HistoryEvent> history;
  // The events of one task, in order.
  [[nodiscard]] std::vector<HistoryEvent> of(const std::string& task) const;
  // Time of the first event of `task` moving to `status` (by `agent` if given).
  [[nodiscard]] std::optional<double> when(const std::string& task, ir::TaskStatus status) const;
  [[nodiscard]] std::string agent_of(const std::string& task, ir::TaskStatus status) const;
  [[nodiscard]] int count(const std::string& task, ir::TaskStatus status) const;
};

std::string example(const std::string& name);  // CSL_SOURCE_DIR/examples/NAME
// args: after --sim --rpl-dir --out --no-sync -q. The run is in a fresh temporary folder
// (csl-scenario-NAME-XXXXXX), removed when the returned run goes.
ScenarioRun run_sim_scenario(const std::string& name, std::vector<std::string> args);
// The same in `dir` (DIR/rpl, DIR/out) as it is: a second call on one folder is a restart.
ScenarioRun run_sim_in(const std::filesystem::path& dir, std::vector<std::string> args);

}  // namespace csl::sim_runner::testing
