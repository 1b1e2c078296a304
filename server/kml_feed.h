#pragma once
// The live view for Google Earth (docs/SERVER.md, "Google Earth"): live.kml is a
// NetworkLink that reloads fleet.kml every 2 seconds; fleet.kml draws each vehicle
// turned to its heading, its recent track and each task's geometry styled by status
// (the sim/fleet KML writer). Both validate against the OGC KML 2.2 schema.
#include <string>

#include "server/snapshot_store.h"

namespace csl::server {

// `fleet_url`: the absolute URL of fleet.kml, token included (Google Earth cannot send
// headers).
std::string live_kml(const std::string& fleet_url);
std::string fleet_kml(const Snapshot& snapshot, const std::vector<SnapshotStore::Track>& tracks);

}  // namespace csl::server
