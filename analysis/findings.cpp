// Turning one component's analysis into findings (docs/ANALYSIS.md, "Warnings").
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <set>
#include <utility>

#include "analysis/codes.h"
#include "analysis/component_analysis.h"
#include "analysis/witness.h"

namespace csl::analysis {
namespace {

class Emitter {
 public:
  Emitter(const ir::Net& net, const Component& comp, const ComponentAnalysis& an,
          const AnalysisOptions& options, std::vector<Finding>& out)
      : net_(net), comp_(comp), an_(an), options_(options), out_(out),
        s_(an.complete ? &*an.complete : nullptr) {}

  void run() {
    timers();
    signals();
    cancelled_conditions();
    dead_transitions();
    never_token();
    conditions();
    removes_nothing();
    deadlock();
    unbounded();
    conflicts();
    approximate();
  }

 private:
  const ir::MissionNode& mission(int m) const { return net_.mission(comp_.missions[static_cast<std::size_t>(m)].id); }
  const ir::TransitionNode& transition(int t) const {
    return net_.transition(comp_.transitions[static_cast<std::size_t>(t)].id);
  }
  const ir::InputArcNode& arc(int a) const { return net_.input_arc(comp_.arcs[static_cast<std::size_t>(a)].id); }
  const ModelArc& model_arc(int a) const { return comp_.arcs[static_cast<std::size_t>(a)]; }
  int arc_count() const { return static_cast<int>(comp_.arcs.size()); }

  bool fired(int t) const { return s_ ? s_->fired[static_cast<std::size_t>(t)] != 0 : an_.plain.may_fire[static_cast<std::size_t>(t)] != 0; }
  bool token(int m) const { return s_ ? s_->token[static_cast<std::size_t>(m)] != 0 : an_.plain.may_token(m); }
  bool held(int a) const { return s_ ? s_->arc_held[static_cast<std::size_t>(a)] != 0 : an_.plain.arc_may_hold[static_cast<std::size_t>(a)] != 0; }

  std::string condition(int a) const {
    const ModelArc& ma = model_arc(a);
    if (ma.signal) {
      return fmt::format("signal=\"{}\"", std::get<ast::SignalCondition>(arc(a).condition.test).name.text);
    }
    if (ma.timer) return fmt::format("timer=\"{}\"", ma.timer_seconds);
    return fmt::format("onStatus=\"{}\" scope=\"{}\"", ir::to_string(ma.status), ir::to_string(ma.scope));
  }
  std::string precision_note() const {
    switch (an_.precision) {
      case Precision::Exact: return fmt::format("exact: explicit search of {} states", an_.states);
      case Precision::Bounded:
        return fmt::format("sound: bounded search (counts above {} merged) of {} states", options_.bound, an_.states);
      case Precision::Structural: return "sound: structural over-approximation (state budget exceeded)";
    }
    return {};
  }
  Finding& add(std::string_view code, Severity severity, Location location, std::string element,
               std::string message) {
    Finding f;
    f.code = std::string(code);
    f.severity = severity;
    f.location = location;
    f.element = std::move(element);
    f.message = std::move(message);
    out_.push_back(std::move(f));
    return out_.back();
  }
  void note(Finding& f, Location location, std::string text) { f.notes.push_back({location, std::move(text)}); }

  void timers() {
    for (int a = 0; a < arc_count(); ++a) {
      const ModelArc& ma = model_arc(a);
      if (!ma.timer || ma.signal || ma.timer_seconds >= options_.period) continue;
      add(codes::kTimerBelowPeriod, Severity::Warning, arc(a).condition.location, arc(a).id,
          fmt::format("timer of {} s on arc {} is shorter than the Publisher period ({} s): conditions are "
                      "evaluated once per cycle, so it acts as a timer of at least one period",
                      ma.timer_seconds, arc(a).id, options_.period));
    }
  }

