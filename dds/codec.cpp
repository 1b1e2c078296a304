#include "dds/codec.h"

#include <algorithm>
#include <memory>

#include "ir/state_vocabulary.h"
#include "ir/vocabulary.h"
#include "sim/geometry/pose.h"

namespace csl::dds {
namespace {

template <class Sequence>
std::vector<std::string> strings(const Sequence& s) {
  std::vector<std::string> out;
  out.reserve(s._length);
  for (std::uint32_t i = 0; i < s._length; ++i) out.push_back(str(s._buffer[i]));
  return out;
}

template <class Sequence>
void encode_strings(const std::vector<std::string>& in, Sequence& out) {
  resize(out, in.size());
  for (std::size_t i = 0; i < in.size(); ++i) out._buffer[i] = dup(in[i]);
}

void encode(const ast::Primitive& p, csl_msgs_msg_dds__Primitive_& out) {
  out.behavior = dup(std::string(ir::to_string(p.behavior)));
  out.dimension = p.dimension;
  out.reference = dup(p.reference);
  out.has_radius = p.radius.has_value();
  out.radius = p.radius.value_or(0);
  out.has_width = p.width.has_value();
  out.width = p.width.value_or(0);
  resize(out.points, p.points.size());
  for (std::size_t i = 0; i < p.points.size(); ++i) {
    auto& q = out.points._buffer[i];
    q.lat = p.points[i].lat;
    q.lon = p.points[i].lon;
    q.has_alt = p.points[i].alt.has_value();
    q.alt = p.points[i].alt.value_or(0);
  }
}

std::optional<ast::Primitive> decode(const csl_msgs_msg_dds__Primitive_& in) {
  ast::Primitive p;
  const std::string behavior = str(in.behavior);
  if (behavior == ir::to_string(ir::Behavior::Travel)) {
    p.behavior = ir::Behavior::Travel;
  } else if (behavior == ir::to_string(ir::Behavior::Track)) {
    p.behavior = ir::Behavior::Track;
  } else {
    return std::nullopt;
  }
  if (in.dimension < 0 || in.dimension > 2) return std::nullopt;
  p.dimension = in.dimension;
  p.reference = str(in.reference);
  if (in.has_radius) p.radius = in.radius;
  if (in.has_width) p.width = in.width;
  for (std::uint32_t i = 0; i < in.points._length; ++i) {
    const auto& q = in.points._buffer[i];
    ast::Point point;
    point.lat = q.lat;
    point.lon = q.lon;
    if (q.has_alt) point.alt = q.alt;
    p.points.push_back(point);
  }
  if (p.points.size() < static_cast<std::size_t>(ir::min_points(p.dimension))) return std::nullopt;
  return p;
}

struct GeoPose {
  double lat = 0, lon = 0, yaw = 0;
};

GeoPose to_geo(const sim::Pose& pose, const sim::LocalFrame& frame) {
  const sim::GeoPosition g = frame.to_geo(pose.position);
  return GeoPose{g.lat, g.lon, sim::yaw_degrees_from_heading(pose.heading)};
}

sim::Pose from_geo(double lat, double lon, double yaw, const sim::LocalFrame& frame) {
  return sim::Pose{frame.to_local(lat, lon), sim::heading_from_yaw_degrees(yaw)};
}

void encode(const std::vector<ccs::Claim>& in, dds_sequence_csl_msgs_msg_dds__Claim_& out) {
  resize(out, in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    auto& c = out._buffer[i];
    c.task = dup(in[i].task);
    c.agent = dup(in[i].agent);
    c.bid = in[i].bid;
    c.step = in[i].step;
  }
}

std::vector<ccs::Claim> decode(const dds_sequence_csl_msgs_msg_dds__Claim_& in) {
  std::vector<ccs::Claim> out;
  out.reserve(in._length);
  for (std::uint32_t i = 0; i < in._length; ++i) {
    const auto& c = in._buffer[i];
    out.push_back(ccs::Claim{str(c.task), str(c.agent), c.bid, c.step});
  }
  return out;
}

void encode(const ccs::StartState& s, const sim::LocalFrame& frame,
            csl_msgs_msg_dds__StartState_& out) {
  const GeoPose pose = to_geo(s.pose, frame);
  out.lat = pose.lat;
  out.lon = pose.lon;
  out.yaw = pose.yaw;
  out.speed = s.speed;
  out.turn_radius = s.turn_radius;
  out.started = s.started;
  const GeoPose end = s.started ? to_geo(s.started_end, frame) : pose;
  out.started_end_lat = end.lat;
  out.started_end_lon = end.lon;
  out.started_end_yaw = end.yaw;
  out.busy_seconds = s.busy_seconds;
  out.closed = s.closed;
}

ccs::StartState decode(const csl_msgs_msg_dds__StartState_& in, const sim::LocalFrame& frame) {
  ccs::StartState s;
  s.pose = from_geo(in.lat, in.lon, in.yaw, frame);
  s.speed = in.speed;
  s.turn_radius = in.turn_radius;
  s.started = in.started;
  if (s.started) s.started_end = from_geo(in.started_end_lat, in.started_end_lon, in.started_end_yaw, frame);
  s.busy_seconds = in.busy_seconds;
  s.closed = in.closed;
  return s;
}

}  // namespace

void encode(const ir::TaskState& state, TaskStateMsg& out) {
  out.agent_id = dup(state.agent_id);
  out.send_time = state.send_time;
  resize(out.tasks, state.tasks.size());
  for (std::size_t i = 0; i < state.tasks.size(); ++i) {
    const ir::TaskRecord& r = state.tasks[i];
    auto& t = out.tasks._buffer[i];
    t.id = dup(r.id);
    t.mission = dup(r.mission);
    t.creation_time = r.creation_time;
    t.status = dup(std::string(ir::to_string(r.status)));
    t.status_time = r.status_time;
    t.agent_id = dup(r.agent_id);
    t.step = r.step;
    t.cost = r.cost;
    resize(t.definition, r.definition ? 1 : 0);
    if (r.definition) encode(*r.definition, t.definition._buffer[0]);
  }
}

ir::TaskState decode(const TaskStateMsg& in) {
  ir::TaskState state;
  state.agent_id = str(in.agent_id);
  state.send_time = in.send_time;
  for (std::uint32_t i = 0; i < in.tasks._length; ++i) {
    const auto& t = in.tasks._buffer[i];
    ir::TaskRecord r;
    r.id = str(t.id);
    r.mission = str(t.mission);
    r.creation_time = t.creation_time;
    const auto status = ir::parse_task_status(str(t.status));
    if (!status) continue;
    r.status = *status;
    r.status_time = t.status_time;
    r.agent_id = str(t.agent_id);
    r.step = t.step;
    r.cost = t.cost;
    if (t.definition._length == 1) r.definition = decode(t.definition._buffer[0]);
    state.tasks.push_back(std::move(r));
  }
  return state;
}

// One RESOURCE per sample in practice (a vehicle's own), but the sequence carries any.
void encode(const ir::ResourceState& state, ResourceStateMsg& out) {
  out.agent_id = dup(state.agent_id);
  out.send_time = state.send_time;
  resize(out.resources, state.resources.size());
  for (std::size_t i = 0; i < state.resources.size(); ++i) {
    const ir::ResourceRecord& r = state.resources[i];
    auto& o = out.resources._buffer[i];
    o.agent_id = dup(r.agent_id);
    o.task_id = dup(r.task_id.value_or(""));
    o.status = dup(std::string(ir::to_string(r.status)));
    o.status_time = r.status_time;
    o.lat = r.lat;
    o.lon = r.lon;
    o.alt = r.alt;
    o.pitch = r.pitch.value_or(0);
    o.roll = r.roll.value_or(0);
    o.yaw = r.yaw.value_or(0);
    o.velocity = r.velocity.value_or(0);
    o.battery_level = r.battery_level.value_or(100);
    o.error_message = dup(r.error_message.value_or(""));
  }
}

ir::ResourceState decode(const ResourceStateMsg& in) {
  ir::ResourceState state;
  state.agent_id = str(in.agent_id);
  state.send_time = in.send_time;
  for (std::uint32_t i = 0; i < in.resources._length; ++i) {
    const auto& o = in.resources._buffer[i];
    ir::ResourceRecord r;
    r.agent_id = str(o.agent_id);
    if (const std::string task = str(o.task_id); !task.empty()) r.task_id = task;
    r.status = ir::parse_resource_status(str(o.status)).value_or(ir::ResourceStatus::Idle);
    r.status_time = o.status_time;
    r.lat = o.lat;
    r.lon = o.lon;
    r.alt = o.alt;
    r.pitch = o.pitch;
    r.roll = o.roll;
    r.yaw = o.yaw;
    r.velocity = o.velocity;
    r.battery_level = o.battery_level;
    if (const std::string e = str(o.error_message); !e.empty()) r.error_message = e;
    state.resources.push_back(std::move(r));
  }
  return state;
}

void encode(const AgentWire& wire, const sim::LocalFrame& frame, AgentMessageMsg& out) {
  const ccs::AgentMessage& m = wire.message;
  out.sender = dup(m.sender);
  out.send_time = m.send_time;
  out.epoch_number = m.epoch->number;
  encode_strings(m.epoch->members, out.epoch_members);
  encode_strings(m.epoch->tasks, out.epoch_tasks);
  encode(m.claims ? m.claims->claims : std::vector<ccs::Claim>{}, out.claims);
  resize(out.bids, m.bids.size());
  for (std::size_t i = 0; i < m.bids.size(); ++i) {
    auto& b = out.bids._buffer[i];
    b.agent = dup(m.bids[i].agent);
    b.task = dup(m.bids[i].task);
    b.bid = m.bids[i].bid;
  }
  out.lat = wire.lat;
  out.lon = wire.lon;
  out.yaw = wire.yaw_degrees;
  out.current_task_seconds = m.current_task_seconds;
  out.flying = dup(wire.flying);
  encode_strings(wire.done, out.done);
  out.member_index = m.member_index;
  encode(m.start, frame, out.start);
  resize(out.best, m.best ? 1 : 0);
  if (m.best) {
    auto& p = out.best._buffer[0];
    p.proposer = m.best->proposer;
    p.makespan = m.best->makespan;
    p.total_cost = m.best->total_cost;
    encode(m.best->claims, p.claims);
  }
  out.proposals_seen = m.proposals_seen;
  const std::vector<std::uint64_t> none;
  const std::vector<std::uint64_t>& lacks = m.links ? m.links->lacks : none;
  resize(out.lacks, lacks.size());
  std::copy(lacks.begin(), lacks.end(), out.lacks._buffer);
  const std::size_t relays = m.links ? m.links->relays.size() : 0;
  resize(out.relays, relays);
  for (std::size_t i = 0; i < relays; ++i) {
    const ccs::Relay& r = m.links->relays[i];
    auto& o = out.relays._buffer[i];
    o.member_index = r.member_index;
    o.age_seconds = r.age_seconds;
    o.current_task_seconds = r.current_task_seconds;
    resize(o.start, r.has_start ? 1 : 0);
    if (r.has_start) encode(r.start, frame, o.start._buffer[0]);
    o.flying = dup(i < wire.relayed.size() ? wire.relayed[i].flying : std::string());
    encode_strings(i < wire.relayed.size() ? wire.relayed[i].done : std::vector<std::string>{},
                   o.done);
  }
  out.incarnation_start = wire.incarnation.start_ns;
  out.incarnation_random = wire.incarnation.random;
}

AgentWire decode(const AgentMessageMsg& in, const sim::LocalFrame& frame) {
  AgentWire wire;
  ccs::AgentMessage& m = wire.message;
  m.sender = str(in.sender);
  m.send_time = in.send_time;
  ccs::Epoch epoch{in.epoch_number, strings(in.epoch_members), strings(in.epoch_tasks)};
  // The protocol compares sorted lists: a sender that did not sort is not trusted to.
  std::sort(epoch.members.begin(), epoch.members.end());
  std::sort(epoch.tasks.begin(), epoch.tasks.end());
  m.epoch = std::make_shared<const ccs::Epoch>(std::move(epoch));
  m.claims =
      std::make_shared<const ccs::ClaimList>(ccs::ClaimList{decode(in.claims), false, {}});
  for (std::uint32_t i = 0; i < in.bids._length; ++i) {
    const auto& b = in.bids._buffer[i];
    m.bids.push_back(ccs::Bid{str(b.agent), str(b.task), b.bid});
  }
  m.current_task_seconds = in.current_task_seconds;
  wire.lat = in.lat;
  wire.lon = in.lon;
  wire.yaw_degrees = in.yaw;
  m.pose = from_geo(in.lat, in.lon, in.yaw, frame);
  wire.flying = str(in.flying);
  wire.done = strings(in.done);
  // An index the members do not have at the sender's name is not trusted: the agent then
  // looks the sender up by name.
  const auto index = static_cast<std::size_t>(in.member_index);
  m.member_index = in.member_index >= 0 && index < m.epoch->members.size() &&
                           m.epoch->members[index] == m.sender
                       ? in.member_index
                       : -1;
  m.start = decode(in.start, frame);
  if (in.best._length == 1) {
    const auto& p = in.best._buffer[0];
    m.best = std::make_shared<const ccs::Proposal>(ccs::Proposal{
        m.epoch, p.proposer, p.makespan, p.total_cost,
        decode(p.claims)});
  }
  m.proposals_seen = in.proposals_seen;
  // Links: from a member only, the bits as many words as its members need and none past
  // them, at most one relay per other member; otherwise none are taken. A relay not of
  // another member, or whose numbers are not finite and >= 0, is dropped.
  const std::size_t members = m.epoch->members.size();
  const std::size_t words = (members + 63) / 64;
  const bool lacks_fit =
      in.lacks._length == words && words > 0 &&
      (members % 64 == 0 || (in.lacks._buffer[words - 1] >> (members % 64)) == 0);
  if (m.member_index >= 0 && (in.lacks._length == 0 || lacks_fit) && in.relays._length < members &&
      (in.lacks._length > 0 || in.relays._length > 0)) {
    ccs::Links links;
    links.lacks.assign(in.lacks._buffer, in.lacks._buffer + in.lacks._length);
    for (std::uint32_t i = 0; i < in.relays._length; ++i) {
      const auto& r = in.relays._buffer[i];
      ccs::Relay relay;
      relay.member_index = r.member_index;
      relay.age_seconds = r.age_seconds;
      relay.current_task_seconds = r.current_task_seconds;
      if (!ccs::relay_fits(relay, members, m.member_index)) continue;
      relay.has_start = r.start._length == 1;
      if (relay.has_start) relay.start = decode(r.start._buffer[0], frame);
      links.relays.push_back(relay);
      wire.relayed.push_back(AgentWire::RelayedFlight{str(r.flying), strings(r.done)});
    }
    m.links = std::make_shared<const ccs::Links>(std::move(links));
  }
  wire.incarnation = Incarnation{in.incarnation_start, in.incarnation_random};
  return wire;
}

void encode(const TaskReport& report, TaskReportMsg& out) {
  out.vehicle_id = dup(report.vehicle);
  out.send_time = report.send_time;
  out.epoch_number = report.epoch;
  out.settled = report.settled;
  out.flying = dup(report.flying);
  resize(out.plan, report.plan.size());
  for (std::size_t i = 0; i < report.plan.size(); ++i) {
    auto& s = out.plan._buffer[i];
    s.task = dup(report.plan[i].task);
    s.step = report.plan[i].step;
    s.cost = report.plan[i].cost;
  }
  encode_strings(report.done, out.done);
  out.incarnation_start = report.incarnation.start_ns;
  out.incarnation_random = report.incarnation.random;
}

TaskReport decode(const TaskReportMsg& in) {
  TaskReport report;
  report.vehicle = str(in.vehicle_id);
  report.send_time = in.send_time;
  report.epoch = in.epoch_number;
  report.settled = in.settled;
  report.flying = str(in.flying);
  for (std::uint32_t i = 0; i < in.plan._length; ++i) {
    const auto& s = in.plan._buffer[i];
    report.plan.push_back(PlanStep{str(s.task), s.step, s.cost});
  }
  report.done = strings(in.done);
  report.incarnation = Incarnation{in.incarnation_start, in.incarnation_random};
  return report;
}

void encode(const SignalWire& signal, SignalMsg& out) {
  out.name = dup(signal.name);
  out.value = signal.value;
  out.has_point = signal.point.has_value();
  out.lat = signal.point ? signal.point->lat : 0;
  out.lon = signal.point ? signal.point->lon : 0;
  out.source = dup(signal.source);
  out.send_time = signal.send_time;
}

SignalWire decode(const SignalMsg& in) {
  SignalWire signal;
  signal.name = str(in.name);
  signal.value = in.value;
  if (in.has_point) signal.point = runtime::GeoPoint{in.lat, in.lon};
  signal.source = str(in.source);
  signal.send_time = in.send_time;
  return signal;
}

}  // namespace csl::dds
