#pragma once
// Builders for document ASTs in C++ (the tests do not depend on a parser). Every
// builder takes an optional line; 0 means "no position".
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ir/ast.h"

namespace csl::testing {

inline Location at(std::uint32_t line, std::uint32_t column = 1) {
  return line == 0 ? Location{} : Location{SourceId{0}, line, column};
}
inline ast::Ref ref(std::string text, std::uint32_t line = 0) { return ast::Ref{std::move(text), at(line)}; }

inline ast::Primitive primitive(ir::Behavior behavior, int dimension,
                                std::vector<std::pair<double, double>> points, std::uint32_t line = 0) {
  ast::Primitive p;
  p.behavior = behavior;
  p.dimension = dimension;
  p.location = at(line);
  for (auto [lat, lon] : points) p.points.push_back(ast::Point{lat, lon, std::nullopt, at(line)});
  return p;
}
inline ast::Primitive visit_point(double lat = 35.7163, double lon = -120.7679) {
  return primitive(ir::Behavior::Travel, 0, {{lat, lon}});
}
inline ast::Primitive square(double size = 0.01) {
  return primitive(ir::Behavior::Travel, 2, {{0, 0}, {0, size}, {size, size}, {size, 0}});
}

inline ast::Mission mission_node(std::string id, ast::Primitive p = visit_point(), std::uint32_t line = 0) {
  ast::Mission m;
  m.mid = ref(std::move(id), line);
  m.primitive = std::move(p);
  m.location = at(line);
  return m;
}
inline ast::Element mission(std::string id, ast::Primitive p = visit_point(), std::uint32_t line = 0) {
  return ast::Element{mission_node(std::move(id), std::move(p), line)};
}
inline ast::Element composite(std::string id, std::vector<ast::Element> children, std::uint32_t line = 0) {
  ast::Mission m;
  m.mid = ref(std::move(id), line);
  m.children = std::move(children);
  m.location = at(line);
  return ast::Element{std::move(m)};
}
inline ast::Element transition(std::string id, std::uint32_t line = 0) {
  return ast::Element{ast::Transition{ref(std::move(id), line), at(line)}};
}
inline ast::InputArc iarc_node(std::string id, std::string m, std::string t,
                               ir::TaskStatus status = ir::TaskStatus::Done,
                               ir::Scope scope = ir::Scope::Task,
                               ir::RemoveAction action = ir::RemoveAction::One, std::uint32_t line = 0) {
  ast::InputArc a;
  a.id = ref(std::move(id), line);
  a.mission = ref(std::move(m), line);
  a.transition = ref(std::move(t), line);
  a.condition = ast::Condition{ast::StatusCondition{status, scope}, at(line)};
  a.action = action;
  a.location = at(line);
  return a;
}
inline ast::Element iarc(std::string id, std::string m, std::string t,
                         ir::TaskStatus status = ir::TaskStatus::Done, ir::Scope scope = ir::Scope::Task,
                         ir::RemoveAction action = ir::RemoveAction::One, std::uint32_t line = 0) {
  return ast::Element{iarc_node(std::move(id), std::move(m), std::move(t), status, scope, action, line)};
}
inline ast::InputArc timer_node(std::string id, std::string m, std::string t, double seconds,
                                ir::RemoveAction action = ir::RemoveAction::One, std::uint32_t line = 0) {
  ast::InputArc a = iarc_node(std::move(id), std::move(m), std::move(t), ir::TaskStatus::Done,
                              ir::Scope::Task, action, line);
  a.condition.test = ast::TimerCondition{seconds};
  return a;
}
inline ast::Element timer_arc(std::string id, std::string m, std::string t, double seconds,
                              ir::RemoveAction action = ir::RemoveAction::One, std::uint32_t line = 0) {
  return ast::Element{timer_node(std::move(id), std::move(m), std::move(t), seconds, action, line)};
}
inline ast::Element oarc(std::string id, std::string t, std::string m, std::uint32_t line = 0) {
  return ast::Element{ast::OutputArc{ref(std::move(id), line), ref(std::move(t), line), ref(std::move(m), line), at(line)}};
}
inline ast::Element token(std::string mid, std::string id, std::uint32_t line = 0) {
  return ast::Element{ast::Token{ref(std::move(mid), line), ref(std::move(id), line), at(line)}};
}
inline ast::Element task(std::string mid, std::string id, std::uint32_t line = 0) {
  return ast::Element{ast::Task{ref(std::move(mid), line), ref(std::move(id), line), at(line)}};
}
inline ast::MclDocument mcl(std::vector<ast::Element> elements) {
  ast::MclDocument d;
  d.elements = std::move(elements);
  return d;
}

inline ast::Command add(ast::Element e, std::optional<std::string> parent = std::nullopt, std::uint32_t line = 0) {
  ast::AddCommand c;
  if (parent) c.parent = ref(*parent, line);
  c.element = std::move(e);
  c.location = at(line);
  return ast::Command{std::move(c)};
}
inline ast::Command del(std::string id, std::optional<ir::ElementKind> kind = std::nullopt, std::uint32_t line = 0) {
  return ast::Command{ast::DeleteCommand{ref(std::move(id), line), kind, at(line)}};
}
inline ast::Command update(std::string id, std::variant<ast::Mission, ast::InputArc> r, std::uint32_t line = 0) {
  return ast::Command{ast::UpdateCommand{ref(std::move(id), line), std::move(r), at(line)}};
}
inline ast::RplProgram rpl(std::vector<ast::Command> commands) {
  ast::RplProgram p;
  p.commands = std::move(commands);
  p.location = at(1);
  return p;
}

// All diagnostics' messages joined by newlines (for EXPECT_THAT ... HasSubstr).
template <typename D>
std::string messages(const D& diagnostics) {
  std::string out;
  for (const auto& d : diagnostics.all()) out += d.message + "\n";
  return out;
}

}  // namespace csl::testing