  // A transition with a signal arc waits for the environment: said once per transition.
  void signals() {
    for (std::size_t t = 0; t < comp_.transitions.size(); ++t) {
      std::vector<std::string> names;
      for (int a : comp_.transitions[t].input_arcs) {
        if (model_arc(a).signal) names.push_back(std::get<ast::SignalCondition>(arc(a).condition.test).name.text);
      }
      if (names.empty()) continue;
      const ir::TransitionNode& node = transition(static_cast<int>(t));
      add(codes::kSignalEnabled, Severity::Note, node.location, node.id,
          fmt::format("transition {} can fire only when signal{} {} {} set from outside the controller (a "
                      "signals folder, the server, the fleet): the analysis assumes a signal may be set at any "
                      "moment",
                      node.id, names.size() == 1 ? "" : "s", fmt::format("'{}'", fmt::join(names, "', '")),
                      names.size() == 1 ? "is" : "are"));
    }
  }

  void cancelled_conditions() {
    for (int a = 0; a < arc_count(); ++a) {
      const ModelArc& ma = model_arc(a);
      if (ma.timer || ma.status != ir::TaskStatus::Cancelled) continue;
      add(codes::kCancelledNeedsRpl, Severity::Note, arc(a).condition.location, arc(a).id,
          fmt::format("condition onStatus=\"cancelled\" on arc {} can only hold after an RPL command cancels a "
                      "tokened task of mission {} (DELETE_ACTION of a TASK): the controller never cancels",
                      arc(a).id, mission(ma.mission).id));
    }
  }

  // Severity of a "can never" claim: a note when only an RPL cancellation could change it.
  Severity never_severity(bool plain_may, bool cancel_may) const {
    return (!plain_may && cancel_may) ? Severity::Note : Severity::Warning;
  }

  void dead_transitions() {
    for (int t = 0; t < static_cast<int>(comp_.transitions.size()); ++t) {
      if (fired(t)) continue;
      const ir::TransitionNode& node = transition(t);
      const auto ti = static_cast<std::size_t>(t);
      if (comp_.transitions[ti].input_arcs.empty()) {
        add(codes::kDeadTransition, Severity::Warning, node.location, node.id,
            fmt::format("transition {} can never fire: it has no input arcs", node.id));
        continue;
      }
      Severity sev = never_severity(an_.plain.may_fire[ti] != 0, an_.with_cancel.may_fire[ti] != 0);
      Finding& f = add(codes::kDeadTransition, sev, node.location, node.id,
                       sev == Severity::Note
                           ? fmt::format("transition {} can fire only after an RPL command cancels a task", node.id)
                           : fmt::format("transition {} can never fire", node.id));
      for (int a : comp_.transitions[ti].input_arcs) {
        const int m = model_arc(a).mission;
        if (!token(m) && !model_arc(a).timer) {
          note(f, arc(a).location, fmt::format("arc {}: mission {} never holds a token", arc(a).id, mission(m).id));
        } else if (!held(a)) {
          note(f, arc(a).condition.location, fmt::format("arc {}: condition {} never holds", arc(a).id, condition(a)));
        }
      }
      note(f, node.location, precision_note());
    }
  }

  void never_token() {
    for (int m = 0; m < static_cast<int>(comp_.missions.size()); ++m) {
      if (token(m)) continue;
      const ir::MissionNode& node = mission(m);
      const ModelMission& mm = comp_.missions[static_cast<std::size_t>(m)];
      Severity sev = never_severity(an_.plain.may_token(m), an_.with_cancel.may_token(m));
      std::string why = mm.output_from.empty() ? "it has no token and no output arc (only RPL can give it one)"
                                               : "no transition that gives it one can fire";
      Finding& f = add(codes::kNeverToken, sev, node.location, node.id,
                       fmt::format("mission {} can never hold a token: {}", node.id, why));
      if (!mm.output_from.empty()) note(f, node.location, precision_note());
    }
  }

