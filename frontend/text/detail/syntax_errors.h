#pragma once
// Internal (includes ANTLR): syntax errors in CSL's words. ANTLR's recovery is kept (one
// run reports every syntax error), but its messages ("extraneous input 'x' expecting
// {...}") are replaced: the expected words are named as written ("expected ';' after
// mission 7"), an error at a line break is placed right after the last good token, and
// an unclosed '{' at the end of the file says which block it leaves open.
#include <string>

#include "antlr4-runtime.h"
#include "frontend/text/detail/error_sink.h"

namespace csl::frontend::detail {

class SyntaxErrorStrategy final : public antlr4::DefaultErrorStrategy {
 public:
  explicit SyntaxErrorStrategy(ErrorSink& sink) : sink_(sink) {}

 protected:
  void reportNoViableAlternative(antlr4::Parser* parser, const antlr4::NoViableAltException& e) override;
  void reportInputMismatch(antlr4::Parser* parser, const antlr4::InputMismatchException& e) override;
  void reportFailedPredicate(antlr4::Parser* parser, const antlr4::FailedPredicateException& e) override;
  void reportUnwantedToken(antlr4::Parser* parser) override;
  void reportMissingToken(antlr4::Parser* parser) override;

 private:
  void report(antlr4::Parser* parser, antlr4::ParserRuleContext* context,
              const antlr4::misc::IntervalSet& expected, antlr4::Token* found);
  ErrorSink& sink_;
};

// Any error that reaches ANTLR's listeners (lexer or parser) lands in the sink as is;
// with the strategy above and a lexer that never fails this is only a safety net.
class SinkErrorListener final : public antlr4::BaseErrorListener {
 public:
  explicit SinkErrorListener(ErrorSink& sink) : sink_(sink) {}
  void syntaxError(antlr4::Recognizer* recognizer, antlr4::Token* offending, size_t line,
                   size_t column, const std::string& message, std::exception_ptr e) override;

 private:
  ErrorSink& sink_;
};

}  // namespace csl::frontend::detail
