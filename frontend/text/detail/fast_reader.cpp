#include "frontend/text/detail/fast_reader.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <string_view>
#include <utility>

#include "frontend/text/detail/lexical.h"
#include "support/numbers.h"

namespace csl::frontend::detail {
namespace {

// The tokens of grammar/CSL.g4 that the fast path knows (no BAD_STRING, BAD_COMMENT or
// ERROR_CHAR: meeting one of those means giving up).
enum class T : std::uint8_t {
  End, Number, Ident, String,
  LBrace, RBrace, LParen, RParen, Comma, Semi, Colon, Equals, Arrow,
  Mcl, Rpl, Mission, Transition, Iarc, Oarc, Token, Task, Visit, Sweep, Loiter, Patrol,
  Point, Line, Area, Alt, Radius, Width, Reference, When, Scope, Timer, Remove, One, All,
  Todo, Assigned, Done, Cancelled, In, Add, Into, Delete, Update,
  Signal, At, Clear,
};

struct Keyword {
  std::string_view word;
  T type;
};
constexpr std::array<Keyword, 37> kKeywordTokens = {{
    {"mcl", T::Mcl}, {"rpl", T::Rpl}, {"mission", T::Mission}, {"transition", T::Transition},
    {"iarc", T::Iarc}, {"oarc", T::Oarc}, {"token", T::Token}, {"task", T::Task},
    {"visit", T::Visit}, {"sweep", T::Sweep}, {"loiter", T::Loiter}, {"patrol", T::Patrol},
    {"point", T::Point}, {"line", T::Line}, {"area", T::Area}, {"alt", T::Alt},
    {"radius", T::Radius}, {"width", T::Width}, {"reference", T::Reference}, {"when", T::When},
    {"scope", T::Scope}, {"timer", T::Timer}, {"remove", T::Remove}, {"one", T::One},
    {"all", T::All}, {"todo", T::Todo}, {"assigned", T::Assigned}, {"done", T::Done},
    {"cancelled", T::Cancelled}, {"in", T::In}, {"add", T::Add}, {"into", T::Into},
    {"delete", T::Delete}, {"update", T::Update}, {"signal", T::Signal}, {"at", T::At},
    {"clear", T::Clear},
}};

bool is_ident_part(char c) { return is_ident_start(c) || is_digit(c); }
bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f'; }

struct Tok {
  T type = T::End;
  std::string_view text;
  std::uint32_t line = 1;
  std::uint32_t column0 = 0;  // as ANTLR counts: bytes since the last '\n'
};

struct GiveUp {};  // thrown inside this file only, caught by fast_read

// The lexer rules of CSL.g4, longest match first, keywords before IDENT. Line and column
// follow ANTLR's LexerATNSimulator: '\n' starts a line, every other byte is a column.
class Lexer {
 public:
  Lexer(std::string_view text, const TextLimits& limits) : text_(text), limits_(limits) {
    // A UTF-8 byte-order mark is skipped like blanks (as ByteStream does for ANTLR).
    if (text_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = column0_ = 3;
  }

  Tok next() {
    skip_blanks_and_comments();
    Tok t;
    t.line = line_;
    t.column0 = column0_;
    if (pos_ >= text_.size()) return t;  // End
    const std::size_t start = pos_;
    const char c = text_[pos_];
    std::size_t end = start + 1;
    switch (c) {
      case '{': t.type = T::LBrace; break;
      case '}': t.type = T::RBrace; break;
      case '(': t.type = T::LParen; break;
      case ')': t.type = T::RParen; break;
      case ',': t.type = T::Comma; break;
      case ';': t.type = T::Semi; break;
      case ':': t.type = T::Colon; break;
      case '=': t.type = T::Equals; break;
      case '"': end = string_end(start); t.type = T::String; break;
      default:
        if (c == '-' && start + 1 < text_.size() && text_[start + 1] == '>') {
          end = start + 2;
          t.type = T::Arrow;
        } else if (is_ident_start(c)) {
          while (end < text_.size() && is_ident_part(text_[end])) ++end;
          t.type = keyword(text_.substr(start, end - start));
        } else {
          end = number_end(start);
          t.type = T::Number;
        }
    }
    t.text = text_.substr(start, end - start);
    column0_ += static_cast<std::uint32_t>(end - start);  // no token but a comment holds '\n'
    pos_ = end;
    if (t.type == T::LBrace && ++depth_ > limits_.max_depth) throw GiveUp{};
    if (t.type == T::RBrace && depth_ > 0) --depth_;
    if (tokens_++ >= limits_.max_tokens) throw GiveUp{};
    return t;
  }

 private:
  void advance_to(std::size_t end) {
    for (; pos_ < end; ++pos_) {
      if (text_[pos_] == '\n') {
        ++line_;
        column0_ = 0;
      } else {
        ++column0_;
      }
    }
  }

  void skip_blanks_and_comments() {
    for (;;) {
      std::size_t i = pos_;
      while (i < text_.size() && is_blank(text_[i])) ++i;
      advance_to(i);
      if (text_.substr(pos_, 2) == "//") {
        std::size_t eol = text_.find_first_of("\r\n", pos_);
        advance_to(eol == std::string_view::npos ? text_.size() : eol);
      } else if (text_.substr(pos_, 2) == "/*") {
        std::size_t close = text_.find("*/", pos_ + 2);
        if (close == std::string_view::npos) throw GiveUp{};  // BAD_COMMENT
        advance_to(close + 2);
      } else {
        return;
      }
    }
  }

  // Keywords are 2 to 10 lower-case letters: most identifiers are ruled out by their
  // length and first letter before any comparison.
  static T keyword(std::string_view word) {
    if (word.size() < 2 || word.size() > 10 || word[0] < 'a' || word[0] > 'z') return T::Ident;
    for (const Keyword& k : kKeywordTokens) {
      if (k.word.size() == word.size() && k.word[0] == word[0] && k.word == word) return k.type;
    }
    return T::Ident;
  }

  // STRING : '"' ( '\\' ~[\r\n] | ~["\\\r\n] )* '"' ; anything else is BAD_STRING.
  std::size_t string_end(std::size_t start) const {
    std::size_t i = start + 1;
    while (i < text_.size()) {
      char c = text_[i];
      if (c == '"') return i + 1;
      if (c == '\r' || c == '\n') break;
      if (c == '\\') {
        if (i + 1 >= text_.size() || text_[i + 1] == '\r' || text_[i + 1] == '\n') break;
        i += 2;
      } else {
        ++i;
      }
    }
    throw GiveUp{};
  }

  std::size_t digits(std::size_t i) const {
    while (i < text_.size() && is_digit(text_[i])) ++i;
    return i;
  }

  // NUMBER : [+-]? ( DIGIT+ ('.' DIGIT+)? | '.' DIGIT+ ) ([eE] [+-]? DIGIT+)? ; the
  // longest prefix that is a NUMBER. No NUMBER at all: ERROR_CHAR.
  std::size_t number_end(std::size_t start) const {
    std::size_t i = start;
    if (text_[i] == '+' || text_[i] == '-') ++i;
    std::size_t end = digits(i);
    if (end > i) {
      if (end + 1 < text_.size() && text_[end] == '.' && is_digit(text_[end + 1])) end = digits(end + 1);
    } else if (i + 1 < text_.size() && text_[i] == '.' && is_digit(text_[i + 1])) {
      end = digits(i + 1);
    } else {
      throw GiveUp{};
    }
    if (end < text_.size() && (text_[end] == 'e' || text_[end] == 'E')) {
      std::size_t e = end + 1;
      if (e < text_.size() && (text_[e] == '+' || text_[e] == '-')) ++e;
      std::size_t after = digits(e);
      if (after > e) end = after;
    }
    return end;
  }

  std::string_view text_;
  const TextLimits& limits_;
  std::size_t pos_ = 0;
  std::uint32_t line_ = 1;
  std::uint32_t column0_ = 0;
  std::size_t depth_ = 0;
  std::size_t tokens_ = 0;
};

// The grammar's MCL rules, building what frontend/text/detail/ast_builder.cpp builds.
class Parser {
 public:
  Parser(std::string_view text, SourceId file, const TextLimits& limits)
      : text_(text), lexer_(text, limits), file_(file) {
    look_ = lexer_.next();
  }

