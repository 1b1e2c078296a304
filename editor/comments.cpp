#include "editor/comments.h"

#include <optional>
#include <set>

namespace csl::editor {
namespace {

using Position = std::pair<std::uint32_t, std::uint32_t>;  // line, column

// What the attachment needs of a text: its comments and the tokens that open, close and
// end elements ('{' '}' ';'). Other tokens are not kept (a 10,000-mission file has two
// million bytes): an anchor starts at the first event after its position, which comes
// before anything that depends on it.
struct Event {
  enum Kind { Open, Close, End, Comment } kind = End;
  Position at;
  std::uint32_t end_line = 0;  // comments: the line of their last character
  bool own_line = false;
  std::string text;
};

std::vector<Event> scan(std::string_view text) {
  std::vector<Event> events;
  std::uint32_t line = 1;
  std::size_t line_start = 0;
  bool line_has_code = false;  // anything but blanks before the position, on this line
  auto column = [&](std::size_t i) { return static_cast<std::uint32_t>(i - line_start + 1); };
  for (std::size_t i = 0; i < text.size();) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      line_start = ++i;
      line_has_code = false;
      continue;
    }
    if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
      ++i;
      continue;
    }
    const Position at{line, column(i)};
    if (c == '/' && i + 1 < text.size() && (text[i + 1] == '/' || text[i + 1] == '*')) {
      Event comment{Event::Comment, at, line, !line_has_code, {}};
      std::size_t end = 0;
      if (text[i + 1] == '/') {
        end = text.find('\n', i);
        if (end == std::string_view::npos) end = text.size();
        comment.text = std::string(text.substr(i, end - i));
        while (!comment.text.empty() && (comment.text.back() == ' ' || comment.text.back() == '\t' ||
                                         comment.text.back() == '\r')) {
          comment.text.pop_back();
        }
      } else {
        end = text.find("*/", i + 2);
        end = end == std::string_view::npos ? text.size() : end + 2;
        comment.text = std::string(text.substr(i, end - i));
        for (std::size_t k = i; k < end; ++k) {
          if (text[k] == '\n') {
            ++line;
            line_start = k + 1;
          }
        }
        comment.end_line = line;
      }
      events.push_back(std::move(comment));
      line_has_code = true;
      i = end;
      continue;
    }
    line_has_code = true;
    if (c == '"') {  // a string: on one line, with backslash escapes
      ++i;
      while (i < text.size() && text[i] != '"' && text[i] != '\n') i += text[i] == '\\' && i + 1 < text.size() ? 2 : 1;
      if (i < text.size() && text[i] == '"') ++i;
      continue;
    }
    if (c == '{' || c == '}' || c == ';') {
      events.push_back({c == '{' ? Event::Open : c == '}' ? Event::Close : Event::End, at, 0, false, {}});
    }
    ++i;
  }
  return events;
}

// Where comments can go: an element, a command or the document, in source order.
struct Anchor {
  Position at;
  bool line_start = true;  // printed at the start of a line (an add's element is not)
  std::size_t line_owner = 0;  // the anchor whose line it is printed on
};

Position position_of(const Location& location) { return {location.line, location.column}; }

class AnchorCollector {
 public:
  std::vector<Anchor> anchors;

  void document(const ast::Document& document) {
    add(document.location(), true);
    if (const auto* mcl = std::get_if<ast::MclDocument>(&document.body)) {
      elements(mcl->elements);
      return;
    }
    for (const ast::Command& command : std::get<ast::RplProgram>(document.body).commands) {
      const std::size_t owner = add(command.location(), true);
      if (const auto* add_command = std::get_if<ast::AddCommand>(&command.action)) {
        inline_element(add_command->element, owner);
      } else if (const auto* update = std::get_if<ast::UpdateCommand>(&command.action)) {
        std::visit([&](const auto& node) { inline_element(ast::Element{node}, owner); }, update->replacement);
      }
    }
  }

 private:
  std::size_t add(const Location& location, bool line_start, std::optional<std::size_t> owner = std::nullopt) {
    anchors.push_back({position_of(location), line_start, owner.value_or(anchors.size())});
    return anchors.size() - 1;
  }
  void elements(const std::vector<ast::Element>& list) {
    for (const ast::Element& e : list) {
      add(e.location(), true);
      if (const auto* mission = std::get_if<ast::Mission>(&e.node)) elements(mission->children);
    }
  }
  void inline_element(const ast::Element& e, std::size_t owner) {
    add(e.location(), false, owner);
    if (const auto* mission = std::get_if<ast::Mission>(&e.node)) elements(mission->children);
  }
};

