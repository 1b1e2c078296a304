#pragma once
// The CSL language server (`cslc lsp`, docs/EDITOR.md): LSP 3.17 over a pair of streams
// (stdin/stdout in cslc, string streams in tests). Documents are synchronised whole;
// each change is analysed after `debounce_ms` without a newer change, and its
// diagnostics published. Returns the process exit code (0 after shutdown + exit, 1 when
// the input ends or `exit` comes without `shutdown`, as LSP says).
#include <cstddef>
#include <iosfwd>

namespace csl::editor {

struct ServerOptions {
  int debounce_ms = 20;
  // Publish the `cslc analyze` warnings too (computed after the check diagnostics, on a
  // worker thread, and published with them when done), with this state budget.
  bool analysis = true;
  std::size_t analysis_budget = 2000;
  std::size_t analysis_search_max_elements = 2000;  // larger: the structural analysis only
  // Documents larger than this are not analysed (one diagnostic says so).
  std::size_t max_document_bytes = std::size_t{16} << 20;
};

// `in` is read on a thread of its own; when the client keeps it open after `exit`, that
// thread stays blocked in its read, so `in` must then outlive the process (std::cin).
int run_language_server(std::istream& in, std::ostream& out, const ServerOptions& options);

}  // namespace csl::editor
