#include "frontend/text/text_reader.h"

#include <fmt/format.h>

#include "CSLLexer.h"
#include "CSLParser.h"
#include "frontend/text/detail/ast_builder.h"
#include "frontend/text/detail/byte_stream.h"
#include "frontend/text/detail/error_sink.h"
#include "frontend/text/detail/fast_reader.h"
#include "frontend/text/detail/syntax_errors.h"
#include "frontend/text/detail/token_scan.h"

namespace csl::frontend {
namespace {

using detail::ErrorSink;

// The stages, in order: limits on the raw text, lexing (with the nesting check), parsing
// with recovery, building the AST. Each stage reports into the sink.
std::optional<ast::Document> read(const SourceFile& source, const TextLimits& limits, ErrorSink& sink) {
  std::string_view text = source.text();
  if (text.size() > limits.max_bytes) {
    sink.error(sink.at(1, 0), fmt::format("input too large: {} bytes; the text reader accepts at most {} bytes",
                                          text.size(), limits.max_bytes));
    return std::nullopt;
  }

  // A valid MCL document needs neither ANTLR nor its error recovery: the fast path reads
  // it (and gives up, reporting nothing, at anything else).
  if (limits.fast_path) {
    if (std::optional<ast::Document> fast = detail::fast_read(source, sink.file(), limits)) return fast;
  }

  detail::ByteStream input(text, source.path());
  grammar::CSLLexer lexer(&input);
  detail::SinkErrorListener listener(sink);
  lexer.removeErrorListeners();
  lexer.addErrorListener(&listener);

  detail::ScanResult scan = detail::scan_tokens(lexer, {limits.max_tokens, limits.max_depth}, sink);
  if (scan.stopped) return std::nullopt;
  if (scan.empty) {
    if (sink.count() == 0) sink.error(sink.at(1, 0), "empty file: expected 'mcl {' or 'rpl {'");
    return std::nullopt;
  }

  antlr4::ListTokenSource source_tokens(std::move(scan.tokens));
  antlr4::CommonTokenStream tokens(&source_tokens);
  grammar::CSLParser parser(&tokens);
  parser.removeErrorListeners();
  parser.addErrorListener(&listener);
  parser.setErrorHandler(std::make_shared<detail::SyntaxErrorStrategy>(sink));
  grammar::CSLParser::DocumentContext* tree = parser.document();

  std::optional<ast::Document> document = detail::build_document(tree, sink);
  if (sink.count() > 0) return std::nullopt;
  return document;
}

}  // namespace

std::optional<ast::Document> read_text(const SourceManager& sources, SourceId file, Diagnostics& diagnostics) {
  return read_text(sources, file, diagnostics, TextLimits{});
}

std::optional<ast::Document> read_text(const SourceManager& sources, SourceId file, Diagnostics& diagnostics,
                                       const TextLimits& limits) {
  ErrorSink sink(diagnostics, file, limits.max_errors);
  try {
    if (!file.valid() || static_cast<std::size_t>(file.index) >= sources.size()) {
      diagnostics.error(Location{}, "text reader: unknown source file");
      return std::nullopt;
    }
    std::optional<ast::Document> document = read(sources.file(file), limits, sink);
    // The checker words its messages in the syntax the user wrote.
    if (document) std::visit([](auto& body) { body.syntax = ast::Syntax::Text; }, document->body);
    return document;
  } catch (const detail::ErrorLimitReached&) {
    return std::nullopt;
  } catch (const std::bad_alloc&) {
    diagnostics.error(Location{file, 1, 1}, "out of memory while reading the text");
  } catch (const std::exception& e) {
    diagnostics.error(Location{file, 1, 1}, fmt::format("internal error in the text reader: {}", e.what()));
  } catch (...) {
    diagnostics.error(Location{file, 1, 1}, "internal error in the text reader");
  }
  return std::nullopt;
}

}  // namespace csl::frontend
