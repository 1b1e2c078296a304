#include "frontend/xml/rpl_reader.h"

#include <fmt/format.h>

#include "frontend/xml/mcl_reader.h"

namespace csl::frontend::xml_detail {
namespace {

constexpr std::string_view kCommands = "ADD_ACTION, DELETE_ACTION, UPDATE_ACTION";

ast::AddCommand read_add(ReadContext& context, const xmlNode* node) {
  ast::AddCommand add;
  add.location = context.where(node);
  AttributeReader attributes(context, node, {{"parent", false}});
  add.parent = attributes.optional_ref("parent");
  bool found = false;
  for (const xmlNode* child : context.children(node)) {
    if (found) {
      context.error(child, fmt::format("<ADD_ACTION> adds exactly one element; put {} in an "
                                       "<ADD_ACTION> of its own",
                                       tag(child)));
      context.covers(node);
      continue;
    }
    if (auto element = read_element(context, node, child, 1)) {
      add.element = std::move(*element);
      found = true;
    }
  }
  if (!found) {
    context.error(node, fmt::format("<ADD_ACTION> has nothing to add; it needs exactly one of {}",
                                    kElementNames));
  }
  return add;
}

ast::DeleteCommand read_delete(ReadContext& context, const xmlNode* node) {
  ast::DeleteCommand remove;
  remove.location = context.where(node);
  AttributeReader attributes(context, node, {{"id", true}, {"kind", false}});
  remove.target = attributes.ref("id");
  remove.kind = attributes.choice<ir::ElementKind>("kind", ir::parse_element_kind,
                                                   "an element kind",
                                                   "one of MISSION, TRANSITION, IARC, OARC, "
                                                   "TOKEN, TASK");
  for (const xmlNode* child : context.children(node)) {
    context.unexpected_child(node, child, "nothing (DELETE_ACTION is empty)");
  }
  return remove;
}

// The paper: "the updating option is available only for missions and incoming arcs";
// docs/SEMANTICS.md section 5 narrows missions to primitive ones.
void cannot_update(ReadContext& context, const xmlNode* node, const xmlNode* child,
                   std::string_view what) {
  context.error(child, fmt::format("<UPDATE_ACTION> cannot update {}: only primitive missions "
                                   "(MISSION with TRAVEL or TRACK) and input arcs (IARC) can be "
                                   "updated; use DELETE_ACTION then ADD_ACTION instead",
                                   what));
  context.covers(node);
}

ast::UpdateCommand read_update(ReadContext& context, const xmlNode* node) {
  ast::UpdateCommand update;
  update.location = context.where(node);
  AttributeReader attributes(context, node, {{"id", true}});
  update.target = attributes.ref("id");
  bool found = false;
  for (const xmlNode* child : context.children(node)) {
    std::string_view name = element_name(child);
    if (found) {
      context.error(child, fmt::format("<UPDATE_ACTION> replaces exactly one element; put {} "
                                       "in an <UPDATE_ACTION> of its own",
                                       tag(child)));
      context.covers(node);
      continue;
    }
    const ast::Ref* replaced = nullptr;
    if (name == "MISSION") {
      found = true;
      ast::Mission mission = read_mission(context, child, 1);
      if (!mission.is_primitive()) {
        cannot_update(context, node, child,
                      fmt::format("the composite MISSION '{}'", mission.mid.text));
      }
      update.replacement = std::move(mission);
      replaced = &std::get<ast::Mission>(update.replacement).mid;
    } else if (name == "IARC") {
      found = true;
      update.replacement = read_input_arc(context, child);
      replaced = &std::get<ast::InputArc>(update.replacement).id;
    } else if (name == "TRANSITION" || name == "OARC" || name == "TOKEN" || name == "TASK") {
      found = true;
      cannot_update(context, node, child, fmt::format("a {}", name));
    } else {
      context.unexpected_child(node, child, "MISSION (primitive) or IARC");
    }
    if (replaced != nullptr && attributes.has("id") && !replaced->text.empty() &&
        replaced->text != update.target.text) {
      context.error(node, attributes.location("id"),
                    fmt::format("<UPDATE_ACTION> id={} does not match the {} it carries ({})",
                                quoted(update.target.text), tag(child), quoted(replaced->text)));
    }
  }
  if (!found) {
    context.error(node, "<UPDATE_ACTION> has nothing to update; it needs exactly one MISSION "
                        "(primitive) or IARC");
  }
  return update;
}

}  // namespace

ast::RplProgram read_rpl(ReadContext& context, const xmlNode* root) {
  ast::RplProgram program;
  program.location = context.where(root);
  AttributeReader attributes(context, root, {});
  for (const xmlNode* child : context.children(root)) {
    std::string_view name = element_name(child);
    if (name == "ADD_ACTION") {
      program.commands.push_back(ast::Command{read_add(context, child)});
    } else if (name == "DELETE_ACTION") {
      program.commands.push_back(ast::Command{read_delete(context, child)});
    } else if (name == "UPDATE_ACTION") {
      program.commands.push_back(ast::Command{read_update(context, child)});
    } else {
      context.unexpected_child(root, child, kCommands);
    }
  }
  return program;
}

}  // namespace csl::frontend::xml_detail