  void conditions() {
    for (int a = 0; a < arc_count(); ++a) {
      const ModelArc& ma = model_arc(a);
      if (ma.timer || ma.status == ir::TaskStatus::Cancelled || !token(ma.mission) || held(a)) continue;
      const bool track_done = ma.status == ir::TaskStatus::Done && comp_.missions[static_cast<std::size_t>(ma.mission)].track;
      Finding& f = add(codes::kConditionNeverHolds, Severity::Warning, arc(a).condition.location, arc(a).id,
                       fmt::format("condition {} on arc {} can never hold", condition(a), arc(a).id));
      if (track_done) {
        note(f, mission(ma.mission).location,
             fmt::format("mission {} is a TRACK: its tasks never become done (only RPL ends them)", mission(ma.mission).id));
      } else if (ma.scope == ir::Scope::Mission) {
        note(f, arc(a).condition.location,
             fmt::format("it needs every tokened task of mission {} to be {} at once", mission(ma.mission).id,
                         ir::to_string(ma.status)));
      } else {
        note(f, arc(a).condition.location,
             fmt::format("no reachable state has a tokened task of mission {} that is {}", mission(ma.mission).id,
                         ir::to_string(ma.status)));
      }
      note(f, arc(a).location, precision_note());
    }
  }

  void removes_nothing() {
    for (int a = 0; a < arc_count(); ++a) {
      const ModelArc& ma = model_arc(a);
      const bool t_fires = fired(ma.transition);
      const bool removes = s_ ? s_->arc_removed[static_cast<std::size_t>(a)] != 0 : an_.plain.may_token(ma.mission);
      if (!t_fires || removes) continue;
      add(codes::kRemovesNothing, Severity::Warning, arc(a).location, arc(a).id,
          fmt::format("the remove=\"{}\" action of arc {} never removes a token: whenever {} fires, mission {} "
                      "holds none",
                      ir::to_string(ma.action), arc(a).id, transition(ma.transition).id, mission(ma.mission).id));
    }
  }

  void deadlock() {
    const Witness* w = an_.exact_deadlock ? &*an_.exact_deadlock : nullptr;
    const bool approx = w == nullptr;
    if (w == nullptr && s_ != nullptr && an_.precision == Precision::Bounded && s_->deadlock) w = &*s_->deadlock;
    if (w == nullptr || w->missions.empty()) return;
    const ir::MissionNode& first = mission(w->missions.front());
    std::string names;
    for (int m : w->missions) names += (names.empty() ? "" : ", ") + mission(m).id;
    // Stuck tokens that a transition waits for through an onStatus="cancelled" condition
    // may be freed by an RPL cancellation: a note, not a warning.
    bool rpl_can_free = false;
    for (int m : w->missions) {
      for (int a : comp_.missions[static_cast<std::size_t>(m)].input_arcs) {
        rpl_can_free = rpl_can_free || (!model_arc(a).timer && model_arc(a).status == ir::TaskStatus::Cancelled);
      }
    }
    Finding& f = add(codes::kDeadlock, rpl_can_free ? Severity::Note : Severity::Warning, first.location, first.id,
                     fmt::format("deadlock: tokens can get stuck in mission {}: a reachable state leaves tokens "
                                 "that no transition can ever take, and no environment move changes that{}",
                                 first.id, rpl_can_free ? " (unless an RPL command cancels a task)" : ""));
    f.approximate = approx;
    note(f, first.location, "reached by: " + describe(net_, comp_, w->path));
    note(f, first.location, "stuck tokens in: " + names);
    if (approx) note(f, first.location, "found in the bounded over-approximation: it may be spurious");
  }

  void unbounded() {
    if (!an_.unbounded || an_.unbounded->missions.empty()) return;
    const Witness& w = *an_.unbounded;
    const ir::MissionNode& first = mission(w.missions.front());
    Finding& f = add(codes::kUnbounded, Severity::Warning, first.location, first.id,
                     fmt::format("the tokens of mission {} can grow without bound", first.id));
    note(f, first.location, "reached by: " + describe(net_, comp_, w.path));
    note(f, first.location, "then repeat forever: " + describe(net_, comp_, w.cycle));
  }

