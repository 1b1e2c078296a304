#include "frontend/xml/primitive_xml.h"
#include "frontend/xml/state_xml.h"
#include "frontend/xml/xml_emitter.h"
#include "ir/state_vocabulary.h"
#include "support/numbers.h"

namespace csl::frontend {
namespace {

using xml_detail::XmlAttributes;
using xml_detail::XmlEmitter;

void add_number(XmlAttributes& attributes, std::string_view name, std::optional<double> value) {
  if (value) attributes.emplace_back(name, format_number(*value));
}

}  // namespace

std::string write_task_state(const ir::TaskState& state) {
  XmlEmitter out;
  XmlAttributes root{{"agent_ID", state.agent_id}, {"send_time", format_number(state.send_time)}};
  if (state.tasks.empty()) {
    out.empty("Task_State", root);
    return std::move(out).finish();
  }
  out.open("Task_State", root);
  for (const ir::TaskRecord& task : state.tasks) {
    XmlAttributes attributes{{"id", task.id},
                             {"mid", task.mission},
                             {"creation_time", format_number(task.creation_time)},
                             {"status", std::string(ir::to_string(task.status))},
                             {"status_time", format_number(task.status_time)}};
    if (!task.agent_id.empty()) attributes.emplace_back("agent_ID", task.agent_id);
    if (task.step >= 0) attributes.emplace_back("step", std::to_string(task.step));
    if (task.cost != 0) attributes.emplace_back("cost", format_number(task.cost));
    if (!task.definition) {
      out.empty("TASK", attributes);
      continue;
    }
    out.open("TASK", attributes);
    xml_detail::write_primitive(out, *task.definition);
    out.close("TASK");
  }
  out.close("Task_State");
  return std::move(out).finish();
}

std::string write_resource_state(const ir::ResourceState& state) {
  XmlEmitter out;
  XmlAttributes root{{"agent_ID", state.agent_id}, {"send_time", format_number(state.send_time)}};
  if (state.resources.empty()) {
    out.empty("Resource_State", root);
    return std::move(out).finish();
  }
  out.open("Resource_State", root);
  for (const ir::ResourceRecord& r : state.resources) {
    XmlAttributes attributes{{"agent_id", r.agent_id}};
    if (r.task_id) attributes.emplace_back("task_id", *r.task_id);
    attributes.emplace_back("status", std::string(ir::to_string(r.status)));
    attributes.emplace_back("status_time", format_number(r.status_time));
    attributes.emplace_back("lat", format_number(r.lat));
    attributes.emplace_back("lon", format_number(r.lon));
    attributes.emplace_back("alt", format_number(r.alt));
    add_number(attributes, "pitch", r.pitch);
    add_number(attributes, "roll", r.roll);
    add_number(attributes, "yaw", r.yaw);
    add_number(attributes, "velocity", r.velocity);
    add_number(attributes, "fuel_level", r.fuel_level);
    add_number(attributes, "battery_level", r.battery_level);
    if (r.error_message) attributes.emplace_back("error_message", *r.error_message);
    out.empty("RESOURCE", attributes);
  }
  out.close("Resource_State");
  return std::move(out).finish();
}

std::string write_token_state(const ir::TokenState& state) {
  XmlEmitter out;
  if (state.tokens.empty()) {
    out.empty("Token_State");
    return std::move(out).finish();
  }
  out.open("Token_State");
  for (const ir::TokenRecord& token : state.tokens) {
    out.empty("TOKEN", {{"mid", token.mission}, {"id", token.task}});
  }
  out.close("Token_State");
  return std::move(out).finish();
}

}  // namespace csl::frontend
