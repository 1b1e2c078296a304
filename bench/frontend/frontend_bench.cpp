// Parse + check of a generated 10,000-mission controller, in each syntax (issue target:
// under 200 ms each), and of a 100,000-mission one. The controller is a chain of visit-point missions joined by
// transitions, with a token in each mission, so every kind of element is present.
#include <benchmark/benchmark.h>

#include <string>

#include "frontend/load.h"
#include "frontend/text/text_printer.h"
#include "frontend/xml/xml_writer.h"
#include "ir/checker.h"

namespace csl {
namespace {

ast::Document generate(int missions) {
  ast::MclDocument mcl;
  auto ref = [](std::string s) { return ast::Ref{std::move(s), {}}; };
  for (int i = 0; i < missions; ++i) {
    ast::Mission m;
    m.mid = ref("m" + std::to_string(i));
    ast::Primitive p;
    p.points.push_back(ast::Point{35.0 + (i % 1000) * 1e-3, -120.0 - (i / 1000) * 1e-3, {}, {}});
    m.primitive = p;
    mcl.elements.push_back({m});
    if (i + 1 < missions) {
      std::string t = "t" + std::to_string(i);
      mcl.elements.push_back({ast::Transition{ref(t), {}}});
      ast::InputArc in;
      in.id = ref("i" + std::to_string(i));
      in.mission = m.mid;
      in.transition = ref(t);
      in.condition.test = ast::StatusCondition{ir::TaskStatus::Done, ir::Scope::Task};
      mcl.elements.push_back({in});
      mcl.elements.push_back({ast::OutputArc{ref("o" + std::to_string(i)), ref(t),
                                             ref("m" + std::to_string(i + 1)), {}}});
    }
    mcl.elements.push_back({ast::Token{m.mid, ref("k" + std::to_string(i)), {}}});
  }
  return ast::Document{mcl};
}

// The generated controller written in one syntax.
std::string generated_text(int missions, frontend::Syntax syntax) {
  ast::Document document = generate(missions);
  return syntax == frontend::Syntax::Xml ? frontend::write_xml(document)
                                         : frontend::write_text(document);
}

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
