#include "dds/topics.h"

#include <cmath>

namespace csl::dds {
namespace {

dds_duration_t seconds(double s) { return static_cast<dds_duration_t>(std::llround(s * 1e9)); }

// Reliable, the latest sample per key kept for late joiners.
Qos latest_state_qos() {
  Qos q;
  dds_qset_reliability(q.get(), DDS_RELIABILITY_RELIABLE, DDS_SECS(10));
  dds_qset_durability(q.get(), DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(q.get(), DDS_HISTORY_KEEP_LAST, 1);
  dds_qset_durability_service(q.get(), 0, DDS_HISTORY_KEEP_LAST, 1, DDS_LENGTH_UNLIMITED,
                              DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
  return q;
}

}  // namespace

Qos task_state_qos() { return latest_state_qos(); }

Qos resource_state_qos() {
  Qos q;
  dds_qset_reliability(q.get(), DDS_RELIABILITY_BEST_EFFORT, 0);
  dds_qset_durability(q.get(), DDS_DURABILITY_VOLATILE);
  dds_qset_history(q.get(), DDS_HISTORY_KEEP_LAST, 1);
  return q;
}

Qos agent_message_qos() { return resource_state_qos(); }

Qos agent_message_reader_qos() {
  Qos q = agent_message_qos();
  dds_qset_ignorelocal(q.get(), DDS_IGNORELOCAL_PARTICIPANT);
  return q;
}

Qos task_report_qos(double lease_seconds) {
  Qos q = latest_state_qos();
  dds_qset_liveliness(q.get(), DDS_LIVELINESS_MANUAL_BY_TOPIC, seconds(lease_seconds));
  return q;
}

Qos task_report_writer_qos(double lease_seconds) {
  Qos q = task_report_qos(lease_seconds);
  dds_qset_writer_data_lifecycle(q.get(), false);
  return q;
}

Qos signal_qos() { return latest_state_qos(); }

}  // namespace csl::dds
