// Parse + check of a generated 10,000-mission controller, in each syntax (issue target:
// under 200 ms each), and of a 100,000-mission one (bench/frontend/generated_controller.h).
#include <benchmark/benchmark.h>

#include <string>

#include "bench/frontend/generated_controller.h"
#include "frontend/load.h"
#include "ir/checker.h"

namespace csl {
namespace {

using bench::generate;
using bench::generated_text;

void parse_and_check(benchmark::State& state, frontend::Syntax syntax) {
  const std::string text = generated_text(static_cast<int>(state.range(0)), syntax);
  for (auto _ : state) {
    SourceManager sources;
    Diagnostics diagnostics;
    SourceId id = sources.add("generated", text);
    auto parsed = frontend::parse(sources, id, diagnostics, syntax);
    auto loaded = ir::check_mcl(std::get<ast::MclDocument>(parsed->body), diagnostics);
    if (!loaded || diagnostics.has_errors()) state.SkipWithError("generated controller rejected");
    benchmark::DoNotOptimize(loaded);
  }
  state.counters["bytes"] = static_cast<double>(text.size());
}

void parse_only(benchmark::State& state, frontend::Syntax syntax) {
  const std::string text = generated_text(static_cast<int>(state.range(0)), syntax);
  for (auto _ : state) {
    SourceManager sources;
    Diagnostics diagnostics;
    SourceId id = sources.add("generated", text);
    benchmark::DoNotOptimize(frontend::parse(sources, id, diagnostics, syntax));
  }
}

void check_only(benchmark::State& state) {
  ast::Document document = generate(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    Diagnostics diagnostics;
    benchmark::DoNotOptimize(ir::check_mcl(std::get<ast::MclDocument>(document.body), diagnostics));
  }
}

void BM_ParseXml(benchmark::State& state) { parse_only(state, frontend::Syntax::Xml); }
void BM_ParseText(benchmark::State& state) { parse_only(state, frontend::Syntax::Text); }
void BM_Check(benchmark::State& state) { check_only(state); }
BENCHMARK(BM_ParseXml)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ParseText)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Check)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

void BM_ParseCheckXml(benchmark::State& state) { parse_and_check(state, frontend::Syntax::Xml); }
void BM_ParseCheckText(benchmark::State& state) { parse_and_check(state, frontend::Syntax::Text); }

// 100,000 missions (900,000 XML elements, 40 MB of XML, 19 MB of text): the default
// input limits read it (issue 11: compare `xmllint --dtdvalid`, 2.8 s and 650 MB).
BENCHMARK(BM_ParseCheckXml)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ParseCheckText)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace csl

BENCHMARK_MAIN();
