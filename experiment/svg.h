#pragma once
// The experiment's pictures as SVG text, written directly (no plotting dependency):
//  - Figure 13: one batch's trajectories, each vehicle's flown (Dubins) track solid and the
//    point-mass optimal route of the same batch dashed, on the same axes (local frame, km);
//  - Figure 14: the break-down of a mission's total time into CSL, allocation and flying,
//    as 100 % bars (ours beside the paper's), with the shares written out because the two
//    overheads are too thin to see.
#include <string>
#include <vector>

#include "sim/geometry/pose.h"

namespace csl::experiment {

struct FigureVehicle {
  std::string id;
  sim::Pose start;
  std::vector<sim::Vec2> flown;          // the track, in time order
  std::vector<sim::Vec2> optimal_route;  // start, then the point-mass optimal order
};
struct FigurePoint {
  std::string label;
  sim::Vec2 position;
};
struct TrajectoryFigure {
  std::string title;
  double side = 10000;  // the area, centred on the origin (metres)
  std::vector<FigureVehicle> vehicles;
  std::vector<FigurePoint> points;
};
[[nodiscard]] std::string trajectories_svg(const TrajectoryFigure& figure);

struct BreakdownBar {
  std::string label;
  double csl = 0, allocation = 0, flying = 0;  // mean seconds per mission
};
[[nodiscard]] std::string breakdown_svg(const std::string& title,
                                        const std::vector<BreakdownBar>& bars);

}  // namespace csl::experiment