void append_same_line(std::string& to, const std::string& text) {
  to += to.empty() ? text : " " + text;
}

}  // namespace

std::vector<ScannedComment> scan_comments(std::string_view text) {
  std::vector<ScannedComment> out;
  for (Event& e : scan(text)) {
    if (e.kind == Event::Comment) out.push_back({std::move(e.text), e.at.first, e.at.second, e.own_line});
  }
  return out;
}

AttachedComments::AttachedComments(std::string_view text, const ast::Document& document) {
  AnchorCollector collector;
  collector.document(document);
  std::vector<Anchor>& anchors = collector.anchors;
  // The collector walks the AST in document order, which is source order.
  auto slot = [&](std::size_t anchor) -> frontend::PrintedComments& {
    return by_position_[anchors[anchor].at];
  };

  std::vector<std::string> pending;          // own-line comments waiting for what follows
  std::vector<std::size_t> blocks;           // the anchors whose '{' is open
  // Anchor indexes, or kNone (not std::optional: GCC 12 warns falsely about those here).
  constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  std::size_t in_progress = kNone;   // an anchor whose ';' or '{' has not come yet
  std::size_t last_started = kNone;
  std::size_t just_closed = kNone;   // the block the previous token closed
  std::optional<std::pair<std::string*, std::uint32_t>> previous_comment;  // to join, and its end line
  std::set<const std::string*> ended_by_line_comment;  // end-of-line slots that end in `// ...`
  std::size_t next = 0;

  for (Event& e : scan(text)) {
    while (next < anchors.size() && anchors[next].at <= e.at) {
      if (anchors[next].line_start) {
        for (std::string& c : pending) slot(next).before.push_back(std::move(c));
        pending.clear();
      }
      in_progress = last_started = next++;
      just_closed = kNone;
      previous_comment.reset();
    }
    if (e.kind != Event::Comment) {
      previous_comment.reset();
      switch (e.kind) {
        case Event::Open:
          blocks.push_back(in_progress != kNone ? in_progress : last_started != kNone ? last_started : 0);
          in_progress = kNone;
          just_closed = kNone;
          break;
        case Event::Close:
          if (!blocks.empty()) {
            for (std::string& c : pending) slot(blocks.back()).before_close.push_back(std::move(c));
            pending.clear();
            just_closed = blocks.back();
            blocks.pop_back();
          }
          in_progress = kNone;
          break;
        case Event::End:
          in_progress = kNone;
          just_closed = kNone;
          break;
        case Event::Comment:
          break;
      }
      continue;
    }
    if (previous_comment && previous_comment->second == e.at.first) {
      if (e.text.starts_with("//")) ended_by_line_comment.insert(previous_comment->first);
      append_same_line(*previous_comment->first, e.text);  // `/* a */ // b` stay together
      previous_comment->second = e.end_line;
      continue;
    }
    std::string* stored = nullptr;
    if (e.own_line && in_progress == kNone) {
      pending.push_back(std::move(e.text));
      stored = &pending.back();
    } else if (just_closed != kNone || in_progress != kNone || last_started != kNone) {
      stored = just_closed != kNone ? &slot(just_closed).after_close
                                    : &slot(anchors[in_progress != kNone ? in_progress : last_started].line_owner).after;
      if (ended_by_line_comment.count(stored) != 0) {
        // Nothing can follow a `//` comment on its line: this one gets a line of its own.
        pending.push_back(std::move(e.text));
        stored = &pending.back();
      } else {
        if (e.text.starts_with("//")) ended_by_line_comment.insert(stored);
        append_same_line(*stored, e.text);
      }
    } else {
      pending.push_back(std::move(e.text));  // before the document, on the line of `mcl`
      stored = &pending.back();
    }
    // Joined only with a comment that starts on this one's last line, before any token
    // or other comment can move or grow `pending`.
    previous_comment = std::make_pair(stored, e.end_line);
  }
  if (!anchors.empty()) {
    for (std::string& c : pending) slot(0).after_lines.push_back(std::move(c));
  }
}

const frontend::PrintedComments* AttachedComments::find(const Location& location) const {
  auto it = by_position_.find(position_of(location));
  return it == by_position_.end() ? nullptr : &it->second;
}

}  // namespace csl::editor