  ast::Document document() {
    if (look_.type != T::Mcl) throw GiveUp{};  // RPL (or nothing): the full path
    ast::MclDocument mcl;
    mcl.location = at(look_);
    // Every element but a composite mission ends with ';', and a composite opens a '{':
    // together an upper bound on the elements, so the list is allocated once.
    mcl.elements.reserve(static_cast<std::size_t>(std::count(text_.begin(), text_.end(), ';') +
                                                  std::count(text_.begin(), text_.end(), '{')));
    take();
    expect(T::LBrace);
    while (look_.type != T::RBrace) append(mcl.elements, false);
    take();
    if (look_.type != T::End) throw GiveUp{};
    return ast::Document{std::move(mcl)};
  }

 private:
  Location at(const Tok& t) const { return Location{file_, t.line, t.column0 + 1}; }
  Tok take() {
    Tok t = look_;
    look_ = lexer_.next();
    return t;
  }
  Tok expect(T type) {
    if (look_.type != type) throw GiveUp{};
    return take();
  }
  bool accept(T type) {
    if (look_.type != type) return false;
    take();
    return true;
  }

  static std::string unquoted(const Tok& t) {
    Unquoted u = unquote(t.text.substr(1, t.text.size() - 2));
    if (u.error) throw GiveUp{};
    return std::move(u.text);
  }

