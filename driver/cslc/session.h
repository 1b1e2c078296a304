#pragma once
// What one cslc subcommand works with: the sources it read, the diagnostics it
// collected, where to print, and how.
#include <atomic>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>

#include "driver/command_line.h"
#include "frontend/load.h"
#include "ir/ast.h"
#include "support/diagnostic_printer.h"
#include "support/diagnostics.h"
#include "support/source.h"

namespace csl::driver {

// How a subcommand that runs until stopped (cslc watch) learns of SIGINT or SIGTERM:
// `arm` installs the main's handler, which sets `requested`. Empty when run in-process.
struct Interrupt {
  const std::atomic<bool>* requested = nullptr;
  std::function<void()> arm;
};

struct Session {
  Session(std::ostream& out_stream, std::ostream& err_stream, std::size_t error_limit)
      : diagnostics(error_limit), out(out_stream), err(err_stream) {}

  SourceManager sources;
  Diagnostics diagnostics;
  std::ostream& out;
  std::ostream& err;
  PrintOptions print;
  frontend::ReadOptions read;  // --max-bytes, --max-elements, --max-tokens, --max-depth
  Interrupt interrupt;

  // Reads, parses and checks one file (MCL: the structure rules; RPL: what can be
  // checked without a running controller). Nothing if it has errors.
  std::optional<ast::Document> load_checked(const std::string& path);
  // Flushes `out` (a failed write is an error), prints the diagnostics collected so far
  // and returns the exit code they imply. Every subcommand returns through it.
  int finish();
};

// Writes text to the path, or to `out` when path is empty; reports failure.
bool write_output(Session& session, const std::string& path, const std::string& text);

}  // namespace csl::driver
