// Analysis time on generated controllers of 100, 1,000 and 10,000 elements (missions,
// transitions and arcs), and the pre-patch check of a 10-command patch on a
// 10,000-mission controller, alone and as the engine runs it (applied once to a copy,
// reviewed, swapped in). Targets: 1,000 elements < 1 s; the patch check < 50 ms.
#include <benchmark/benchmark.h>

#include <string>

#include "analysis/analyze.h"
#include "analysis/prepatch.h"
#include "analysis/prepatch_reviewer.h"
#include "runtime/core/patch.h"
#include "runtime/core/csl_state.h"

namespace csl::analysis {
namespace {

ast::Ref ref(std::string s) { return ast::Ref{std::move(s), {}}; }

ast::Element mission(const std::string& id, bool track = false) {
  ast::Mission m;
  m.mid = ref(id);
  ast::Primitive p;
  p.behavior = track ? ir::Behavior::Track : ir::Behavior::Travel;
  p.points.push_back(ast::Point{35.7, -120.7, std::nullopt, {}});
  m.primitive = p;
  return ast::Element{std::move(m)};
}

ast::InputArc iarc(const std::string& id, const std::string& m, const std::string& t, ir::TaskStatus status,
                   ir::Scope scope = ir::Scope::Task, ir::RemoveAction action = ir::RemoveAction::One) {
  ast::InputArc a;
  a.id = ref(id);
  a.mission = ref(m);
  a.transition = ref(t);
  a.condition.test = ast::StatusCondition{status, scope};
  a.action = action;
  return a;
}

ast::Element oarc(const std::string& id, const std::string& t, const std::string& m) {
  return ast::Element{ast::OutputArc{ref(id), ref(t), ref(m), {}}};
}

// Units of 13 elements: a sequence a -> T1 -> b, c (fork), then b and c joined by T2 into
// d (scope=mission, remove all), a TRACK patrol p stopped by nothing, and a token in a.
ast::MclDocument controller(int elements) {
  ast::MclDocument doc;
  for (int u = 0; u * 13 < elements; ++u) {
    const std::string s = std::to_string(u);
    auto add = [&](ast::Element e) { doc.elements.push_back(std::move(e)); };
    add(ast::Element{ast::Transition{ref("T1_" + s), {}}});
    add(ast::Element{ast::Transition{ref("T2_" + s), {}}});
    add(ast::Element{iarc("i1_" + s, "a" + s, "T1_" + s, ir::TaskStatus::Done)});
    add(ast::Element{iarc("i2_" + s, "b" + s, "T2_" + s, ir::TaskStatus::Done, ir::Scope::Mission, ir::RemoveAction::All)});
    add(ast::Element{iarc("i3_" + s, "c" + s, "T2_" + s, ir::TaskStatus::Done)});
    add(oarc("o1_" + s, "T1_" + s, "b" + s));
    add(oarc("o2_" + s, "T1_" + s, "c" + s));
    add(oarc("o3_" + s, "T2_" + s, "d" + s));
    for (const char* m : {"a", "b", "c", "d"}) add(mission(m + s));
    add(mission("p" + s, true));
    add(ast::Element{ast::Token{ref("a" + s), ref("k" + s), {}}});
    add(ast::Element{ast::Token{ref("p" + s), ref("q" + s), {}}});
  }
  return doc;
}

runtime::CslState load(int elements) {
  Diagnostics diagnostics;
  return std::move(*runtime::CslState::load(controller(elements), 0, diagnostics));
}

void BM_Analyze(benchmark::State& bench) {
  const runtime::CslState state = load(static_cast<int>(bench.range(0)));
  std::size_t findings = 0;
  for (auto _ : bench) {
    AnalysisResult r = analyze(state, AnalysisOptions{});
    findings = r.findings.size();
    benchmark::DoNotOptimize(r);
  }
  bench.counters["findings"] = static_cast<double>(findings);
}
BENCHMARK(BM_Analyze)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

// One big component: a ring of n missions passing one token around (m_i done -> t_i -> m_i+1).
void BM_AnalyzeRing(benchmark::State& bench) {
  ast::MclDocument doc;
  const int n = static_cast<int>(bench.range(0)) / 4;
  for (int i = 0; i < n; ++i) {
    const std::string s = std::to_string(i);
    const std::string next = std::to_string((i + 1) % n);
    doc.elements.push_back(ast::Element{ast::Transition{ref("t" + s), {}}});
    doc.elements.push_back(ast::Element{iarc("i" + s, "m" + s, "t" + s, ir::TaskStatus::Done)});
    doc.elements.push_back(oarc("o" + s, "t" + s, "m" + next));
    doc.elements.push_back(mission("m" + s));
  }
  doc.elements.push_back(ast::Element{ast::Token{ref("m0"), ref("k"), {}}});
  Diagnostics diagnostics;
  const runtime::CslState state = std::move(*runtime::CslState::load(doc, 0, diagnostics));
  for (auto _ : bench) benchmark::DoNotOptimize(analyze(state, AnalysisOptions{}));
}
BENCHMARK(BM_AnalyzeRing)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

ast::RplProgram ten_commands() {
  ast::RplProgram p;
  auto add = [&](ast::Element e) { p.commands.push_back(ast::Command{ast::AddCommand{std::nullopt, std::move(e), {}}}); };
  add(mission("new"));
  add(ast::Element{ast::Transition{ref("Tnew"), {}}});
  add(ast::Element{iarc("inew", "d3", "Tnew", ir::TaskStatus::Done)});
  add(oarc("onew", "Tnew", "new"));
  add(ast::Element{ast::Token{ref("new"), ref("knew"), {}}});
  p.commands.push_back(ast::Command{ast::UpdateCommand{ref("i1_5"), iarc("i1_5", "a5", "T1_5", ir::TaskStatus::Assigned), {}}});
  p.commands.push_back(ast::Command{ast::DeleteCommand{ref("q7"), ir::ElementKind::Task, {}}});
  p.commands.push_back(ast::Command{ast::DeleteCommand{ref("b9"), ir::ElementKind::Mission, {}}});
  p.commands.push_back(ast::Command{ast::DeleteCommand{ref("k11"), ir::ElementKind::Token, {}}});
  add(ast::Element{ast::Token{ref("a11"), ref("k11b"), {}}});
  return p;
}

void BM_CheckPatch(benchmark::State& bench) {
  // 10,000 missions: 5 per unit.
  const runtime::CslState state = load(10000 / 5 * 13);
  const ast::RplProgram patch = ten_commands();
  bool applies = false;
  for (auto _ : bench) {
    PrePatchReport r = check_patch(state, patch, PrePatchOptions{});
    applies = r.applies;
    benchmark::DoNotOptimize(r);
  }
  bench.counters["applies"] = applies ? 1 : 0;
  bench.counters["missions"] = static_cast<double>(state.net().mission_count());
}
BENCHMARK(BM_CheckPatch)->Unit(benchmark::kMillisecond);

// The engine's step (1) for the same patch with the pre-patch check as its reviewer
// (runtime/engine/patch_intake.cpp, without the parse): the patch applied once, to a copy,
// reviewed, and the copy swapped in. Costs what BM_CheckPatch costs: no second application.
void BM_ReviewedPatch(benchmark::State& bench) {
  const runtime::CslState state = load(10000 / 5 * 13);
  const ast::RplProgram patch = ten_commands();
  PrePatchReviewer reviewer({0.25, false});
  bool accepted = false;
  for (auto _ : bench) {
    runtime::CslState after = state;
    const runtime::PatchResult result = runtime::apply_patch(after, patch, 0);
    accepted = result.applied && reviewer.review(state, after, patch, result, 0).accept;
    runtime::CslState current = std::move(after);  // the swap
    benchmark::DoNotOptimize(current);
  }
  bench.counters["accepted"] = accepted ? 1 : 0;
}
BENCHMARK(BM_ReviewedPatch)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace csl::analysis

BENCHMARK_MAIN();