  // id : NUMBER | IDENT | quoted ;
  ast::Ref id() {
    if (look_.type == T::String) {
      Tok t = take();
      return ast::Ref{unquoted(t), at(t)};
    }
    if (look_.type != T::Number && look_.type != T::Ident) throw GiveUp{};
    Tok t = take();
    return ast::Ref{std::string(t.text), at(t)};
  }

  double number() {
    Tok t = expect(T::Number);
    std::optional<double> value = parse_number(t.text);
    if (!value) throw GiveUp{};  // out of range
    return *value;
  }

  // element : mission | transition | iarc | oarc | tokenElement | taskElement ;
  void append(std::vector<ast::Element>& out, bool in_composite) {
    switch (look_.type) {
      case T::Mission: out.push_back(ast::Element{mission()}); return;
      case T::Transition: {
        Location where = at(take());
        ast::Ref tid = id();
        expect(T::Semi);
        out.push_back(ast::Element{ast::Transition{std::move(tid), where}});
        return;
      }
      case T::Iarc: out.push_back(ast::Element{iarc()}); return;
      case T::Oarc: {
        Location where = at(take());
        ast::Ref aid = id();
        expect(T::Colon);
        ast::Ref transition = id();
        expect(T::Arrow);
        ast::Ref mission = id();
        expect(T::Semi);
        out.push_back(ast::Element{ast::OutputArc{std::move(aid), std::move(transition), std::move(mission), where}});
        return;
      }
      case T::Token:
      case T::Task: {
        if (in_composite) throw GiveUp{};  // the builder's "cannot be inside" error
        bool token = look_.type == T::Token;
        Location where = at(take());
        ast::Ref task = id();
        expect(T::In);
        ast::Ref mission = id();
        expect(T::Semi);
        if (token) out.push_back(ast::Element{ast::Token{std::move(mission), std::move(task), where}});
        else out.push_back(ast::Element{ast::Task{std::move(mission), std::move(task), where}});
        return;
      }
      default: throw GiveUp{};
    }
  }

  // mission : K_MISSION id name=quoted? missionBody ;
  ast::Mission mission() {
    ast::Mission m;
    m.location = at(take());
    m.mid = id();
    if (look_.type == T::String) m.name = unquoted(take());
    if (accept(T::Equals)) {
      m.primitive = primitive();
      expect(T::Semi);
    } else {
      expect(T::LBrace);
      while (look_.type != T::RBrace) append(m.children, true);
      take();
    }
    return m;
  }

