#pragma once
// The experiment's text output: Table II in the paper's form beside the paper's figures,
// the wall-clock overhead per patch, the allocation-quality table; and the CSV files.
#include <string>
#include <vector>

#include "experiment/engine_run.h"
#include "experiment/quality.h"
#include "experiment/stats.h"

namespace csl::experiment {

// Table II of one run: the three processes over every mission.
struct ProcessRow {
  std::string name;     // "CSL (1)", "TSP (2)", "Flying (3)"
  double percent = 0;   // share of the mean total time
  Summary seconds;      // per mission
};
struct Table2 {
  std::vector<ProcessRow> rows;
  Summary total;            // seconds from submission to done, per mission
  Summary patch_cycle_ms;   // wall clock of the cycle that applied each patch
  int missions = 0;
};
[[nodiscard]] Table2 table2(const EngineRun& run);

// The paper's Table II, for printing beside ours.
struct PaperRow {
  const char* name;
  double percent, mean, sd;
};
inline constexpr PaperRow kPaperTable2[] = {
    {"CSL (1)", 0.92, 3.59, 0.92}, {"TSP (2)", 0.77, 3.01, 2.46}, {"Flying (3)", 98.31, 384.74, 223.03}};

[[nodiscard]] std::string format_table2(const EngineRun& run, const Table2& table);
[[nodiscard]] std::string format_quality(const QualitySummary& summary, int headings,
                                         const std::string& source);

[[nodiscard]] std::string missions_csv(const std::vector<EngineRun>& runs);
[[nodiscard]] std::string quality_csv(const std::vector<QualityRow>& rows);
[[nodiscard]] std::string batches_csv(const std::vector<EngineRun>& runs);
// What every ratio is computed from, to re-check it from outside: each batch's visit
// points (points.csv: lat, lon and local x, y in metres) and each vehicle's start pose per
// batch with its speed and turn radius (starts.csv; heading radians counter-clockwise
// from east in the local frame, and yaw degrees clockwise from north).
[[nodiscard]] std::string points_csv(const std::vector<BatchProblem>& problems,
                                     const sim::LocalFrame& frame);
[[nodiscard]] std::string starts_csv(const std::vector<BatchProblem>& problems,
                                     const sim::LocalFrame& frame);

}  // namespace csl::experiment
