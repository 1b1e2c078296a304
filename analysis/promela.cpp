#include "analysis/promela.h"

#include <fmt/format.h>

#include <bit>
#include <regex>
#include <sstream>

#include "analysis/semantics.h"

namespace csl::analysis {
namespace {

constexpr std::string_view kArray[kStatusCount] = {"todo", "asg", "dn", "cn"};

// Promela comments must not contain "*/".
std::string safe(std::string_view s) {
  std::string out(s);
  for (std::size_t p; (p = out.find("*/")) != std::string::npos;) out.replace(p, 2, "* /");
  return out;
}

class Writer {
 public:
  Writer(const ir::Net& net, const PromelaOptions& options) : net_(net), options_(options) {}

  void component(const Component& comp) {
    const Semantics sem(comp, true, options_.bound);
    const int base = mission_count_;
    const int tbase = timer_count_;
    auto v = [&](int status, int m) { return fmt::format("{}[{}]", kArray[status], base + m); };
    auto open = [&](int m) { return fmt::format("({} + {})", v(0, m), v(1, m)); };
    std::vector<std::uint32_t> init = sem.initial();
    for (std::size_t m = 0; m < comp.missions.size(); ++m) {
      decls_ << fmt::format("/* mission {} = {} ({}) */\n", base + static_cast<int>(m),
                            safe(net_.mission(comp.missions[m].id).id), comp.missions[m].track ? "TRACK" : "TRAVEL");
      for (int s = 0; s < kStatusCount; ++s) {
        if (init[m * kStatusCount + static_cast<std::size_t>(s)] != 0) {
          init_ << fmt::format("  {} = {};\n", v(s, static_cast<int>(m)), init[m * kStatusCount + static_cast<std::size_t>(s)]);
        }
      }
      const int mi = static_cast<int>(m);
      if (!sem.merge_open()) {
        moves_ << fmt::format("  :: atomic {{ {0} > 0 -> dec({0}); inc({1}) }}\n", v(0, mi), v(1, mi));
        moves_ << fmt::format("  :: atomic {{ {1} > 0 -> dec({1}); inc({0}) }}\n", v(0, mi), v(1, mi));
      }
      if (!comp.missions[m].track) {
        const int from = sem.merge_open() ? 0 : 1;
        moves_ << fmt::format("  :: atomic {{ {0} > 0 -> dec({0}); inc({1}) }}\n", v(from, mi), v(2, mi));
      }
    }
    auto tm = [&](const ModelArc& a) { return fmt::format("tm[{}]", tbase + a.timer_slot); };
    for (const ModelArc& a : comp.arcs) {
      if (a.timer) moves_ << fmt::format("  :: atomic {{ {0} == 0 -> {0} = 1 }}\n", tm(a));
    }
    auto holds = [&](const ModelArc& a) {
      if (a.timer) return fmt::format("{} == 1", tm(a));
      const int s = status_index(a.status);
      std::string e = fmt::format("{} > 0", v(s, a.mission));
      if (a.scope == ir::Scope::Mission) {
        for (int o = 0; o < kStatusCount; ++o) {
          if (o != s) e += fmt::format(" && {} == 0", v(o, a.mission));
        }
      }
      return e;
    };
    std::vector<std::string> can;
    for (const ModelTransition& t : comp.transitions) {
      const std::size_t k = transitions_.size();
      transitions_.push_back(net_.transition(t.id).id);
      decls_ << fmt::format("/* transition {} = {} */\n", k, safe(net_.transition(t.id).id));
      if (t.input_arcs.empty()) {  // never enabled: spin reports the statement unreached
        moves_ << fmt::format("  :: atomic {{ (0) -> t_fired = {} }}\n", k);
        continue;
      }
      std::string guard;
      for (int a : t.input_arcs) guard += (guard.empty() ? "" : " && ") + ("(" + holds(comp.arcs[static_cast<std::size_t>(a)]) + ")");
      std::string body;
      for (int ai : t.input_arcs) {
        const ModelArc& a = comp.arcs[static_cast<std::size_t>(ai)];
        const int m = a.mission;
        if (a.action == ir::RemoveAction::All) {
          body += fmt::format(" {} = 0; {} = 0; {} = 0; {} = 0;", v(0, m), v(1, m), v(2, m), v(3, m));
          continue;
        }
        std::string any = fmt::format(" if :: {0} > 0 -> dec({0}) :: {1} > 0 -> dec({1}) :: {2} > 0 -> dec({2}) "
                                      ":: {3} > 0 -> dec({3}) :: else -> skip fi;",
                                      v(0, m), v(1, m), v(2, m), v(3, m));
        if (a.timer) {
          body += any;
        } else {
          const int s = status_index(a.status);
          body += fmt::format(" if :: {0} > 0 -> dec({0}) :: else ->{1} fi;", v(s, m), any);
        }
      }
      for (int ai : t.input_arcs) {
        const ModelArc& a = comp.arcs[static_cast<std::size_t>(ai)];
        if (a.timer) body += fmt::format(" {} = 0;", tm(a));
      }
      for (int m : t.output_missions) body += fmt::format(" inc({});", v(0, m));
      moves_ << fmt::format("  :: atomic {{ ({}) ->{} t_fired = {} }}\n", guard, body, k);
      can.push_back(can_enable(comp, t, v, open));
    }
    std::string waiting;
    for (std::size_t m = 0; m < comp.missions.size(); ++m) {
      if (comp.missions[m].input_arcs.empty()) continue;
      const int mi = static_cast<int>(m);
      waiting += (waiting.empty() ? "" : " || ") +
                 fmt::format("{} + {} + {} + {} > 0", v(0, mi), v(1, mi), v(2, mi), v(3, mi));
    }
    if (!waiting.empty()) {
      std::string stuck = "(" + waiting + ")";
      for (const std::string& c : can) stuck += " && !(" + c + ")";
      stuck_.push_back(stuck);
    }
    mission_count_ += static_cast<int>(comp.missions.size());
    timer_count_ += comp.timer_count;
  }

