#pragma once
// A CcsReport as JSON text, for the journal: recovery replays exactly what the CCS
// said. Every field round-trips except TaskRecord::definition, which the engine never
// takes from the CCS (the controller defines tasks) and which is left out.
#include <optional>
#include <string>

#include "runtime/core/ccs_report.h"

namespace csl::runtime {

std::string encode_report(const CcsReport& report);
// nullopt (and `error`) when the text is not a report this version wrote.
std::optional<CcsReport> decode_report(const std::string& text, std::string& error);

}  // namespace csl::runtime
