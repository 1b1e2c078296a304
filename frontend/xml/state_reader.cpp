#include <fmt/format.h>

#include <array>
#include <map>
#include <string>

#include "frontend/xml/dtd.h"
#include "frontend/xml/node_reader.h"
#include "frontend/xml/primitive_xml.h"
#include "frontend/xml/state_xml.h"
#include "frontend/xml/xml_document.h"
#include "ir/state_vocabulary.h"
#include "support/numbers.h"

namespace csl::frontend {
namespace {

using xml_detail::AttributeReader;
using xml_detail::ReadContext;
using xml_detail::element_name;

constexpr std::array<std::string_view, 8> kStateVocabulary = {
    "Task_State", "TASK", "TRAVEL", "TRACK", "POINT", "Resource_State", "RESOURCE", "Token_State"};


// Parses `file`, checks that its root is `root_name` and hands the root to `read`.
template <typename State, typename Read>
std::optional<State> read_state(const SourceManager& sources, SourceId file,
                                Diagnostics& diagnostics, std::string_view root_name, Read read) {
  std::string expected = fmt::format("<{}>", root_name);
  std::optional<xml_detail::ParsedXml> parsed =
      xml_detail::parse_xml(sources, file, csl_state_dtd(), expected, diagnostics);
  if (!parsed) return std::nullopt;
  ReadContext context(*parsed, diagnostics, kStateVocabulary);
  const xmlNode* root = xmlDocGetRootElement(parsed->doc.get());
  if (element_name(root) != root_name) {
    context.error(root, fmt::format("the root element {} is not a {} document; expected {}",
                                    xml_detail::tag(root), root_name, expected));
    return std::nullopt;
  }
  State state = read(context, root);
  context.finish();
  if (context.failed()) return std::nullopt;
  return state;
}

ir::TaskRecord read_task(ReadContext& context, const xmlNode* node) {
  AttributeReader attributes(context, node,
                             {{"id", true}, {"mid", true}, {"creation_time", true},
                              {"status", true}, {"status_time", true}, {"agent_ID", false},
                              {"step", false}, {"cost", false}});
  ir::TaskRecord task;
  task.id = attributes.text("id").value_or("");
  task.mission = attributes.text("mid").value_or("");
  task.creation_time = attributes.number("creation_time").value_or(0);
  task.status = attributes
                    .choice<ir::TaskStatus>("status", ir::parse_task_status, "a task status",
                                            "one of todo, assigned, done, cancelled")
                    .value_or(ir::TaskStatus::Todo);
  task.status_time = attributes.number("status_time").value_or(0);
  task.agent_id = attributes.text("agent_ID").value_or("");
  task.step = attributes.integer("step").value_or(-1);
  task.cost = attributes.number("cost").value_or(0);
  for (const xmlNode* child : context.children(node)) {
    if (xml_detail::is_primitive_element(child) && !task.definition) {
      task.definition = xml_detail::read_primitive(context, child);
    } else {
      context.unexpected_child(node, child, "one TRAVEL or TRACK (the task's definition)");
    }
  }
  return task;
}

ir::TaskState read_task_state_root(ReadContext& context, const xmlNode* root) {
  ir::TaskState state;
  AttributeReader attributes(context, root, {{"agent_ID", true}, {"send_time", true}});
  state.agent_id = attributes.text("agent_ID").value_or("");
  state.send_time = attributes.number("send_time").value_or(0);
  for (const xmlNode* child : context.children(root)) {
    if (element_name(child) == "TASK") {
      state.tasks.push_back(read_task(context, child));
    } else {
      context.unexpected_child(root, child, "TASK");
    }
  }
  return state;
}

// A number of a RESOURCE that must lie in `range` (ir/state_vocabulary.h), reported at its
// attribute otherwise: no NaN, no position off the globe enters the state.
std::optional<double> number_in(ReadContext& context, const xmlNode* node,
                                AttributeReader& attributes, std::string_view name,
                                ir::ValueRange range) {
  std::optional<double> value = attributes.number(name);
  if (value && !range.contains(*value)) {
    context.error(node, attributes.location(name),
                  fmt::format("{}={} on <RESOURCE> is out of range; it must be in [{}, {}]", name,
                              format_number(*value), format_number(range.low),
                              format_number(range.high)));
  }
  return value;
}

ir::ResourceRecord read_resource(ReadContext& context, const xmlNode* node,
                                 const ResourceStateRules& rules) {
  AttributeReader attributes(
      context, node,
      {{"agent_id", true}, {"task_id", false}, {"status", true}, {"status_time", true},
       {"lat", true}, {"lon", true}, {"alt", true}, {"pitch", false}, {"roll", false},
       {"yaw", false}, {"velocity", false}, {"fuel_level", false}, {"battery_level", false},
       {"error_message", false}});
  ir::ResourceRecord resource;
  resource.agent_id = attributes.text("agent_id").value_or("");
  if (attributes.has("agent_id") && resource.agent_id.empty()) {
    context.error(node, attributes.location("agent_id"), "agent_id on <RESOURCE> is empty");
  }
  resource.task_id = attributes.text("task_id");
  resource.status = attributes
                        .choice<ir::ResourceStatus>("status", ir::parse_resource_status,
                                                    "a resource status", "one of idle, assigned")
                        .value_or(ir::ResourceStatus::Idle);
  const auto in = [&](std::string_view name, ir::ValueRange range) {
    return number_in(context, node, attributes, name, range);
  };
  resource.status_time = in("status_time", ir::kTimeRange).value_or(0);
  resource.lat = in("lat", ir::kLatitudeRange).value_or(0);
  resource.lon = in("lon", ir::kLongitudeRange).value_or(0);
  resource.alt = in("alt", ir::kAltitudeRange).value_or(0);
  resource.pitch = in("pitch", ir::kAngleRange);
  resource.roll = in("roll", ir::kAngleRange);
  resource.yaw = in("yaw", ir::kAngleRange);
  resource.velocity = in("velocity", rules.velocity);
  resource.fuel_level = in("fuel_level", ir::kLevelRange);
  resource.battery_level = in("battery_level", ir::kLevelRange);
  resource.error_message = attributes.text("error_message");
  for (const xmlNode* child : context.children(node)) {
    context.unexpected_child(node, child, "nothing (RESOURCE is empty)");
  }
  return resource;
}

ir::ResourceState read_resource_state_root(ReadContext& context, const xmlNode* root,
                                           const ResourceStateRules& rules) {
  ir::ResourceState state;
  AttributeReader attributes(context, root, {{"agent_ID", true}, {"send_time", true}});
  state.agent_id = attributes.text("agent_ID").value_or("");
  state.send_time = attributes.number("send_time").value_or(0);
  std::map<std::string, const xmlNode*> seen;  // agent_id -> its first RESOURCE
  for (const xmlNode* child : context.children(root)) {
    if (element_name(child) == "RESOURCE") {
      state.resources.push_back(read_resource(context, child, rules));
      const std::string& id = state.resources.back().agent_id;
      if (id.empty()) continue;
      const auto [first, fresh] = seen.emplace(id, child);
      if (!fresh) {
        context.error(child, fmt::format("agent_id '{}' has a RESOURCE already (line {}); one "
                                          "RESOURCE per agent", id,
                                          context.where(first->second).line));
      }
    } else {
      context.unexpected_child(root, child, "RESOURCE");
    }
  }
  return state;
}

ir::TokenState read_token_state_root(ReadContext& context, const xmlNode* root) {
  ir::TokenState state;
  AttributeReader attributes(context, root, {});
  for (const xmlNode* child : context.children(root)) {
    if (element_name(child) != "TOKEN") {
      context.unexpected_child(root, child, "TOKEN");
      continue;
    }
    AttributeReader token(context, child, {{"mid", true}, {"id", true}});
    state.tokens.push_back(
        ir::TokenRecord{token.text("mid").value_or(""), token.text("id").value_or("")});
    for (const xmlNode* inner : context.children(child)) {
      context.unexpected_child(child, inner, "nothing (TOKEN is empty)");
    }
  }
  return state;
}

}  // namespace

std::optional<ir::TaskState> read_task_state(const SourceManager& sources, SourceId file,
                                             Diagnostics& diagnostics) {
  return read_state<ir::TaskState>(sources, file, diagnostics, "Task_State",
                                   read_task_state_root);
}

std::optional<ir::ResourceState> read_resource_state(const SourceManager& sources, SourceId file,
                                                     Diagnostics& diagnostics) {
  return read_resource_state_with(sources, file, diagnostics, ResourceStateRules{});
}

std::optional<ir::ResourceState> read_resource_state_with(const SourceManager& sources,
                                                          SourceId file, Diagnostics& diagnostics,
                                                          const ResourceStateRules& rules) {
  return read_state<ir::ResourceState>(
      sources, file, diagnostics, "Resource_State",
      [&](ReadContext& context, const xmlNode* root) {
        return read_resource_state_root(context, root, rules);
      });
}

std::optional<ir::TokenState> read_token_state(const SourceManager& sources, SourceId file,
                                               Diagnostics& diagnostics) {
  return read_state<ir::TokenState>(sources, file, diagnostics, "Token_State",
                                    read_token_state_root);
}

}  // namespace csl::frontend
