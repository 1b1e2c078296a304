#include "frontend/xml/xml_writer.h"

#include <algorithm>
#include <variant>
#include <vector>

#include "frontend/xml/primitive_xml.h"
#include "frontend/xml/xml_emitter.h"
#include "ir/canonical_order.h"
#include "support/numbers.h"

namespace csl::frontend {
namespace {

using xml_detail::XmlAttributes;
using xml_detail::XmlEmitter;

using ast::canonical_order;  // ir/canonical_order.h: the order of xml_writer.h

XmlAttributes mission_attributes(const ast::Mission& mission) {
  XmlAttributes attributes{{"mid", mission.mid.text}};
  if (mission.name) attributes.emplace_back("name", *mission.name);
  return attributes;
}

void write_input_arc(XmlEmitter& out, const ast::InputArc& arc) {
  out.open("IARC", {{"id", arc.id.text},
                    {"mission", arc.mission.text},
                    {"transition", arc.transition.text}});
  if (const auto* status = std::get_if<ast::StatusCondition>(&arc.condition.test)) {
    out.empty("CONDITION", {{"onStatus", std::string(ir::to_string(status->status))},
                            {"scope", std::string(ir::to_string(status->scope))}});
  } else if (const auto* timer = std::get_if<ast::TimerCondition>(&arc.condition.test)) {
    out.empty("CONDITION", {{"timer", format_number(timer->seconds)}});
  } else {
    out.empty("CONDITION", {{"signal", std::get<ast::SignalCondition>(arc.condition.test).name.text}});
  }
  XmlAttributes action{{"remove", std::string(ir::to_string(arc.action))}};
  if (arc.clear_signal) action.emplace_back("clear", "true");
  out.empty("ACTION", action);
  out.close("IARC");
}

// Every element but a composite mission with children.
void write_leaf(XmlEmitter& out, const ast::Element& element) {
  struct Visitor {
    XmlEmitter& out;
    void operator()(const ast::Mission& mission) const {
      if (!mission.is_primitive()) {
        out.empty("MISSION", mission_attributes(mission));
        return;
      }
      out.open("MISSION", mission_attributes(mission));
      xml_detail::write_primitive(out, *mission.primitive);
      out.close("MISSION");
    }
    void operator()(const ast::Transition& transition) const {
      out.empty("TRANSITION", {{"id", transition.id.text}});
    }
    void operator()(const ast::InputArc& arc) const { write_input_arc(out, arc); }
    void operator()(const ast::OutputArc& arc) const {
      out.empty("OARC",
                {{"id", arc.id.text}, {"transition", arc.transition.text}, {"mission", arc.mission.text}});
    }
    void operator()(const ast::Token& token) const {
      out.empty("TOKEN", {{"mid", token.mission.text}, {"id", token.task.text}});
    }
    void operator()(const ast::Task& task) const {
      out.empty("TASK", {{"mid", task.mission.text}, {"id", task.task.text}});
    }
  };
  std::visit(Visitor{out}, element.node);
}

bool opens_scope(const ast::Element& element) {
  const auto* mission = std::get_if<ast::Mission>(&element.node);
  return mission != nullptr && !mission->is_primitive() && !mission->children.empty();
}

// Writes elements in canonical order. Iterative, so that no document (the text front
// end may build deeper ones than XML allows) can exhaust the stack.
void write_elements(XmlEmitter& out, const std::vector<ast::Element>& elements) {
  struct Frame {
    std::vector<const ast::Element*> items;
    std::size_t next = 0;
    bool closes_mission = false;
  };
  std::vector<Frame> stack;
  stack.push_back(Frame{canonical_order(elements), 0, false});
  while (!stack.empty()) {
    Frame& frame = stack.back();
    if (frame.next == frame.items.size()) {
      if (frame.closes_mission) out.close("MISSION");
      stack.pop_back();
      continue;
    }
    const ast::Element& element = *frame.items[frame.next++];
    if (!opens_scope(element)) {
      write_leaf(out, element);
      continue;
    }
    const auto& mission = std::get<ast::Mission>(element.node);
    out.open("MISSION", mission_attributes(mission));
    stack.push_back(Frame{canonical_order(mission.children), 0, true});  // frame is now stale
  }
}

void write_element(XmlEmitter& out, const ast::Element& element) {
  if (!opens_scope(element)) {
    write_leaf(out, element);
    return;
  }
  const auto& mission = std::get<ast::Mission>(element.node);
  out.open("MISSION", mission_attributes(mission));
  write_elements(out, mission.children);
  out.close("MISSION");
}

void write_command(XmlEmitter& out, const ast::Command& command) {
  struct Visitor {
    XmlEmitter& out;
    void operator()(const ast::AddCommand& add) const {
      XmlAttributes attributes;
      if (add.parent) attributes.emplace_back("parent", add.parent->text);
      out.open("ADD_ACTION", attributes);
      write_element(out, add.element);
      out.close("ADD_ACTION");
    }
    void operator()(const ast::DeleteCommand& remove) const {
      XmlAttributes attributes{{"id", remove.target.text}};
      if (remove.kind) attributes.emplace_back("kind", std::string(ir::to_string(*remove.kind)));
      out.empty("DELETE_ACTION", attributes);
    }
    void operator()(const ast::UpdateCommand& update) const {
      out.open("UPDATE_ACTION", {{"id", update.target.text}});
      if (const auto* mission = std::get_if<ast::Mission>(&update.replacement)) {
        write_element(out, ast::Element{*mission});
      } else {
        write_input_arc(out, std::get<ast::InputArc>(update.replacement));
      }
      out.close("UPDATE_ACTION");
    }
  };
  std::visit(Visitor{out}, command.action);
}

}  // namespace

std::string write_xml(const ast::Document& document) {
  XmlEmitter out;
  if (const auto* mcl = std::get_if<ast::MclDocument>(&document.body)) {
    if (mcl->elements.empty()) {
      out.empty("MCL");
    } else {
      out.open("MCL");
      write_elements(out, mcl->elements);
      out.close("MCL");
    }
  } else {
    const auto& rpl = std::get<ast::RplProgram>(document.body);
    if (rpl.commands.empty()) {
      out.empty("RPL");
    } else {
      out.open("RPL");
      for (const ast::Command& command : rpl.commands) write_command(out, command);
      out.close("RPL");
    }
  }
  return std::move(out).finish();
}

}  // namespace csl::frontend
