#include "editor/document_analysis.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "analysis/analyze.h"
#include "analysis/prepatch.h"
#include "frontend/load.h"
#include "ir/checker.h"
#include "runtime/core/csl_state.h"

namespace csl::editor {
namespace {

namespace fs = std::filesystem;

// Whether a file holds an MCL document, from its first word: `mcl` / `<MCL`.
bool holds_mcl(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string head(4096, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  // Skip comments and blanks (both syntaxes) to the first word.
  std::size_t i = 0;
  while (i < head.size()) {
    if (std::isspace(static_cast<unsigned char>(head[i])) != 0) {
      ++i;
    } else if (head.compare(i, 2, "//") == 0) {
      i = head.find('\n', i);
    } else if (head.compare(i, 2, "/*") == 0) {
      i = head.find("*/", i);
      if (i != std::string::npos) i += 2;
    } else if (head.compare(i, 4, "<!--") == 0) {
      i = head.find("-->", i);
      if (i != std::string::npos) i += 3;
    } else if (head.compare(i, 2, "<?") == 0 || head.compare(i, 2, "<!") == 0) {
      i = head.find('>', i);
      if (i != std::string::npos) ++i;
    } else {
      return head.compare(i, 3, "mcl") == 0 || head.compare(i, 4, "<MCL") == 0;
    }
    if (i == std::string::npos) return false;
  }
  return false;
}

std::size_t element_count(const std::vector<ast::Element>& elements) {
  std::size_t n = elements.size();
  for (const ast::Element& e : elements) {
    if (const auto* m = std::get_if<ast::Mission>(&e.node)) n += element_count(m->children);
  }
  return n;
}

}  // namespace

std::string find_controller(const std::string& patch_path, int levels) {
  std::error_code ec;
  fs::path dir = fs::absolute(fs::path(patch_path), ec).parent_path();
  for (int level = 0; level <= levels && !dir.empty(); ++level) {
    std::vector<fs::path> candidates;
    for (const fs::directory_entry& entry : fs::directory_iterator(dir, ec)) {
      const fs::path& p = entry.path();
      if ((p.extension() == ".csl" || p.extension() == ".xml") && entry.is_regular_file(ec)) candidates.push_back(p);
    }
    std::sort(candidates.begin(), candidates.end());
    for (const fs::path& p : candidates) {
      if (holds_mcl(p)) return p.string();
    }
    if (dir == dir.parent_path()) break;
    dir = dir.parent_path();
  }
  return {};
}

std::vector<Diagnostic> analysis_diagnostics(const ast::MclDocument& mcl, const AnalysisSettings& settings) {
  Diagnostics diagnostics;
  Diagnostics load_diagnostics;
  if (std::optional<runtime::CslState> state = runtime::CslState::load(mcl, 0, load_diagnostics)) {
    analysis::AnalysisOptions options;
    options.state_budget = element_count(mcl.elements) > settings.search_max_elements ? 1 : settings.state_budget;
    analysis::report(analysis::analyze(*state, options), diagnostics);
  }
  return diagnostics.all();
}

std::unique_ptr<AnalysedDocument> analyse_document(const std::string& path, std::string text,
                                                   const AnalysisSettings& settings) {
  auto result = std::make_unique<AnalysedDocument>();
  AnalysedDocument& doc = *result;
  Diagnostics diagnostics;
  doc.file = doc.sources.add(path, std::move(text));
  doc.document = frontend::parse(doc.sources, doc.file, diagnostics);
  if (doc.document && doc.document->is_mcl()) {
    const auto& mcl = std::get<ast::MclDocument>(doc.document->body);
    const std::size_t errors = diagnostics.error_count();
    ir::check_mcl(mcl, diagnostics);
    if (settings.run_analysis && diagnostics.error_count() == errors) {
      for (Diagnostic& d : analysis_diagnostics(mcl, settings)) {
        diagnostics.report(d.severity, d.location, std::move(d.message), std::move(d.code)).notes = std::move(d.notes);
      }
    }
  } else if (doc.document) {
    const auto& rpl = std::get<ast::RplProgram>(doc.document->body);
    doc.controller_path = settings.controller.empty() ? find_controller(path) : settings.controller;
    std::optional<runtime::CslState> state;
    if (!doc.controller_path.empty()) {
      Diagnostics controller_diagnostics;
      doc.controller_file = frontend::read_source(doc.sources, doc.controller_path, controller_diagnostics);
      if (doc.controller_file) doc.controller = frontend::parse(doc.sources, *doc.controller_file, controller_diagnostics);
      if (doc.controller && doc.controller->is_mcl()) {
        const auto& mcl = std::get<ast::MclDocument>(doc.controller->body);
        if (ir::check_mcl(mcl, controller_diagnostics) && !controller_diagnostics.has_errors()) {
          state = runtime::CslState::load(mcl, 0, controller_diagnostics);
        }
      } else {
        doc.controller.reset();
      }
    }
    if (!ir::check_rpl_standalone(rpl, diagnostics)) {
      // its own errors first; the patch is not checked against the controller
    } else if (state) {
      analysis::PrePatchOptions options;
      options.analysis.state_budget = settings.run_analysis ? settings.state_budget : 1;
      const analysis::PrePatchReport report = analysis::check_patch(*state, rpl, options);
      if (!report.applies) {
        diagnostics.append(report.patch_diagnostics);
      } else if (settings.run_analysis) {
        for (const analysis::Finding& f : report.new_findings) analysis::report(f, diagnostics);
      }
    }
  }
  if (doc.controller) doc.index.add(*doc.controller, doc.sources);
  if (doc.document) doc.index.add(*doc.document, doc.sources);
  for (Diagnostic& d : diagnostics.sorted()) {
    // Diagnostics without a file (e.g. "too many errors") belong to this document too.
    if (d.location.file == doc.file || !d.location.file.valid()) doc.diagnostics.push_back(std::move(d));
  }
  return result;
}

}  // namespace csl::editor
