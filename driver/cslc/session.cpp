#include "driver/cslc/session.h"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <ostream>

#include "frontend/load.h"
#include "ir/checker.h"

namespace csl::driver {

std::optional<ast::Document> Session::load_checked(const std::string& path) {
  std::size_t errors_before = diagnostics.error_count();
  std::optional<ast::Document> document = frontend::load(sources, path, diagnostics, read);
  if (!document) return std::nullopt;
  if (const auto* mcl = std::get_if<ast::MclDocument>(&document->body)) {
    ir::validate_mcl(*mcl, diagnostics, read.max_depth);
  } else {
    ir::check_rpl_standalone(std::get<ast::RplProgram>(document->body), diagnostics, read.max_depth);
  }
  if (diagnostics.error_count() > errors_before) return std::nullopt;
  return document;
}

int Session::finish() {
  // Every subcommand ends here, so one check covers all their output: a full disk or a
  // closed pipe on standard output is an error, not a silent exit 0.
  errno = 0;
  out.flush();
  if (!out) {
    int error = errno;
    diagnostics.error(Location{}, error != 0 ? fmt::format("cannot write the output: {}", std::strerror(error))
                                             : std::string("cannot write the output"));
  }
  print_diagnostics(err, sources, diagnostics, print);
  return diagnostics.has_errors() ? kExitErrors : kExitOk;
}

bool write_output(Session& session, const std::string& path, const std::string& text) {
  if (path.empty() || path == "-") {
    session.out << text;
    return true;
  }
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  if (file) file << text;
  if (file) file.flush();
  if (!file) {
    session.diagnostics.error(Location{},
                              fmt::format("cannot write '{}': {}", path, std::strerror(errno)));
    return false;
  }
  return true;
}

}  // namespace csl::driver
