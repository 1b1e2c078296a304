#include "runtime/engine/test_ccs_script.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "support/numbers.h"

namespace csl::runtime {
namespace {

struct Word {
  std::string_view text;
  std::uint32_t column = 0;  // 1-based
};

std::vector<Word> split_words(std::string_view line) {
  std::vector<Word> words;
  std::size_t i = 0;
  while (i < line.size()) {
    if (line[i] == '#') break;
    if (line[i] == ' ' || line[i] == '\t' || line[i] == '\r') {
      ++i;
      continue;
    }
    std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r' &&
           line[i] != '#') {
      ++i;
    }
    words.push_back({line.substr(start, i - start), static_cast<std::uint32_t>(start + 1)});
  }
  return words;
}

class LineParser {
 public:
  LineParser(SourceId file, std::uint32_t line, std::vector<Word> words, Diagnostics& diags)
      : file_(file), line_(line), words_(std::move(words)), diags_(diags) {}

  bool parse(TestCcsScript& script) {
    if (words_.empty()) return true;
    if (words_[0].text == "at") return parse_at(script);
    if (words_[0].text == "rule") return parse_rule(script);
    return fail(0, "expected 'at' or 'rule', found '" + std::string(words_[0].text) + "'");
  }

 private:
  Location where(std::size_t i) const {
    std::uint32_t column = i < words_.size() ? words_[i].column : 1;
    return {file_, line_, column};
  }
  bool fail(std::size_t i, std::string message) {
    diags_.error(where(i), std::move(message));
    return false;
  }
  std::optional<double> number(std::size_t i, const char* what) {
    if (i >= words_.size()) {
      fail(i, std::string("expected ") + what);
      return std::nullopt;
    }
    auto value = parse_number(words_[i].text);
    if (!value || *value < 0) {
      fail(i, std::string("expected ") + what + " (a number >= 0), found '" +
                  std::string(words_[i].text) + "'");
      return std::nullopt;
    }
    return value;
  }
  bool word(std::size_t i, const char* what, std::string& out) {
    if (i >= words_.size()) return fail(i, std::string("expected ") + what);
    out = std::string(words_[i].text);
    return true;
  }
  bool keyword(std::size_t i, std::string_view expected) {
    if (i < words_.size() && words_[i].text == expected) return true;
    return fail(i, "expected '" + std::string(expected) + "'");
  }
  bool at_end(std::size_t i) {
    if (i >= words_.size()) return true;
    return fail(i, "unexpected '" + std::string(words_[i].text) + "'");
  }

  bool parse_at(TestCcsScript& script) {
    ScriptEvent event;
    event.location = where(0);
    auto time = number(1, "a time");
    if (!time) return false;
    event.time = *time;
    std::string verb;
    if (!word(2, "assign, done or todo", verb)) return false;
    std::size_t next = 0;
    if (verb == "assign") {
      event.status = ir::TaskStatus::Assigned;
      if (!word(3, "a task id", event.task) || !word(4, "an agent id", event.agent)) return false;
      next = 5;
      while (next < words_.size()) {
        if (words_[next].text == "step") {
          auto step = number(next + 1, "a step");
          if (!step) return false;
          // A plan position is an int: a larger or fractional number cannot be converted.
          if (*step > std::numeric_limits<int>::max() || *step != std::floor(*step)) {
            return fail(next + 1, "expected a step (a whole number from 0 to " +
                                      std::to_string(std::numeric_limits<int>::max()) + "), found '" +
                                      std::string(words_[next + 1].text) + "'");
          }
          event.step = static_cast<int>(*step);
        } else if (words_[next].text == "cost") {
          auto cost = number(next + 1, "a cost");
          if (!cost) return false;
          event.cost = *cost;
        } else {
          return fail(next, "expected 'step' or 'cost'");
        }
        next += 2;
      }
    } else if (verb == "done" || verb == "todo") {
      event.status = verb == "done" ? ir::TaskStatus::Done : ir::TaskStatus::Todo;
      if (!word(3, "a task id", event.task)) return false;
      next = 4;
    } else {
      return fail(2, "expected assign, done or todo, found '" + verb + "'");
    }
    if (!at_end(next)) return false;
    script.events.push_back(std::move(event));
    return true;
  }

  bool parse_rule(TestCcsScript& script) {
    std::string verb;
    if (!word(1, "assign or done", verb)) return false;
    if (verb == "assign") {
      std::string agent;
      if (!word(2, "an agent id", agent) || !keyword(3, "after")) return false;
      auto delay = number(4, "a delay");
      if (!delay || !at_end(5)) return false;
      script.rule_agent = agent;
      script.rule_assign_after = *delay;
      return true;
    }
    if (verb == "done") {
      if (!keyword(2, "after")) return false;
      auto delay = number(3, "a delay");
      if (!delay || !at_end(4)) return false;
      script.rule_done_after = *delay;
      return true;
    }
    return fail(1, "expected assign or done, found '" + verb + "'");
  }

  SourceId file_;
  std::uint32_t line_;
  std::vector<Word> words_;
  Diagnostics& diags_;
};

}  // namespace

std::optional<TestCcsScript> parse_test_ccs_script(const SourceManager& sources, SourceId file,
                                                   Diagnostics& diags) {
  const SourceFile& source = sources.file(file);
  TestCcsScript script;
  bool ok = true;
  for (std::uint32_t line = 1; line <= source.line_count(); ++line) {
    LineParser parser(file, line, split_words(source.line(line)), diags);
    ok = parser.parse(script) && ok;
  }
  if (!ok) return std::nullopt;
  std::stable_sort(script.events.begin(), script.events.end(),
                   [](const ScriptEvent& a, const ScriptEvent& b) { return a.time < b.time; });
  return script;
}

}  // namespace csl::runtime
