#pragma once
// Turning what the core reports (firings, CCS status changes, the initial tasks) into
// journal records.
#include <vector>

#include "runtime/core/ccs.h"
#include "runtime/core/firing.h"
#include "runtime/core/csl_state.h"
#include "runtime/engine/journal_records.h"

namespace csl::runtime {

FiringRecord firing_record(const Firing& firing);
// A task created (in todo) as a history line; cause: "firing", "patch".
TaskEventRecord created_task_event(std::string task, std::string mission, double time,
                                   std::string cause);
// A status change the core made as a history line; cause: "ccs", "patch".
TaskEventRecord status_change_event(const CslState& state, const StatusChange& change,
                                    std::string cause);
// Each created task, as a history line ("firing").
void append_firing_events(const Firing& firing, double now, std::vector<TaskEventRecord>& out);
// Each status change the core took from a CCS report ("ccs").
void append_ccs_events(const CslState& state, const CcsApplyResult& result,
                       std::vector<TaskEventRecord>& out);
// Every task of a freshly loaded controller ("initial").
std::vector<TaskEventRecord> initial_task_events(const CslState& state);

}  // namespace csl::runtime