  std::string finish() const {
    std::ostringstream out;
    out << "/* Generated by cslc to-promela: the bounded abstract model of a CSL controller\n"
        << "   (docs/ANALYSIS.md). Per mission, tokened tasks by status (todo, asg = assigned,\n"
        << "   dn = done, cn = cancelled); each count 0.." << options_.bound << " exact, OMEGA = "
        << options_.bound + 1 << " means more.\n"
        << "   Run: spin -o3 -a m.pml && gcc -DSAFETY -o pan pan.c && ./pan -m200000 -c0\n"
        << "   A dead transition K shows as the unreached statement \"t_fired = K\"; a reachable\n"
        << "   deadlock as an invalid end state. */\n\n"
        << decls_.str() << '\n'
        << fmt::format("#define BOUND {}\n#define OMEGA {}\n", options_.bound, options_.bound + 1)
        << fmt::format("byte todo[{0}]; byte asg[{0}]; byte dn[{0}]; byte cn[{0}];\n", std::max(mission_count_, 1))
        << fmt::format("bit tm[{}];\n", std::max(timer_count_, 1)) << "byte t_fired;\n\n"
        << "inline inc(x) { if :: x < OMEGA -> x = x + 1 :: else -> skip fi }\n"
        << "inline dec(x) { if :: x == OMEGA -> if :: skip :: x = BOUND fi :: else -> x = x - 1 fi }\n\n"
        << "#define STUCK (" << (stuck_.empty() ? std::string("0") : "") ;
    for (std::size_t i = 0; i < stuck_.size(); ++i) out << (i > 0 ? " || " : "") << "(" << stuck_[i] << ")";
    out << ")\n\nactive proctype controller() {\n  atomic {\n    skip;\n" << init_.str() << "  }\n"
        << "end_run:\n  do\n" << moves_.str() << "  :: STUCK -> break\n  od;\n"
        << "stuck:\n  t_fired = 255;\n  false\n}\n";
    return out.str();
  }

