#include "tests/analysis/net_fixture.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "frontend/load.h"

namespace csl::analysis::testing {

std::optional<ast::Document> parse_xml(SourceManager& sources, const std::string& xml, Diagnostics& diagnostics) {
  SourceId id = sources.add("test.xml", xml);
  return frontend::parse(sources, id, diagnostics, frontend::Syntax::Xml);
}

runtime::CslState state_from(const std::string& body) {
  SourceManager sources;
  Diagnostics diagnostics;
  auto document = parse_xml(sources, "<?xml version=\"1.0\"?>\n<MCL>\n" + body + "</MCL>\n", diagnostics);
  EXPECT_TRUE(document.has_value()) << (diagnostics.all().empty() ? "" : diagnostics.all().front().message);
  if (!document) return {};
  auto state = runtime::CslState::load(std::get<ast::MclDocument>(document->body), 0, diagnostics);
  EXPECT_TRUE(state.has_value()) << (diagnostics.all().empty() ? "" : diagnostics.all().front().message);
  return state ? std::move(*state) : runtime::CslState{};
}

ast::RplProgram rpl_from(const std::string& body) {
  SourceManager sources;
  Diagnostics diagnostics;
  auto document = parse_xml(sources, "<?xml version=\"1.0\"?>\n<RPL>\n" + body + "</RPL>\n", diagnostics);
  EXPECT_TRUE(document.has_value()) << (diagnostics.all().empty() ? "" : diagnostics.all().front().message);
  if (!document) return {};
  return std::get<ast::RplProgram>(document->body);
}

std::string mission(const std::string& mid, bool track) {
  return fmt::format("<MISSION mid=\"{0}\"><{1} DIMENSION=\"0\" REFERENCE=\"INERTIAL\"><POINT LAT=\"35.7\" "
                     "LON=\"-120.7\"/></{1}></MISSION>\n",
                     mid, track ? "TRACK" : "TRAVEL");
}

std::string iarc(const std::string& id, const std::string& m, const std::string& t, const std::string& status,
                 const std::string& scope, const std::string& remove) {
  return fmt::format("<IARC id=\"{}\" mission=\"{}\" transition=\"{}\"><CONDITION onStatus=\"{}\" scope=\"{}\"/>"
                     "<ACTION remove=\"{}\"/></IARC>\n",
                     id, m, t, status, scope, remove);
}

std::string timer_arc(const std::string& id, const std::string& m, const std::string& t, double seconds,
                      const std::string& remove) {
  return fmt::format("<IARC id=\"{}\" mission=\"{}\" transition=\"{}\"><CONDITION timer=\"{}\"/>"
                     "<ACTION remove=\"{}\"/></IARC>\n",
                     id, m, t, seconds, remove);
}

std::string oarc(const std::string& id, const std::string& t, const std::string& m) {
  return fmt::format("<OARC id=\"{}\" transition=\"{}\" mission=\"{}\"/>\n", id, t, m);
}

std::string example_body(const std::string& name) {
  std::ifstream in(std::string(CSL_SOURCE_DIR) + "/examples/" + name);
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  auto open = s.find("\n<MCL>");
  if (open != std::string::npos) ++open;
  auto close = s.rfind("</MCL>");
  if (open == std::string::npos || close == std::string::npos) return {};
  return s.substr(open + 5, close - open - 5);
}

std::string random_net(std::mt19937& rng, int max_missions, int max_transitions) {
  auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  const int nm = pick(2, max_missions);
  const int nt = pick(1, max_transitions);
  static constexpr const char* kStatus[] = {"todo", "assigned", "done", "done", "cancelled"};
  std::string body;
  for (int t = 0; t < nt; ++t) body += fmt::format("<TRANSITION id=\"T{}\"/>\n", t);
  int arc = 0;
  for (int t = 0; t < nt; ++t) {
    const int inputs = pick(0, 2);
    for (int i = 0; i < inputs; ++i) {
      const std::string m = fmt::format("M{}", pick(0, nm - 1));
      const std::string remove = pick(0, 2) == 0 ? "all" : "one";
      if (pick(0, 4) == 0) {
        body += timer_arc(fmt::format("A{}", arc++), m, fmt::format("T{}", t), pick(1, 4) * 0.5, remove);
      } else {
        body += iarc(fmt::format("A{}", arc++), m, fmt::format("T{}", t), kStatus[pick(0, 4)],
                     pick(0, 3) == 0 ? "mission" : "task", remove);
      }
    }
    const int outputs = pick(0, 2);
    for (int o = 0; o < outputs; ++o) {
      body += oarc(fmt::format("A{}", arc++), fmt::format("T{}", t), fmt::format("M{}", pick(0, nm - 1)));
    }
  }
  for (int m = 0; m < nm; ++m) body += mission(fmt::format("M{}", m), pick(0, 3) == 0);
  int task = 0;
  for (int m = 0; m < nm; ++m) {
    const int tokens = pick(0, 2);
    for (int k = 0; k < tokens; ++k) body += fmt::format("<TOKEN mid=\"M{}\" id=\"k{}\"/>\n", m, task++);
  }
  return body;
}

std::vector<std::string> ids(const AnalysisResult& result, std::string_view code) {
  std::vector<std::string> out = result.elements(code);
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace csl::analysis::testing
