#pragma once
// The language features over one analysed document, as LSP 3.17 JSON: each takes the
// request's params and gives its result (or throws FeatureError, which the server sends
// as an error response: rename refusals). Positions are converted between the
// protocol's units (UTF-16 or UTF-8, negotiated) and the AST's 1-based byte columns.
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "editor/document_analysis.h"

namespace csl::editor {

// A request the server refuses, with its reason (sent as a RequestFailed error).
struct FeatureError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct FeatureContext {
  const AnalysedDocument& doc;
  std::string uri;             // of doc.file
  std::string controller_uri;  // of doc.controller_file, if any
  bool utf16 = true;           // positions in UTF-16 code units (else UTF-8 bytes)
};

nlohmann::json lsp_diagnostics(const FeatureContext& ctx);  // doc.diagnostics
nlohmann::json lsp_diagnostics(const FeatureContext& ctx, const std::vector<Diagnostic>& diagnostics);
nlohmann::json hover(const FeatureContext& ctx, const nlohmann::json& params);
nlohmann::json definition(const FeatureContext& ctx, const nlohmann::json& params);
nlohmann::json references(const FeatureContext& ctx, const nlohmann::json& params);
nlohmann::json rename(const FeatureContext& ctx, const nlohmann::json& params);
nlohmann::json document_symbols(const FeatureContext& ctx);
nlohmann::json formatting(const FeatureContext& ctx);
nlohmann::json completion(const FeatureContext& ctx);
// The tokens of lines [first_line, last_line] (0-based; the whole file by default).
nlohmann::json semantic_tokens(const FeatureContext& ctx, std::uint32_t first_line = 0,
                               std::uint32_t last_line = std::numeric_limits<std::uint32_t>::max());
nlohmann::json semantic_tokens_legend();

// Applies one TextDocumentContentChangeEvent: with a range, that range is replaced
// (incremental synchronisation); without, the whole text. False when the range is not
// in the text (the text is then unchanged).
bool apply_content_change(std::string& text, const nlohmann::json& change, bool utf16);

// file:// URIs and paths (percent-encoding decoded / written for unsafe bytes).
std::string uri_to_path(const std::string& uri);
std::string path_to_uri(const std::string& path);

}  // namespace csl::editor