  [[nodiscard]] const std::vector<std::string>& transitions() const { return transitions_; }

 private:
  template <typename V, typename O>
  std::string can_enable(const Component& comp, const ModelTransition& t, V v, O open) const {
    std::string all = "1";
    for (std::size_t i = 0; i < t.input_arcs.size(); ++i) {
      const ModelArc& arc = comp.arcs[static_cast<std::size_t>(t.input_arcs[i])];
      if (arc.timer) continue;
      bool first = true;
      unsigned req_task = 0;
      unsigned req_mission = 0;
      for (std::size_t j = 0; j < t.input_arcs.size(); ++j) {
        const ModelArc& o = comp.arcs[static_cast<std::size_t>(t.input_arcs[j])];
        if (o.timer || o.mission != arc.mission) continue;
        if (j < i) first = false;
        (o.scope == ir::Scope::Task ? req_task : req_mission) |= 1U << static_cast<unsigned>(status_index(o.status));
      }
      if (!first) continue;
      const int m = arc.mission;
      const bool track = comp.missions[static_cast<std::size_t>(m)].track;
      std::string e;
      if (req_mission != 0) {
        if (std::popcount(req_mission) > 1 || (req_task & ~req_mission) != 0) {
          e = "0";
        } else if (req_mission == 8U) {
          e = fmt::format("{} == 0 && {} == 0 && {} > 0", open(m), v(2, m), v(3, m));
        } else if (req_mission == 4U) {
          e = track ? fmt::format("{} == 0 && {} == 0 && {} > 0", v(3, m), open(m), v(2, m))
                    : fmt::format("{} == 0 && {} + {} > 0", v(3, m), open(m), v(2, m));
        } else {
          e = fmt::format("{} == 0 && {} == 0 && {} > 0", v(2, m), v(3, m), open(m));
        }
      } else {
        e = "1";
        if ((req_task & 8U) != 0) e += fmt::format(" && {} > 0", v(3, m));
        unsigned need = ((req_task & 1U) != 0 ? 1U : 0U) + ((req_task & 2U) != 0 ? 1U : 0U);
        if ((req_task & 4U) != 0) {
          e += track ? fmt::format(" && {} > 0 && {} >= {}", v(2, m), open(m), need)
                     : fmt::format(" && (({} > 0 && {} >= {}) || {} >= {})", v(2, m), open(m), need, open(m), need + 1);
        } else {
          e += fmt::format(" && {} >= {}", open(m), need);
        }
      }
      all += " && (" + e + ")";
    }
    return all;
  }

  const ir::Net& net_;
  const PromelaOptions& options_;
  std::ostringstream decls_, init_, moves_;
  std::vector<std::string> stuck_;
  std::vector<std::string> transitions_;
  int mission_count_ = 0;
  int timer_count_ = 0;
};

}  // namespace

PromelaModel to_promela(const ir::Net& net, const Marking& marking, const PromelaOptions& options) {
  Writer writer(net, options);
  for (const Component& comp : build_components(net, marking)) writer.component(comp);
  return {writer.finish(), writer.transitions()};
}

PanVerdict parse_pan_output(const std::string& output) {
  PanVerdict verdict;
  verdict.complete = output.find("max search depth too small") == std::string::npos &&
                     output.find("Search not completed") == std::string::npos &&
                     output.find("State-vector") != std::string::npos;
  std::smatch match;
  static const std::regex errors(R"(errors: (\d+))");
  if (std::regex_search(output, match, errors)) verdict.errors = std::stoul(match[1].str());
  static const std::regex unreached(R"re("t_fired = (\d+)")re");
  for (auto it = std::sregex_iterator(output.begin(), output.end(), unreached); it != std::sregex_iterator(); ++it) {
    std::size_t k = std::stoul((*it)[1].str());
    if (k != 255) verdict.unreached_transitions.push_back(k);
  }
  return verdict;
}

}  // namespace csl::analysis
