// The paper's search-and-revisit scenario, unattended, through the cslrun binary
// (examples/search-revisit, docs/SEMANTICS.md section 10): a sweep with a truck inside
// its area; a vehicle passing near the truck raises truck_seen at its position; the
// transition fires and the visit task, placed at the truck, is flown by the other
// vehicle while the sweep goes on; the run ends by itself.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "runtime/engine/sqlite_db.h"
#include "sim/fleet/targets.h"
#include "tests/common/temp_dir.h"
#include "tests/runtime_engine/child_process.h"
#include "tests/sim_scenarios/scenario_fixture.h"

namespace csl::sim_runner::testing {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> rows(const fs::path& journal, const std::string& sql) {
  std::string error;
  auto db = runtime::sql::Database::open(journal.string(), error, runtime::sql::Database::Mode::Existing);
  EXPECT_TRUE(db) << error;
  std::vector<std::string> out;
  if (!db) return out;
  auto stmt = runtime::sql::Statement::prepare(*db, sql);
  EXPECT_TRUE(stmt) << db->error();
  if (!stmt) return out;
  while (stmt->step() == runtime::sql::Statement::Step::Row) {
    std::string row;
    for (int c = 0; c < stmt->column_count(); ++c) row += (c ? "|" : "") + stmt->column_text(c);
    out.push_back(row);
  }
  return out;
}

TEST(SearchAndRevisit, TheTruckSeenOnTheSweepIsVisitedByTheOtherVehicleAndTheRunEndsByItself) {
  const test::TempDir dir("csl-search-revisit");
  std::string output;
  const int code = runtime::testing::run_program(
      CSLRUN_PATH, {"--sim", "--initial", example("search-revisit/search-revisit.csl"), "--fleet",
                    example("fleets/two-uavs.xml"), "--target", "truck_seen:35.708:-120.78",
                    "--out", dir / "run", "--until", "done", "--no-sync", "-q"},
      output);
  ASSERT_EQ(code, 0) << output;
  const fs::path journal = dir / "run/journal.sqlite";

  // The signal rose once, at the truck's position, raised by a vehicle; the firing cleared it.
  const auto signals = rows(journal, "SELECT name, value, lat, lon, source, cause FROM signals "
                                     "WHERE changed = 1 ORDER BY seq");
  ASSERT_EQ(signals.size(), 2u) << output;
  EXPECT_EQ(signals[0].substr(0, signals[0].find("|fleet:")), "truck_seen|1|35.708|-120.78");
  EXPECT_NE(signals[0].find("|fleet:uav"), std::string::npos) << signals[0];
  EXPECT_EQ(signals[1], "truck_seen|0|35.708|-120.78|firing seen|firing");
  const std::string seer = signals[0].substr(signals[0].find("|fleet:") + 7, 4);

  // The firing created the visit task.
  EXPECT_EQ(rows(journal, "SELECT transition FROM firings"), std::vector<std::string>{"seen"});
  const auto created = rows(journal, "SELECT task FROM task_events WHERE mission = 'Look' AND "
                                     "from_status IS NULL AND cause = 'firing'");
  ASSERT_EQ(created.size(), 1u);
  // ... at the truck's position.
  EXPECT_EQ(rows(journal, "SELECT json_extract(tasks_created, '$[0].mission'), "
                          "json_extract(tasks_created, '$[0].lat'), json_extract(tasks_created, "
                          "'$[0].lon') FROM firings"),
            std::vector<std::string>{"Look|35.708|-120.78"});

  // Both tasks done; the visit flown by the vehicle that was not sweeping, while the sweep went on.
  const auto done = rows(journal, "SELECT mission, agent, time FROM task_events WHERE to_status = 'done' "
                                  "ORDER BY seq");
  ASSERT_EQ(done.size(), 2u) << output;
  const auto sweep_agent = rows(journal, "SELECT DISTINCT agent FROM task_events WHERE mission = "
                                         "'Search' AND to_status = 'assigned'");
  const auto look_agent = rows(journal, "SELECT DISTINCT agent FROM task_events WHERE mission = "
                                        "'Look' AND to_status = 'assigned'");
  ASSERT_EQ(sweep_agent.size(), 1u);
  ASSERT_EQ(look_agent.size(), 1u);
  EXPECT_NE(sweep_agent[0], look_agent[0]);
  EXPECT_EQ(seer, sweep_agent[0]);  // the sweeping vehicle saw the truck
  const auto look_done = rows(journal, "SELECT time FROM task_events WHERE mission = 'Look' AND "
                                       "to_status = 'done'");
  const auto sweep_done = rows(journal, "SELECT time FROM task_events WHERE mission = 'Search' AND "
                                        "to_status = 'done'");
  ASSERT_EQ(look_done.size(), 1u);
  ASSERT_EQ(sweep_done.size(), 1u);
  const auto seen_at = rows(journal, "SELECT time FROM firings");
  EXPECT_LT(std::stod(seen_at[0]), std::stod(sweep_done[0]));  // seen while the sweep went on
}

TEST(Targets, ATargetIsNameLatLonWithASignalNameAndCoordinatesInRange) {
  std::string error;
  auto t = sim::parse_target("truck_seen:35.708:-120.78", error);
  ASSERT_TRUE(t) << error;
  EXPECT_EQ(t->name, "truck_seen");
  EXPECT_DOUBLE_EQ(t->position.lon, -120.78);
  for (const char* bad : {"truck", "truck:1", "truck:1:2:3", "9truck:1:2", "a b:1:2", "t:91:0",
                          "t:0:-181", "t:nan:0", "t:1e999:0", "t:x:0"}) {
    SCOPED_TRACE(bad);
    EXPECT_FALSE(sim::parse_target(bad, error));
  }
}

TEST(Targets, ATargetIsSeenOnceByTheFirstVehicleWithinTheSensorRadius) {
  sim::Fleet fleet(sim::LocalFrame(35.7, -120.7));
  // 0.001 degrees of latitude is about 111 m.
  fleet.join_at("near", sim::GeoPosition{35.701, -120.7, 100}, 90);
  fleet.join_at("far", sim::GeoPosition{35.71, -120.7, 100}, 90);
  sim::TargetSensor sensor({sim::Target{"t", sim::GeoPosition{35.7, -120.7, 0}},
                            sim::Target{"u", sim::GeoPosition{35.73, -120.7, 0}}},
                           150);
  auto seen = sensor.look(fleet);
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0].target, "t");
  EXPECT_EQ(seen[0].vehicle, "near");
  EXPECT_TRUE(sensor.look(fleet).empty()) << "a target is seen once per run";
}

}  // namespace
}  // namespace csl::sim_runner::testing
