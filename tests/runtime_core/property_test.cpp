// Property tests: random controllers, random RPL programs, random runs.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <map>
#include <set>

#include "runtime/core/ccs.h"
#include "runtime/core/export.h"
#include "tests/runtime_core/helpers.h"

namespace csl::runtime::testing {
namespace {

constexpr int kIds = 8;  // ids are drawn from small pools so commands often collide

std::string mid(int i) { return "m" + std::to_string(i); }
std::string tid(int i) { return "t" + std::to_string(i); }
std::string aid(int i) { return "a" + std::to_string(i); }

ast::Primitive gen_primitive() {
  int kind = *rc::gen::inRange(0, 3);
  double lat = *rc::gen::inRange(-80, 80);
  if (kind == 0) return visit_point(lat, 10);
  if (kind == 1) return primitive(ir::Behavior::Track, 1, {{lat, 0}, {lat + 1, 1}});
  return square(0.5);
}

ast::Condition gen_condition() {
  if (*rc::gen::inRange(0, 4) == 0) return ast::Condition{ast::TimerCondition{double(*rc::gen::inRange(1, 4))}, {}};
  auto status = static_cast<TaskStatus>(*rc::gen::inRange(0, 4));
  auto scope = *rc::gen::arbitrary<bool>() ? Scope::Task : Scope::Mission;
  return ast::Condition{ast::StatusCondition{status, scope}, {}};
}

ast::InputArc gen_iarc(const std::string& id) {
  ast::InputArc a = iarc_node(id, mid(*rc::gen::inRange(0, kIds)), tid(*rc::gen::inRange(0, kIds)));
  a.condition = gen_condition();
  a.action = *rc::gen::arbitrary<bool>() ? RemoveAction::One : RemoveAction::All;
  return a;
}

// A valid controller: missions m0..m(n-1) (some inside composite c0), transitions, arcs, tokens.
ast::MclDocument gen_controller() {
  int missions = *rc::gen::inRange(1, kIds);
  int transitions = *rc::gen::inRange(1, kIds);
  std::vector<ast::Element> inner;
  std::vector<ast::Element> top;
  for (int i = 0; i < missions; ++i) (i % 3 == 2 ? inner : top).push_back(mission(mid(i), gen_primitive()));
  for (int i = 0; i < transitions; ++i) top.push_back(transition(tid(i)));
  int arcs = *rc::gen::inRange(0, 12);
  for (int i = 0; i < arcs; ++i) {
    std::string m = mid(*rc::gen::inRange(0, missions));
    std::string t = tid(*rc::gen::inRange(0, transitions));
    if (*rc::gen::arbitrary<bool>()) {
      ast::InputArc a = iarc_node(aid(i), m, t);
      a.condition = gen_condition();
      a.action = *rc::gen::arbitrary<bool>() ? RemoveAction::One : RemoveAction::All;
      inner.push_back(ast::Element{a});
    } else {
      top.push_back(oarc(aid(i), t, m));
    }
  }
  top.push_back(composite("c0", std::move(inner)));
  int tokens = *rc::gen::inRange(0, 10);
  for (int i = 0; i < tokens; ++i) {
    std::string m = mid(*rc::gen::inRange(0, missions));
    top.push_back(*rc::gen::arbitrary<bool>() ? token(m, "k" + std::to_string(i)) : task(m, "k" + std::to_string(i)));
  }
  return mcl(std::move(top));
}

// Any command, valid or not against the current state.
ast::Command gen_command() {
  int pick = *rc::gen::inRange(0, 11);
  std::string m = mid(*rc::gen::inRange(0, kIds + 2));
  switch (pick) {
    case 0: return add(mission(m, gen_primitive()), *rc::gen::arbitrary<bool>() ? std::optional<std::string>("c0") : std::nullopt);
    case 1: return add(transition(tid(*rc::gen::inRange(0, kIds + 2))));
    case 2: return add(ast::Element{gen_iarc(aid(*rc::gen::inRange(0, 20)))});
    case 3: return add(oarc(aid(*rc::gen::inRange(0, 20)), tid(*rc::gen::inRange(0, kIds)), m));
    case 4: return add(token(m, "k" + std::to_string(*rc::gen::inRange(0, 20))));
    case 5: return add(task(m, "k" + std::to_string(*rc::gen::inRange(0, 20))));
    case 6: return del(m);
    case 7: return del("k" + std::to_string(*rc::gen::inRange(0, 20)),
                       *rc::gen::arbitrary<bool>() ? ir::ElementKind::Token : ir::ElementKind::Task);
    case 8: return del(*rc::gen::arbitrary<bool>() ? tid(*rc::gen::inRange(0, kIds)) : aid(*rc::gen::inRange(0, 20)));
    case 9: return update(m, mission_node(m, gen_primitive()));
    default: {
      std::string a = aid(*rc::gen::inRange(0, 20));
      return update(a, gen_iarc(a));
    }
  }
}

// A command that fails in any state: a TOKEN in a mission that never exists.
ast::Command bad_command() { return add(token("no-such-mission", "k0")); }

void random_ccs(CslState& s, double now) {
  CcsReport r;
  for (std::size_t i = 0; i < s.task_count(); ++i) {
    if (*rc::gen::inRange(0, 3) != 0) continue;
    ir::TaskRecord rec;
    rec.id = s.task(TaskId(static_cast<std::int32_t>(i))).id;
    rec.status = static_cast<TaskStatus>(*rc::gen::inRange(0, 4));
    rec.agent_id = "uav" + std::to_string(*rc::gen::inRange(0, 3));
    r.task_updates.push_back(rec);
  }
  apply_ccs_report(s, r, now);
}

std::optional<CslState> load(const ast::MclDocument& doc) {
  Diagnostics d;
  auto s = CslState::load(doc, 0, d);
  RC_ASSERT(s.has_value());
  return s;
}

RC_GTEST_PROP(Property, FailedProgramLeavesStateIdentical, ()) {
  CslState s = std::move(*load(gen_controller()));
  for (int k = 1; k <= 3; ++k) {
    random_ccs(s, k);
    fire(s, k);
  }
  std::vector<ast::Command> commands = *rc::gen::container<std::vector<ast::Command>>(
      static_cast<std::size_t>(*rc::gen::inRange(0, 10)), rc::gen::exec(gen_command));
  std::size_t at = *rc::gen::inRange<std::size_t>(0, commands.size() + 1);
  commands.insert(commands.begin() + static_cast<std::ptrdiff_t>(at), bad_command());
  std::string before = debug_serialize(s);
  PatchResult r = apply_patch(s, rpl(std::move(commands)), 4);
  RC_ASSERT(!r.applied);
  RC_ASSERT(debug_serialize(s) == before);
}

RC_GTEST_PROP(Property, AnyRejectedProgramLeavesStateIdentical, ()) {
  CslState s = std::move(*load(gen_controller()));
  std::vector<ast::Command> commands = *rc::gen::container<std::vector<ast::Command>>(
      static_cast<std::size_t>(*rc::gen::inRange(1, 8)), rc::gen::exec(gen_command));
  std::string before = debug_serialize(s);
  PatchResult r = apply_patch(s, rpl(std::move(commands)), 1);
  if (!r.applied) RC_ASSERT(debug_serialize(s) == before);
}

void check_invariants(const CslState& s, std::map<std::int32_t, std::string>& ids,
                      std::map<std::int32_t, TaskStatus>& terminal) {
  std::size_t tokened = 0;
  std::set<std::string> unique;
  for (std::size_t i = 0; i < s.task_count(); ++i) {
    TaskId id(static_cast<std::int32_t>(i));
    const TaskEntry& t = s.task(id);
    RC_ASSERT(s.find_task(t.id) == id);  // ids unique in the task space
    RC_ASSERT(unique.insert(t.id).second);
    auto [pos, fresh] = ids.emplace(id.index, t.id);
    RC_ASSERT(pos->second == t.id);  // a task keeps its id
    if (fresh) {
      for (const auto& [other, name] : ids) RC_ASSERT(other == id.index || name != t.id);  // never reused
    }
    if (t.token) {
      ++tokened;
      const ir::MissionNode& m = s.net().mission(t.mission);
      RC_ASSERT(m.alive);
      RC_ASSERT(m.is_primitive());
      RC_ASSERT(s.tokens(t.mission).by_status[static_cast<std::size_t>(t.status)].count(id.index) == 1u);
    }
    if (auto it = terminal.find(id.index); it != terminal.end()) RC_ASSERT(it->second == t.status);
    if (ir::is_terminal(t.status)) terminal.emplace(id.index, t.status);
  }
  RC_ASSERT(tokened == s.token_count());
  for (ir::ElementKind k : {ir::ElementKind::Mission, ir::ElementKind::Transition, ir::ElementKind::InputArc,
                            ir::ElementKind::OutputArc}) {
    for (const std::string& id : s.net().ids_of(k)) RC_ASSERT(s.net().find(id)->kind == k);
  }
  for (std::size_t i = 0; i < s.net().input_arc_count(); ++i) {
    const ir::InputArcNode& a = s.net().input_arc(ir::InputArcId(static_cast<std::int32_t>(i)));
    if (!a.alive) continue;
    RC_ASSERT(s.net().mission(a.mission).alive);
    RC_ASSERT(s.net().transition(a.transition).alive);
  }
}

RC_GTEST_PROP(Property, RandomRunsKeepTheInvariants, ()) {
  CslState s = std::move(*load(gen_controller()));
  std::map<std::int32_t, std::string> ids;
  std::map<std::int32_t, TaskStatus> terminal;
  check_invariants(s, ids, terminal);
  int cycles = *rc::gen::inRange(1, 30);
  for (int k = 1; k <= cycles; ++k) {
    double now = k * 0.25 * 4;
    if (*rc::gen::inRange(0, 3) == 0) {
      std::vector<ast::Command> commands = *rc::gen::container<std::vector<ast::Command>>(
          static_cast<std::size_t>(*rc::gen::inRange(1, 4)), rc::gen::exec(gen_command));
      apply_patch(s, rpl(std::move(commands)), now);
    }
    fire(s, now, *rc::gen::inRange(1, 3));
    random_ccs(s, now);
    check_invariants(s, ids, terminal);
  }
}

}  // namespace
}  // namespace csl::runtime::testing
