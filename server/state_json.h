#pragma once
// The JSON the API answers with (docs/SERVER.md, "API"), built on a request thread from
// an immutable snapshot.
#include <string>

#include "server/snapshot_store.h"
#include "server/users.h"
#include "support/diagnostics.h"
#include "support/source.h"

namespace csl::server {

// GET /api/v1/state: {"time","cycle","next_rpl","tasks","resources","tokens","controller"}.
std::string state_json(const Snapshot& snapshot);
// GET /api/v1/me: {"name","role","scope"}, so the page shows what its user may do.
std::string me_json(const User& user);
// GET /api/v1/tracks: {"tracks":[{"vehicle","distance","reported","points":[[time,lat,lon,alt]]}]}.
std::string tracks_json(const std::vector<SnapshotStore::Track>& tracks);
// {"error": message, "diagnostics": [{"line","column","severity","message","code",
// "notes":[{"line","column","message"}]}]}: the diagnostics located in the submitted
// text, line 0 when unlocated (cslc submit prints them against its local file). With
// `patch` valid, a location in another source (the engine's files) is sent as line 0.
std::string error_json(const std::string& message, const Diagnostics* diagnostics = nullptr,
                       SourceId patch = {});
// One patch of GET /api/v1/patches.
std::string patch_json(const PatchEntry& entry);
std::string patches_json(const std::vector<PatchEntry>& entries);

}  // namespace csl::server
