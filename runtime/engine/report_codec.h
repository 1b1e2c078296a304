#pragma once
// A CcsReport as JSON text, for the journal: recovery replays exactly what the CCS
// said. Every field round-trips except TaskRecord::definition, which the engine never
// takes from the CCS (the controller defines tasks) and which is left out.
#include <optional>
#include <string>
#include <vector>

#include "runtime/core/ccs_report.h"

namespace csl::runtime {

std::string encode_report(const CcsReport& report);
// The first field of `report` holding a NaN or an infinity ("task 352 cost = nan"), which
// JSON cannot carry (it would be written as null and never read back): the journal
// refuses such a report. nullopt when every number is finite.
std::optional<std::string> non_finite_field(const CcsReport& report);
// Removes from `report` every task update and RESOURCE holding a NaN or an infinity (a
// non-finite send_time becomes 0) and says what went, so that what the engine applies
// and what it journals are the same report and the journal never refuses it. The engine
// calls it on every report it collects.
std::vector<std::string> drop_non_finite_records(CcsReport& report);
// nullopt (and `error`) when the text is not a report this version wrote, or holds a
// number that is not finite.
std::optional<CcsReport> decode_report(const std::string& text, std::string& error);

}  // namespace csl::runtime
