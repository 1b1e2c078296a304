#include "frontend/xml/mcl_reader.h"

#include <fmt/format.h>

#include "frontend/xml/limits.h"
#include "frontend/xml/primitive_xml.h"

namespace csl::frontend::xml_detail {
namespace {

constexpr std::string_view kMissionContent = "TRANSITION, IARC, OARC, MISSION (composite) or "
                                             "one TRAVEL or TRACK (primitive)";

ast::Condition read_condition(ReadContext& context, const xmlNode* node) {
  ast::Condition condition;
  condition.location = context.where(node);
  AttributeReader attributes(context, node,
                             {{"onStatus", false}, {"scope", false}, {"timer", false},
                              {"signal", false}});
  bool on_status = attributes.has("onStatus");
  bool timer = attributes.has("timer");
  bool signal = attributes.has("signal");
  if (int{on_status} + int{timer} + int{signal} > 1) {
    context.error(node, "<CONDITION> must have exactly one of onStatus, timer and signal, not "
                        "several");
  } else if (!on_status && !timer && !signal) {
    context.error(node, "<CONDITION> must have exactly one of onStatus (a task status), "
                        "timer (seconds) and signal (a signal name)");
  }
  if (signal && !timer) {
    if (attributes.has("scope")) {
      context.error(node, attributes.location("scope"),
                    "scope applies only to onStatus conditions, not to signal");
    }
    condition.test = ast::SignalCondition{attributes.ref("signal")};
  } else if (timer) {
    if (attributes.has("scope")) {
      context.error(node, attributes.location("scope"),
                    "scope applies only to onStatus conditions, not to timer");
    }
    condition.test = ast::TimerCondition{attributes.number("timer").value_or(0)};
  } else {
    ast::StatusCondition status;
    status.status = attributes
                        .choice<ir::TaskStatus>("onStatus", ir::parse_task_status,
                                                "a task status",
                                                "one of todo, assigned, done, cancelled")
                        .value_or(ir::TaskStatus::Done);
    status.scope = attributes
                       .choice<ir::Scope>("scope", ir::parse_scope, "a condition scope",
                                          "one of task, mission")
                       .value_or(ir::Scope::Task);
    condition.test = status;
  }
  for (const xmlNode* child : context.children(node)) {
    context.unexpected_child(node, child, "nothing (CONDITION is empty)");
  }
  return condition;
}

void read_action(ReadContext& context, const xmlNode* node, ast::InputArc& arc) {
  AttributeReader attributes(context, node, {{"remove", false}, {"clear", false}});
  arc.action = attributes
                   .choice<ir::RemoveAction>("remove", ir::parse_remove_action, "a remove action",
                                             "one of one, all")
                   .value_or(ir::RemoveAction::One);
  arc.clear_signal =
      attributes
          .choice<bool>("clear",
                        [](std::string_view v) -> std::optional<bool> {
                          if (v == "true") return true;
                          if (v == "false") return false;
                          return std::nullopt;
                        },
                        "a clear flag", "one of true, false")
          .value_or(false);
  arc.action_written = true;
  for (const xmlNode* child : context.children(node)) {
    context.unexpected_child(node, child, "nothing (ACTION is empty)");
  }
}

void no_children(ReadContext& context, const xmlNode* node) {
  for (const xmlNode* child : context.children(node)) {
    context.unexpected_child(node, child, fmt::format("nothing ({} is empty)", element_name(node)));
  }
}

ast::Transition read_transition(ReadContext& context, const xmlNode* node) {
  AttributeReader attributes(context, node, {{"id", true}});
  no_children(context, node);
  return ast::Transition{attributes.ref("id"), context.where(node)};
}

ast::OutputArc read_output_arc(ReadContext& context, const xmlNode* node) {
  AttributeReader attributes(context, node,
                             {{"id", true}, {"transition", true}, {"mission", true}});
  no_children(context, node);
  return ast::OutputArc{attributes.ref("id"), attributes.ref("transition"),
                        attributes.ref("mission"), context.where(node)};
}

// What a composite mission may hold.
bool is_member(std::string_view name) {
  return name == "TRANSITION" || name == "IARC" || name == "OARC" || name == "MISSION";
}

template <typename T>  // ast::Token or ast::Task
T read_task_element(ReadContext& context, const xmlNode* node) {
  AttributeReader attributes(context, node, {{"mid", true}, {"id", true}});
  no_children(context, node);
  return T{attributes.ref("mid"), attributes.ref("id"), context.where(node)};
}

}  // namespace

ast::InputArc read_input_arc(ReadContext& context, const xmlNode* node) {
  ast::InputArc arc;
  arc.location = context.where(node);
  AttributeReader attributes(context, node,
                             {{"id", true}, {"mission", true}, {"transition", true}});
  arc.id = attributes.ref("id");
  arc.mission = attributes.ref("mission");
  arc.transition = attributes.ref("transition");
  const xmlNode* condition = nullptr;
  const xmlNode* action = nullptr;
  for (const xmlNode* child : context.children(node)) {
    std::string_view name = element_name(child);
    if (name == "CONDITION") {
      if (condition != nullptr) {
        context.error(child, "an <IARC> has exactly one <CONDITION>; this is a second one");
        continue;
      }
      if (action != nullptr) {
        context.error(child, "<CONDITION> must come before <ACTION> in <IARC>");
      }
      condition = child;
      arc.condition = read_condition(context, child);
    } else if (name == "ACTION") {
      if (action != nullptr) {
        context.error(child, "an <IARC> has at most one <ACTION>; this is a second one");
        continue;
      }
      action = child;
      read_action(context, child, arc);
    } else {
      context.unexpected_child(node, child, "CONDITION, then optionally ACTION");
    }
  }
  if (condition == nullptr) {
    context.error(node, fmt::format("<IARC> '{}' has no <CONDITION>; an input arc needs one",
                                    arc.id.text));
  }
  return arc;
}

ast::Mission read_mission(ReadContext& context, const xmlNode* node, int depth) {
  ast::Mission mission;
  mission.location = context.where(node);
  AttributeReader attributes(context, node, {{"mid", true}, {"name", false}});
  mission.mid = attributes.ref("mid");
  mission.name = attributes.text("name");
  if (depth > kMaxXmlNestingOption) {
    context.error(node, fmt::format("missions are nested too deeply (more than {} levels)",
                                    kMaxXmlNestingOption));
    return mission;
  }
  const xmlNode* primitive = nullptr;
  const xmlNode* composite = nullptr;  // the first composite child
  ElementChildren children = context.children(node);
  std::size_t members = 0;
  for (const xmlNode* child : children) {
    if (is_member(element_name(child))) ++members;
  }
  mission.children.reserve(members);
  for (const xmlNode* child : children) {
    std::string_view name = element_name(child);
    if (is_primitive_element(child)) {
      if (primitive != nullptr) {
        context.error(child, fmt::format("MISSION '{}' has more than one TRAVEL/TRACK; a "
                                         "primitive mission has exactly one",
                                         mission.mid.text));
        continue;
      }
      primitive = child;
      mission.primitive = read_primitive(context, child);
    } else if (is_member(name)) {
      if (composite == nullptr) composite = child;
      if (auto element = read_element(context, node, child, depth + 1)) {
        mission.children.push_back(std::move(*element));
      }
    } else {
      context.unexpected_child(node, child, kMissionContent);
    }
  }
  if (primitive != nullptr && composite != nullptr) {
    context.error(node, fmt::format("MISSION '{}' mixes a {} primitive with composite children "
                                    "(first: {}); a mission is either primitive (one TRAVEL "
                                    "or TRACK) or composite",
                                    mission.mid.text, element_name(primitive), tag(composite)));
  }
  return mission;
}

std::optional<ast::Element> read_element(ReadContext& context, const xmlNode* parent,
                                         const xmlNode* node, int depth) {
  std::string_view name = element_name(node);
  if (name == "MISSION") return ast::Element{read_mission(context, node, depth)};
  if (name == "TRANSITION") return ast::Element{read_transition(context, node)};
  if (name == "IARC") return ast::Element{read_input_arc(context, node)};
  if (name == "OARC") return ast::Element{read_output_arc(context, node)};
  if (name == "TOKEN") return ast::Element{read_task_element<ast::Token>(context, node)};
  if (name == "TASK") return ast::Element{read_task_element<ast::Task>(context, node)};
  context.unexpected_child(parent, node, kElementNames);
  return std::nullopt;
}

ast::MclDocument read_mcl(ReadContext& context, const xmlNode* root) {
  ast::MclDocument document;
  document.location = context.where(root);
  AttributeReader attributes(context, root, {});
  ElementChildren children = context.children(root);
  document.elements.reserve(children.count());
  for (const xmlNode* child : children) {
    if (auto element = read_element(context, root, child, 1)) {
      document.elements.push_back(std::move(*element));
    }
  }
  return document;
}

}  // namespace csl::frontend::xml_detail
