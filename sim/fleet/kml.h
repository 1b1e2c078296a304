#pragma once
// A KML document for Google Earth (the paper's Fig. 9 display): one LineString track
// per vehicle and one placemark per task, drawn by its primitive (a point for visit and
// loiter point, a line for visit and patrol line, a polygon for sweep and patrol area)
// and styled by its status (todo yellow, assigned blue, done green, cancelled grey).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ir/state_documents.h"
#include "ir/vocabulary.h"
#include "sim/geometry/local_frame.h"

namespace csl::sim {

class Fleet;

struct KmlTrack {
  std::string vehicle_id;
  std::vector<GeoPosition> points;
};

struct KmlTask {
  std::string id;
  std::string mission;
  ir::TaskStatus status = ir::TaskStatus::Todo;
  std::string agent_id;  // empty: none
  ir::PrimitiveKind kind = ir::PrimitiveKind::VisitPoint;
  std::vector<GeoPosition> points;  // areas: the polygon, not closed
};

// A vehicle where it is now, drawn as an icon turned to its heading (the live view).
struct KmlVehicle {
  std::string id;
  GeoPosition position;
  std::optional<double> heading;  // degrees clockwise from north
  std::string description;        // e.g. "assigned t3"
};

// The whole document, UTF-8, every text escaped. `vehicles` (may be empty) come first,
// in a folder of their own.
std::string write_kml(const std::vector<KmlTrack>& tracks, const std::vector<KmlTask>& tasks,
                      std::string_view document_name = "CSL",
                      const std::vector<KmlVehicle>& vehicles = {});

// Each vehicle's recorded track and its current position, in lat/lon/alt.
std::vector<KmlTrack> kml_tracks(const Fleet& fleet);
// The tasks of a Task_State that carry their definition (others cannot be drawn).
std::vector<KmlTask> kml_tasks(const ir::TaskState& state);

}  // namespace csl::sim
