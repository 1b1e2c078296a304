#include "frontend/text/detail/syntax_errors.h"

#include <fmt/format.h>

#include <vector>

#include "CSLParser.h"

namespace csl::frontend::detail {
namespace {

using csl::grammar::CSLParser;
using antlr4::ParserRuleContext;
using antlr4::Token;

bool has(const antlr4::misc::IntervalSet& set, size_t type) { return set.contains(type); }

std::string with_id(std::string_view keyword, CSLParser::IdContext* id) {
  if (id == nullptr || id->exception != nullptr || id->getStart() == nullptr || id->getStart()->getType() == Token::EOF ||
      id->children.empty()) {
    return {};  // not named yet: the message names the previous word instead
  }
  // The last word: after ANTLR deleted an extraneous token the first is not the id.
  return fmt::format("{} {}", keyword, id->getStop()->getText());
}

// The element being written when the error happened: "mission 7", "iarc 5"; "" at the
// document level or before the element's id.
std::string describe_context(ParserRuleContext* context) {
  for (antlr4::tree::ParseTree* node = context; node != nullptr; node = node->parent) {
    if (auto* m = dynamic_cast<CSLParser::MissionContext*>(node)) return with_id("mission", m->id());
    if (auto* t = dynamic_cast<CSLParser::TransitionContext*>(node)) return with_id("transition", t->id());
    if (auto* a = dynamic_cast<CSLParser::IarcContext*>(node)) return with_id("iarc", a->id(0));
    if (auto* o = dynamic_cast<CSLParser::OarcContext*>(node)) return with_id("oarc", o->id(0));
    if (auto* k = dynamic_cast<CSLParser::TokenElementContext*>(node)) return with_id("token", k->id(0));
    if (auto* k = dynamic_cast<CSLParser::TaskElementContext*>(node)) return with_id("task", k->id(0));
    if (auto* d = dynamic_cast<CSLParser::DeleteCommandContext*>(node)) return with_id("delete", d->id());
  }
  return {};
}

// The block an unclosed '{' belongs to: "mission 20" or "'mcl {'".
std::string describe_block(ParserRuleContext* context) {
  for (antlr4::tree::ParseTree* node = context; node != nullptr; node = node->parent) {
    if (dynamic_cast<CSLParser::MissionBodyContext*>(node) != nullptr) {
      return describe_context(dynamic_cast<ParserRuleContext*>(node->parent));
    }
    if (dynamic_cast<CSLParser::MclContext*>(node) != nullptr) return "'mcl {'";
    if (dynamic_cast<CSLParser::RplContext*>(node) != nullptr) return "'rpl {'";
  }
  return {};
}

// "';'", "an id", "'mission', 'transition' or '}'".
std::string describe_set(const antlr4::misc::IntervalSet& set, const antlr4::dfa::Vocabulary& vocabulary) {
  std::vector<std::string> words;
  const bool id = has(set, CSLParser::NUMBER) && has(set, CSLParser::IDENT) &&
                  has(set, CSLParser::STRING);
  if (id) words.emplace_back("an id");
  for (ssize_t listed : set.toList()) {
    const auto type = static_cast<size_t>(listed);
    if (id && (type == CSLParser::NUMBER || type == CSLParser::IDENT || type == CSLParser::STRING ||
               type == CSLParser::BAD_STRING)) {
      continue;
    }
    if (type == Token::EOF) words.emplace_back("end of file");
    else if (type == CSLParser::NUMBER) words.emplace_back("a number");
    else if (type == CSLParser::IDENT) words.emplace_back("an identifier");
    else if (type == CSLParser::STRING) words.emplace_back("a string");
    else if (type == CSLParser::BAD_STRING) continue;
    else words.push_back(vocabulary.getLiteralName(type));
  }
  if (words.empty()) return "nothing more";
  std::string out = words.front();
  for (std::size_t i = 1; i < words.size(); ++i) out += (i + 1 == words.size() ? " or " : ", ") + words[i];
  return out;
}

std::string describe_token(const Token* token) {
  if (token == nullptr || token->getType() == Token::EOF) return "end of file";
  std::string text = token->getText();
  if (text.size() > 24) text = text.substr(0, 24) + "...";
  if (token->getType() == CSLParser::STRING || token->getType() == CSLParser::BAD_STRING) return text;
  return "'" + text + "'";
}

}  // namespace

void SyntaxErrorStrategy::report(antlr4::Parser* parser, ParserRuleContext* context,
                                 const antlr4::misc::IntervalSet& expected, Token* found) {
  Token* previous = nullptr;
  if (found != nullptr && found->getTokenIndex() > 0 && found->getTokenIndex() != INVALID_INDEX) {
    previous = parser->getTokenStream()->get(found->getTokenIndex() - 1);
  }
  const bool at_eof = found == nullptr || found->getType() == Token::EOF;
  // A ';' or the end of the file expected across a line break: most likely the previous
  // line misses its end, so the error is placed right after its last word.
  const bool line_break = previous != nullptr && (at_eof || found->getLine() > previous->getLine()) &&
                          (at_eof || has(expected, CSLParser::SEMI));
  std::string where = describe_context(context);

  if (at_eof && has(expected, CSLParser::RBRACE)) {
    std::string block = describe_block(context);
    Location location = previous != nullptr
        ? sink_.at(previous->getLine(), previous->getCharPositionInLine() + previous->getText().size())
        : sink_.at(found->getLine(), found->getCharPositionInLine());
    sink_.error(location, block.empty() ? "missing '}' at end of file"
                                        : fmt::format("missing '}}' at end of file to close {}", block));
    return;
  }
  if (line_break) {
    std::string want = has(expected, CSLParser::SEMI) ? "';'" : describe_set(expected, parser->getVocabulary());
    std::string after = where.empty() ? describe_token(previous) : where;
    sink_.error(sink_.at(previous->getLine(), previous->getCharPositionInLine() + previous->getText().size()),
                fmt::format("expected {} after {}", want, after));
    return;
  }
  std::string message = describe_set(expected, parser->getVocabulary());
  if (where.empty() && previous != nullptr) message += " after " + describe_token(previous);
  message = fmt::format("expected {}, found {}", message, describe_token(found));
  if (!where.empty()) message += " in " + where;
  sink_.error(sink_.at(found->getLine(), found->getCharPositionInLine()), message);
}

void SyntaxErrorStrategy::reportNoViableAlternative(antlr4::Parser* parser, const antlr4::NoViableAltException& e) {
  report(parser, dynamic_cast<ParserRuleContext*>(e.getCtx()), e.getExpectedTokens(), e.getOffendingToken());
}

void SyntaxErrorStrategy::reportInputMismatch(antlr4::Parser* parser, const antlr4::InputMismatchException& e) {
  report(parser, dynamic_cast<ParserRuleContext*>(e.getCtx()), e.getExpectedTokens(), e.getOffendingToken());
}

void SyntaxErrorStrategy::reportFailedPredicate(antlr4::Parser* parser, const antlr4::FailedPredicateException& e) {
  // The grammar has no predicates; kept for completeness.
  Token* t = e.getOffendingToken();
  sink_.error(sink_.at(t->getLine(), t->getCharPositionInLine()), "syntax error at " + describe_token(t));
  (void)parser;
}

void SyntaxErrorStrategy::reportUnwantedToken(antlr4::Parser* parser) {
  if (inErrorRecoveryMode(parser)) return;
  beginErrorCondition(parser);
  report(parser, parser->getContext(), getExpectedTokens(parser), parser->getCurrentToken());
}

void SyntaxErrorStrategy::reportMissingToken(antlr4::Parser* parser) {
  if (inErrorRecoveryMode(parser)) return;
  beginErrorCondition(parser);
  report(parser, parser->getContext(), getExpectedTokens(parser), parser->getCurrentToken());
}

void SinkErrorListener::syntaxError(antlr4::Recognizer*, Token*, size_t line, size_t column,
                                    const std::string& message, std::exception_ptr) {
  sink_.error(sink_.at(line, column), message);
}

}  // namespace csl::frontend::detail