  // primitive : primitiveKind (point+ | K_AT K_SIGNAL id) primitiveOption* ;
  ast::Primitive primitive() {
    ast::Primitive p;
    Tok first = take();
    p.location = at(first);
    T second = take().type;
    switch (first.type) {
      case T::Visit: if (second != T::Point && second != T::Line) throw GiveUp{}; break;
      case T::Sweep: if (second != T::Area) throw GiveUp{}; break;
      case T::Loiter: if (second != T::Point) throw GiveUp{}; break;
      case T::Patrol: if (second != T::Line && second != T::Area) throw GiveUp{}; break;
      default: throw GiveUp{};
    }
    p.behavior = (first.type == T::Visit || first.type == T::Sweep) ? ir::Behavior::Travel : ir::Behavior::Track;
    p.dimension = second == T::Point ? 0 : second == T::Line ? 1 : 2;
    if (accept(T::At)) {
      expect(T::Signal);
      p.at_signal = id();
    } else {
      if (look_.type != T::LParen) throw GiveUp{};
      while (look_.type == T::LParen) p.points.push_back(point());
    }
    bool reference = false;
    for (;;) {
      if (accept(T::Radius)) {
        if (p.radius) throw GiveUp{};
        p.radius = number();
      } else if (accept(T::Width)) {
        if (p.width) throw GiveUp{};
        p.width = number();
      } else if (accept(T::Reference)) {
        if (reference) throw GiveUp{};
        reference = true;
        if (id().text != "INERTIAL") throw GiveUp{};
      } else {
        return p;
      }
    }
  }

  // point : '(' number ',' number (K_ALT number)? ')' ;
  ast::Point point() {
    ast::Point pt;
    pt.location = at(take());
    pt.lat = number();
    expect(T::Comma);
    pt.lon = number();
    if (accept(T::Alt)) pt.alt = number();
    expect(T::RParen);
    return pt;
  }

  // iarc : K_IARC id ':' id '->' id K_WHEN condition removeAction? K_CLEAR? ';' ;
  ast::InputArc iarc() {
    ast::InputArc a;
    a.location = at(take());
    a.id = id();
    expect(T::Colon);
    a.mission = id();
    expect(T::Arrow);
    a.transition = id();
    expect(T::When);
    a.condition.location = at(look_);
    if (accept(T::Timer)) {
      a.condition.test = ast::TimerCondition{number()};
      if (look_.type == T::Scope) throw GiveUp{};  // the builder's "no scope" error
    } else if (accept(T::Signal)) {
      a.condition.test = ast::SignalCondition{id()};
      if (look_.type == T::Scope) throw GiveUp{};
    } else {
      ast::StatusCondition test{ir::TaskStatus::Done, ir::Scope::Task};
      switch (take().type) {
        case T::Todo: test.status = ir::TaskStatus::Todo; break;
        case T::Assigned: test.status = ir::TaskStatus::Assigned; break;
        case T::Done: test.status = ir::TaskStatus::Done; break;
        case T::Cancelled: test.status = ir::TaskStatus::Cancelled; break;
        default: throw GiveUp{};
      }
      if (accept(T::Scope)) {
        T scope = take().type;
        if (scope != T::Task && scope != T::Mission) throw GiveUp{};
        test.scope = scope == T::Mission ? ir::Scope::Mission : ir::Scope::Task;
      }
      a.condition.test = test;
    }
    if (accept(T::Remove)) {
      T action = take().type;
      if (action != T::One && action != T::All) throw GiveUp{};
      a.action = action == T::All ? ir::RemoveAction::All : ir::RemoveAction::One;
      a.action_written = true;
    }
    if (accept(T::Clear)) a.clear_signal = true;
    expect(T::Semi);
    return a;
  }

  std::string_view text_;
  Lexer lexer_;
  SourceId file_;
  Tok look_;
};

}  // namespace

std::optional<ast::Document> fast_read(const SourceFile& source, SourceId file, const TextLimits& limits) {
  try {
    return Parser(source.text(), file, limits).document();
  } catch (const GiveUp&) {
    return std::nullopt;
  }
}

}  // namespace csl::frontend::detail
