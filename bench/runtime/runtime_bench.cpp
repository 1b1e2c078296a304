// Runtime core benchmarks (docs/PERFORMANCE.md):
//  - one Publisher cycle without I/O: fire (at most one transition) + a CCS report in
//    which 1% of the tasks change status + the incremental Task_State export, for
//    controllers of 100, 10,000 and 100,000 missions, each holding a tokened task;
//    p50/p99 per cycle are reported as counters (microseconds).
//  - a 10-command RPL patch on a 10,000-mission controller (applied, and rejected at
//    its last command, which rolls the other nine back).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <random>

#include <time.h>

#include "runtime/core/ccs.h"
#include "runtime/core/export.h"
#include "runtime/core/firing.h"
#include "runtime/core/patch.h"
#include "runtime/core/csl_state.h"

namespace {
using namespace csl;
using csl::ir::TaskStatus;

ast::Ref ref(std::string s) { return ast::Ref{std::move(s), {}}; }

ast::Primitive point(double lat) {
  ast::Primitive p;
  p.points.push_back(ast::Point{lat, 10, std::nullopt, {}});
  return p;
}

ast::Element mission(const std::string& id, double lat = 1) {
  ast::Mission m;
  m.mid = ref(id);
  m.primitive = point(lat);
  return ast::Element{std::move(m)};
}

ast::InputArc iarc(const std::string& id, const std::string& m, const std::string& t) {
  ast::InputArc a;
  a.id = ref(id);
  a.mission = ref(m);
  a.transition = ref(t);
  a.condition.test = ast::StatusCondition{TaskStatus::Done, ir::Scope::Task};
  return a;
}

// n missions m<i>, each with transition t<i>: m<i> --done--> t<i> --> m<i> (a task is
// re-created whenever one is done), and one tokened task k<i> per mission.
ast::MclDocument controller(int n) {
  ast::MclDocument doc;
  for (int i = 0; i < n; ++i) {
    std::string s = std::to_string(i);
    doc.elements.push_back(mission("m" + s));
    doc.elements.push_back(ast::Element{ast::Transition{ref("t" + s), {}}});
    doc.elements.push_back(ast::Element{iarc("i" + s, "m" + s, "t" + s)});
    doc.elements.push_back(ast::Element{ast::OutputArc{ref("o" + s), ref("t" + s), ref("m" + s), {}}});
    doc.elements.push_back(ast::Element{ast::Token{ref("m" + s), ref("k" + s), {}}});
  }
  return doc;
}

runtime::CslState load(int n) {
  Diagnostics d;
  return std::move(*runtime::CslState::load(controller(n), 0, d));
}

// 1% of the tasks change status: todo -> assigned, and assigned -> todo (the CCS
// re-allocates) or, one time in a hundred, assigned -> done (which enables a transition
// that re-creates the task). Terminal picks are skipped and re-drawn.
runtime::CcsReport make_report(const runtime::CslState& s, std::mt19937& rng, int n) {
  runtime::CcsReport r;
  std::uniform_int_distribution<std::size_t> pick(0, s.task_count() - 1);
  std::uniform_int_distribution<int> percent(0, 99);
  int changes = std::max(1, n / 100);
  for (int c = 0, attempts = 0; c < changes && attempts < 20 * changes; ++attempts) {
    const runtime::TaskEntry& t = s.task(csl::ir::TaskId(static_cast<std::int32_t>(pick(rng))));
    if (ir::is_terminal(t.status)) continue;
    ir::TaskRecord rec;
    rec.id = t.id;
    if (t.status == TaskStatus::Todo) {
      rec.status = TaskStatus::Assigned;
    } else {
      rec.status = percent(rng) == 0 ? TaskStatus::Done : TaskStatus::Todo;
    }
    rec.agent_id = "uav1";
    rec.step = 0;
    rec.cost = 100;
    r.task_updates.push_back(std::move(rec));
    ++c;
  }
  return r;
}

// This thread's CPU time: unlike wall time it does not count the time the scheduler
// gives to other processes (the build machines are shared), so percentiles are stable.
double thread_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p * static_cast<double>(v.size() - 1))];
}

// Wall and thread-CPU microseconds per cycle or patch, as p50/p99 counters.
void report_latencies(benchmark::State& state, const std::vector<double>& micros,
                      const std::vector<double>& cpu) {
  state.counters["p50_us"] = percentile(micros, 0.50);
  state.counters["p99_us"] = percentile(micros, 0.99);
  state.counters["cpu_p50_us"] = percentile(cpu, 0.50);
  state.counters["cpu_p99_us"] = percentile(cpu, 0.99);
}

