#include "server/kml_feed.h"

#include <fmt/format.h>

#include "runtime/core/export.h"
#include "sim/fleet/kml.h"
#include "support/xml_text.h"

namespace csl::server {

std::string live_kml(const std::string& fleet_url) {
  return fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n"
      "<NetworkLink><name>CSL live</name><flyToView>0</flyToView>"
      "<Link><href>{}</href><refreshMode>onInterval</refreshMode>"
      "<refreshInterval>2</refreshInterval></Link></NetworkLink>\n"
      "</kml>\n",
      escape_xml_text(fleet_url));
}

std::string fleet_kml(const Snapshot& snapshot, const std::vector<SnapshotStore::Track>& tracks) {
  const runtime::CslState& state = *snapshot.state;
  std::vector<sim::KmlVehicle> vehicles;
  for (const ir::ResourceRecord& r : snapshot.resources->resources) {
    std::string description = r.status == ir::ResourceStatus::Idle ? "idle" : "assigned";
    if (r.task_id) description += " to " + *r.task_id;
    vehicles.push_back({r.agent_id, {r.lat, r.lon, r.alt}, r.yaw, std::move(description)});
  }
  std::vector<sim::KmlTrack> kml_tracks;
  for (const SnapshotStore::Track& t : tracks) {
    if (t.points.size() < 2) continue;  // a LineString needs two points
    sim::KmlTrack track{t.vehicle, {}};
    for (const TrackPoint& p : t.points) track.points.push_back({p.lat, p.lon, p.alt});
    kml_tracks.push_back(std::move(track));
  }
  return sim::write_kml(kml_tracks, sim::kml_tasks(runtime::task_state(state, snapshot.time)),
                        fmt::format("CSL at {:.2f} s (cycle {})", snapshot.time, snapshot.cycle),
                        vehicles);
}

}  // namespace csl::server
