#include "tests/sim_scenarios/scenario_fixture.h"

#include <sstream>

#include "runtime/engine/sqlite_db.h"
#include "driver/cslrun/sim_plugin.h"
#include "driver/cslrun/cslrun.h"
#include "driver/cslrun/test_ccs_plugin.h"

namespace csl::sim_runner::testing {

std::string example(const std::string& name) {
  return (std::filesystem::path(CSL_SOURCE_DIR) / "examples" / name).string();
}

ScenarioRun run_sim_scenario(const std::string& name, std::vector<std::string> args) {
  // A folder of its own: ctest runs tests in parallel.
  auto dir = std::make_shared<const test::TempDir>("csl-scenario-" + name);
  ScenarioRun run = run_sim_in(dir->path(), std::move(args));
  run.owned_dir = std::move(dir);
  return run;
}

ScenarioRun run_sim_in(const std::filesystem::path& dir, std::vector<std::string> args) {
  ScenarioRun run;
  run.dir = dir;
  std::vector<std::string> all = {"cslrun", "--sim", "--rpl-dir", (run.dir / "rpl").string(),
                                  "--out", (run.dir / "out").string(), "--no-sync", "-q"};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<const char*> argv;
  for (const std::string& a : all) argv.push_back(a.c_str());
  std::ostringstream out, err;
  std::vector<std::unique_ptr<driver::CcsPlugin>> plugins;
  plugins.push_back(driver::make_test_ccs_plugin());
  plugins.push_back(driver::make_sim_plugin());
  run.code = driver::run_cslrun(static_cast<int>(argv.size()), argv.data(), out, err,
                               std::move(plugins));
  run.out = out.str();
  run.err = err.str();
  std::string error;
  auto db = runtime::sql::Database::open((run.dir / "out" / "journal.sqlite").string(), error);
  if (db) {
    if (auto h = read_task_history(*db, error)) run.history = std::move(*h);
  }
  return run;
}

std::vector<HistoryEvent> ScenarioRun::of(const std::string& task) const {
  std::vector<HistoryEvent> events;
  for (const HistoryEvent& e : history) {
    if (e.task == task) events.push_back(e);
  }
  return events;
}

std::optional<double> ScenarioRun::when(const std::string& task, ir::TaskStatus status) const {
  for (const HistoryEvent& e : history) {
    if (e.task == task && e.to == status) return e.time;
  }
  return std::nullopt;
}

std::string ScenarioRun::agent_of(const std::string& task, ir::TaskStatus status) const {
  std::string agent;
  for (const HistoryEvent& e : history) {
    if (e.task == task && e.to == status) agent = e.agent;
  }
  return agent;
}

int ScenarioRun::count(const std::string& task, ir::TaskStatus status) const {
  int n = 0;
  for (const HistoryEvent& e : history) n += e.task == task && e.to == status ? 1 : 0;
  return n;
}

}  // namespace csl::sim_runner::testing
