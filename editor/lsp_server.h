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
  int debounce_ms = 30;
  // Documents larger than this are not analysed (one diagnostic says so).
  std::size_t max_document_bytes = std::size_t{16} << 20;
};

int run_language_server(std::istream& in, std::ostream& out, const ServerOptions& options);

}  // namespace csl::editor
