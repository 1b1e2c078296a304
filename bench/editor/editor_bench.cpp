// The language server on a generated 10,000-mission controller (issue 16 target:
// diagnostics within 100 ms of a change), the formatter, and the memory one open
// document holds. The controller is a chain of visit-point missions joined by
// transitions, a token in each, a comment every ten missions.
#include <benchmark/benchmark.h>
#include <malloc.h>

#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "editor/document_analysis.h"
#include "editor/format.h"
#include "editor/lsp_features.h"
#include "editor/lsp_server.h"

namespace csl::editor {
namespace {

std::string generated(int missions) {
  std::string text = "// generated\nmcl {\n";
  for (int i = 0; i < missions; ++i) {
    if (i % 10 == 0) text += "  // block " + std::to_string(i / 10) + "\n";
    text += "  mission m" + std::to_string(i) + " = visit point (" + std::to_string(35.0 + (i % 1000) * 1e-3) + ", " +
            std::to_string(-120.0 - (i / 1000) * 1e-3) + ");\n";
    if (i + 1 < missions) {
      const std::string n = std::to_string(i);
      text += "  transition t" + n + ";\n  iarc i" + n + ": m" + n + " -> t" + n + " when done scope task remove one;\n";
      text += "  oarc o" + n + ": t" + n + " -> m" + std::to_string(i + 1) + ";\n";
    }
    text += "  token k" + std::to_string(i) + " in m" + std::to_string(i) + ";\n";
  }
  return text + "}\n";
}

// What the server does after the debounce of a change before it publishes: parse,
// check, index, and the publishDiagnostics JSON (the analysis warnings follow, below).
void BM_DiagnosticsAfterChange(benchmark::State& state) {
  const std::string text = generated(static_cast<int>(state.range(0)));
  AnalysisSettings settings;
  settings.run_analysis = false;
  for (auto _ : state) {
    auto doc = analyse_document("/tmp/generated.csl", text, settings);
    const nlohmann::json diagnostics = lsp_diagnostics(FeatureContext{*doc, "file:///tmp/generated.csl", {}, true});
    benchmark::DoNotOptimize(diagnostics.dump());
  }
  state.counters["bytes"] = static_cast<double>(text.size());
}
BENCHMARK(BM_DiagnosticsAfterChange)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

// The analysis warnings, computed on the server's worker thread after the above.
void BM_AnalysisWarnings(benchmark::State& state) {
  const std::string text = generated(static_cast<int>(state.range(0)));
  AnalysisSettings settings;
  settings.run_analysis = false;
  auto doc = analyse_document("/tmp/generated.csl", text, settings);
  for (auto _ : state) {
    benchmark::DoNotOptimize(analysis_diagnostics(std::get<ast::MclDocument>(doc->document->body), AnalysisSettings{}));
  }
}
BENCHMARK(BM_AnalysisWarnings)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

// The whole server loop in-process: initialize, open, one change, shutdown (debounce 0,
// so each of the two analyses is published at once).
void BM_ServerOpenAndChange(benchmark::State& state) {
  const std::string text = generated(static_cast<int>(state.range(0)));
  auto frame = [](const nlohmann::json& m) {
    const std::string body = m.dump();
    return "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body;
  };
  const std::string uri = "file:///tmp/generated.csl";
  const std::string input =
      frame({{"jsonrpc", "2.0"}, {"id", 1}, {"method", "initialize"}, {"params", {{"capabilities", nlohmann::json::object()}}}}) +
      frame({{"jsonrpc", "2.0"},
             {"method", "textDocument/didOpen"},
             {"params", {{"textDocument", {{"uri", uri}, {"version", 1}, {"text", text}}}}}}) +
      frame({{"jsonrpc", "2.0"},
             {"method", "textDocument/didChange"},
             {"params", {{"textDocument", {{"uri", uri}, {"version", 2}}}, {"contentChanges", {{{"text", text + "\n"}}}}}}}) +
      frame({{"jsonrpc", "2.0"}, {"id", 2}, {"method", "shutdown"}}) + frame({{"jsonrpc", "2.0"}, {"method", "exit"}});
  ServerOptions options;
  options.debounce_ms = 0;
  for (auto _ : state) {
    std::istringstream in(input);
    std::ostringstream out;
    benchmark::DoNotOptimize(run_language_server(in, out, options));
  }
}
BENCHMARK(BM_ServerOpenAndChange)->Arg(10000)->Unit(benchmark::kMillisecond);

// Semantic tokens of the whole file (the editor asks after each change) and one hover.
void BM_SemanticTokens(benchmark::State& state) {
  const std::string text = generated(static_cast<int>(state.range(0)));
  AnalysisSettings settings;
  settings.run_analysis = false;
  auto doc = analyse_document("/tmp/generated.csl", text, settings);
  const FeatureContext ctx{*doc, "file:///tmp/generated.csl", {}, true};
  for (auto _ : state) benchmark::DoNotOptimize(semantic_tokens(ctx).dump());
}
BENCHMARK(BM_SemanticTokens)->Arg(10000)->Unit(benchmark::kMillisecond);

// What an editor asks for while scrolling a large file: the tokens of 100 lines at its end.
void BM_SemanticTokensRange(benchmark::State& state) {
  const std::string text = generated(static_cast<int>(state.range(0)));
  AnalysisSettings settings;
  settings.run_analysis = false;
  auto doc = analyse_document("/tmp/generated.csl", text, settings);
  const FeatureContext ctx{*doc, "file:///tmp/generated.csl", {}, true};
  const std::uint32_t last = doc->sources.file(doc->file).line_count();
  for (auto _ : state) benchmark::DoNotOptimize(semantic_tokens(ctx, last - 100, last).dump());
}
BENCHMARK(BM_SemanticTokensRange)->Arg(10000)->Unit(benchmark::kMillisecond);

void BM_Format(benchmark::State& state) {
  const std::string text = generated(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    SourceManager sources;
    Diagnostics diagnostics;
    benchmark::DoNotOptimize(format_source(sources, sources.add("generated.csl", text), diagnostics));
  }
}
BENCHMARK(BM_Format)->Arg(10000)->Unit(benchmark::kMillisecond);

// The heap one open document holds (its text, AST, diagnostics and index), from
// glibc's allocator statistics around keeping one analysed document alive.
void BM_MemoryPerDocument(benchmark::State& state) {
  const std::string text = generated(static_cast<int>(state.range(0)));
  double bytes = 0;
  AnalysisSettings settings;
  settings.run_analysis = false;
  for (auto _ : state) {
    const std::size_t before = mallinfo2().uordblks;
    auto doc = analyse_document("/tmp/generated.csl", text, settings);
    const std::size_t after = mallinfo2().uordblks;
    bytes = static_cast<double>(after - before);
    benchmark::DoNotOptimize(doc);
  }
  state.counters["bytes_per_document"] = bytes;
  state.counters["text_bytes"] = static_cast<double>(text.size());
}
BENCHMARK(BM_MemoryPerDocument)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace csl::editor

BENCHMARK_MAIN();