  // One finding per pair of transitions, naming the missions they share (the first few
  // of them: a dense controller shares dozens).
  void conflict(const Conflict& c, bool approx) {
    const ir::TransitionNode& a = transition(c.first);
    const ir::TransitionNode& b = transition(c.second);
    constexpr std::size_t kNamed = 5;
    std::vector<std::string> names;
    for (std::size_t i = 0; i < c.missions.size() && i < kNamed; ++i) names.push_back(mission(c.missions[i]).id);
    std::string missions = c.missions.size() == 1 ? "mission " + names.front()
                                                  : fmt::format("missions {}", fmt::join(names, ", "));
    if (c.missions.size() > kNamed) missions += fmt::format(" and {} more", c.missions.size() - kNamed);
    Finding& f = add(codes::kConflict, Severity::Warning, b.location, b.id,
                     fmt::format("transitions {} and {} compete for the tokens of {}: both can be enabled at "
                                 "once, and the one that fires first may disable the other",
                                 a.id, b.id, missions));
    f.approximate = approx;
    note(f, a.location, fmt::format("{} is declared here", a.id));
    if (approx) note(f, b.location, "found in an over-approximation: it may be spurious");
  }

  void conflicts() {
    std::set<std::pair<int, int>> known;
    for (const Conflict& c : an_.exact_conflicts) {
      conflict(c, false);
      known.emplace(c.first, c.second);
    }
    if (an_.precision == Precision::Bounded) {
      for (const Conflict& c : s_->conflicts) {
        if (!known.count({c.first, c.second})) conflict(c, true);
      }
    } else if (an_.precision == Precision::Structural) {
      // A pair conflicts on the missions whose arcs into each can hold, when both may fire.
      for (Conflict c : sharing_pairs(comp_)) {
        if (known.count({c.first, c.second}) || !fired(c.first) || !fired(c.second)) continue;
        std::erase_if(c.missions, [&](int m) { return !arc_may_hold(m, c.first) || !arc_may_hold(m, c.second); });
        if (!c.missions.empty()) conflict(c, true);
      }
    }
  }

  // Some input arc from mission m into transition t can hold.
  bool arc_may_hold(int m, int t) const {
    for (int a : comp_.missions[static_cast<std::size_t>(m)].input_arcs) {
      if (model_arc(a).transition == t && held(a)) return true;
    }
    return false;
  }

  void approximate() {
    if (an_.precision == Precision::Exact) return;
    Location where = comp_.missions.empty() ? transition(0).location : mission(0).location;
    std::string name = comp_.missions.empty() ? transition(0).id : mission(0).id;
    std::string reason = an_.unbounded ? "its tokens grow without bound" : "its reachable states exceed the budget";
    Finding& f = add(codes::kApproximate, Severity::Note, where, name,
                     fmt::format("the part of the controller around mission {} (missions: {}, transitions: {}) "
                                 "was analysed approximately: {}",
                                 name, comp_.missions.size(), comp_.transitions.size(), reason));
    note(f, where, precision_note());
    note(f, where, an_.precision == Precision::Bounded
                       ? "\"can never\" findings hold; deadlocks and conflicts found may be spurious"
                       : "\"can never\" findings hold; deadlocks were not searched for");
  }

  const ir::Net& net_;
  const Component& comp_;
  const ComponentAnalysis& an_;
  const AnalysisOptions& options_;
  std::vector<Finding>& out_;
  const SearchResult* s_;
};

}  // namespace

void add_findings(const ir::Net& net, const Component& component, const ComponentAnalysis& analysis,
                  const AnalysisOptions& options, std::vector<Finding>& out) {
  Emitter(net, component, analysis, options, out).run();
}

}  // namespace csl::analysis