void BM_Cycle(benchmark::State& state) {
  int n = static_cast<int>(state.range(0));
  runtime::CslState s = load(n);
  std::mt19937 rng(42);
  runtime::TaskChangeMark mark = s.change_mark();
  std::vector<double> micros;  // wall time per cycle/patch
  std::vector<double> cpu;     // thread CPU time per cycle/patch
  int cycle = 0;
  double updates = 0;
  for (auto _ : state) {
    runtime::CcsReport report = make_report(s, rng, n);  // the CCS's work, not timed
    updates += static_cast<double>(report.task_updates.size());
    double now = 0.25 * ++cycle;
    double cpu_start = thread_seconds();
    auto start = std::chrono::steady_clock::now();
    auto fired = runtime::fire(s, now);
    auto applied = runtime::apply_ccs_report(s, report, now);
    ir::TaskState changed = runtime::task_state_since(s, mark, now);
    mark = s.change_mark();
    auto end = std::chrono::steady_clock::now();
    cpu.push_back((thread_seconds() - cpu_start) * 1e6);
    benchmark::DoNotOptimize(fired);
    benchmark::DoNotOptimize(applied);
    benchmark::DoNotOptimize(changed);
    double seconds = std::chrono::duration<double>(end - start).count();
    micros.push_back(seconds * 1e6);
    state.SetIterationTime(seconds);
  }
  report_latencies(state, micros, cpu);
  state.counters["tasks"] = static_cast<double>(s.task_count());
  state.counters["updates_per_cycle"] = updates / static_cast<double>(micros.size());
}
BENCHMARK(BM_Cycle)->Arg(100)->Arg(10000)->Arg(100000)->UseManualTime()->Iterations(2000)->Unit(benchmark::kMicrosecond);

// The 10 commands; ids made unique per iteration where the run must not reuse them.
ast::RplProgram ten_commands(int iteration, bool fail_last) {
  std::string x = "x" + std::to_string(iteration);
  auto add = [](ast::Element e) { return ast::Command{ast::AddCommand{std::nullopt, std::move(e), {}}}; };
  ast::RplProgram p;
  p.commands.push_back(add(mission(x)));
  p.commands.push_back(add(ast::Element{ast::Transition{ref("t" + x), {}}}));
  p.commands.push_back(add(ast::Element{iarc("i" + x, x, "t" + x)}));
  p.commands.push_back(add(ast::Element{ast::OutputArc{ref("o" + x), ref("t" + x), ref(x), {}}}));
  p.commands.push_back(add(ast::Element{ast::Token{ref(x), ref("k" + x), {}}}));
  ast::Mission m5 = std::get<ast::Mission>(mission("m5", 2.0 + iteration % 7).node);
  p.commands.push_back(ast::Command{ast::UpdateCommand{ref("m5"), m5, {}}});
  p.commands.push_back(ast::Command{ast::UpdateCommand{ref("i5"), iarc("i5", "m5", "t5"), {}}});
  p.commands.push_back(ast::Command{ast::DeleteCommand{ref("k7"), ir::ElementKind::Token, {}}});
  p.commands.push_back(add(ast::Element{ast::Token{ref("m7"), ref("k7"), {}}}));
  if (fail_last) {
    p.commands.push_back(add(ast::Element{ast::Token{ref("no-such-mission"), ref("z"), {}}}));
  } else {
    p.commands.push_back(ast::Command{ast::DeleteCommand{ref(x), ir::ElementKind::Mission, {}}});
  }
  return p;
}

void BM_Patch(benchmark::State& state) {
  bool fail = state.range(0) != 0;
  runtime::CslState s = load(10000);
  std::vector<double> micros;  // wall time per cycle/patch
  std::vector<double> cpu;     // thread CPU time per cycle/patch
  int iteration = 0;
  for (auto _ : state) {
    ast::RplProgram program = ten_commands(iteration++, fail);
    double cpu_start = thread_seconds();
    auto start = std::chrono::steady_clock::now();
    runtime::PatchResult r = runtime::apply_patch(s, program, 1.0 * iteration);
    auto end = std::chrono::steady_clock::now();
    cpu.push_back((thread_seconds() - cpu_start) * 1e6);
    if (r.applied == fail) state.SkipWithError("unexpected patch outcome");
    benchmark::DoNotOptimize(r);
    double seconds = std::chrono::duration<double>(end - start).count();
    micros.push_back(seconds * 1e6);
    state.SetIterationTime(seconds);
  }
  report_latencies(state, micros, cpu);
}
BENCHMARK(BM_Patch)->ArgName("rejected")->Arg(0)->Arg(1)->UseManualTime()->Iterations(1000)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
