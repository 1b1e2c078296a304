#pragma once
// The CSL topics over DDS (docs/DDS.md), with ROS 2 names, and the QoS of each.
#include <string>

#include "dds/entity.h"

namespace csl::dds {

inline constexpr const char* kTaskStateTopic = "rt/csl/task_state";
inline constexpr const char* kResourceStateTopic = "rt/csl/resource_state";
inline constexpr const char* kAgentMessageTopic = "rt/csl/ccs/agent_message";
inline constexpr const char* kTaskReportTopic = "rt/csl/ccs/task_report";
inline constexpr const char* kSignalTopic = "rt/csl/signal";

// The default lease of a vehicle's liveliness (its heartbeat), wall seconds.
inline constexpr double kDefaultLeaseSeconds = 1.5;

// Task_State: RELIABLE, TRANSIENT_LOCAL, KEEP_LAST 1 (each sample is the whole Task_State),
// with the durability service's history set to the same depth so that a late joiner gets
// the latest sample (CycloneDDS keeps for late joiners what durability_service says).
Qos task_state_qos();
// Resource_State: BEST_EFFORT, VOLATILE, KEEP_LAST 1 per vehicle (keyed).
Qos resource_state_qos();
// Between vehicles: BEST_EFFORT, KEEP_LAST 1 per sender; the protocol tolerates loss.
Qos agent_message_qos();
// A vehicle's reader of the protocol messages: agent_message_qos(), and the participant's
// own writer is not matched (DDS_IGNORELOCAL_PARTICIPANT). A vehicle never needed its own
// messages; and with KEEP_LAST 1 per sender its own sample, delivered as it is written,
// would replace one of another process using its id that arrived between the round's take
// and its write (docs/DDS.md, "One process per vehicle id").
Qos agent_message_reader_qos();
// A vehicle's task report: RELIABLE, TRANSIENT_LOCAL (a restarted engine gets every
// vehicle's latest at once), KEEP_LAST 1 per vehicle, liveliness MANUAL_BY_TOPIC with
// `lease_seconds`: every report asserts it; a vehicle that stops reporting for a lease is
// not alive, and its instance shows NOT_ALIVE_NO_WRITERS to the engine.
Qos task_report_qos(double lease_seconds);
// A vehicle's writer of its reports: task_report_qos(), and its instance is not disposed
// when the writer is deleted (autodispose_unregistered_instances false): deleted, the
// writer only unregisters it, so with no other writer the engine sees NOT_ALIVE_NO_WRITERS
// at once, and a second process of the same id that stops (docs/DDS.md, "One process per
// vehicle id") leaves the instance alive for the one that goes on. (CycloneDDS 0.10 does
// not dispose a deleted writer's instances whatever the policy: tried, NOT_ALIVE_NO_WRITERS
// either way; the DDS specification has a deleted writer dispose them when the policy is
// set, its default, so it is cleared here rather than left to the implementation.)
Qos task_report_writer_qos(double lease_seconds);
// External signals (docs/DDS.md, "Signals"): RELIABLE (a change must not be lost: it may
// be the one sighting), TRANSIENT_LOCAL with KEEP_LAST 1 per name and the durability
// service at the same depth, so that an engine started or restarted while a detector is
// running reads the latest change of each signal it raised (a restarted engine skips
// those it journaled before: dds/signal_reader.h).
Qos signal_qos();

}  // namespace csl::dds
