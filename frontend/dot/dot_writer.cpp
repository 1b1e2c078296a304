#include "frontend/dot/dot_writer.h"

#include <fmt/format.h>

#include <map>
#include <vector>

#include "support/numbers.h"
#include "support/xml_text.h"

namespace csl::frontend {
namespace {

// A string as a quoted DOT id.
std::string quoted(std::string_view prefix, std::string_view id) {
  std::string out = "\"";
  out += prefix;
  for (char c : id) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string plain_escape(std::string_view text) {
  std::string out;
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

std::string condition_label(const ast::InputArc& arc) {
  std::string condition;
  if (const auto* s = std::get_if<ast::StatusCondition>(&arc.condition.test)) {
    condition = fmt::format("onStatus={} ({})", ir::to_string(s->status), ir::to_string(s->scope));
  } else if (const auto* t = std::get_if<ast::TimerCondition>(&arc.condition.test)) {
    condition = fmt::format("timer {} s", format_number(t->seconds));
  } else {
    condition = "signal " + std::get<ast::SignalCondition>(arc.condition.test).name.text;
  }
  return fmt::format("{}\\nremove({}){}", condition, ir::to_string(arc.action),
                     arc.clear_signal ? " clear" : "");
}

struct TaskMark {
  std::string id;
  bool token = false;
};

class DotWriter {
 public:
  explicit DotWriter(const ast::MclDocument& document) {
    for (const ast::Element& e : document.elements) {
      if (const auto* t = std::get_if<ast::Token>(&e.node)) {
        tasks_[t->mission.text].push_back({t->task.text, true});
      } else if (const auto* k = std::get_if<ast::Task>(&e.node)) {
        tasks_[k->mission.text].push_back({k->task.text, false});
      }
    }
  }

  std::string write(const ast::MclDocument& document) {
    out_ = "digraph csl {\n  rankdir=LR;\n  node [fontname=\"Helvetica\"];\n"
           "  edge [fontname=\"Helvetica\", fontsize=10];\n";
    for (const ast::Element& e : document.elements) element(e, 1);
    for (const std::string& edge : edges_) out_ += "  " + edge + "\n";
    out_ += "}\n";
    return std::move(out_);
  }

 private:
  void indent(int depth) { out_.append(static_cast<std::size_t>(depth) * 2, ' '); }

  void element(const ast::Element& e, int depth) {
    if (const auto* m = std::get_if<ast::Mission>(&e.node)) {
      mission(*m, depth);
    } else if (const auto* t = std::get_if<ast::Transition>(&e.node)) {
      indent(depth);
      out_ += fmt::format("{} [shape=box, style=filled, fillcolor=black, label=\"\", width=0.1, "
                          "height=0.7, xlabel=\"Transition {}\"];\n",
                          quoted("t:", t->id.text), plain_escape(t->id.text));
    } else if (const auto* a = std::get_if<ast::InputArc>(&e.node)) {
      edges_.push_back(fmt::format("{} -> {} [label=\"{}\"];", quoted("m:", a->mission.text),
                                   quoted("t:", a->transition.text), condition_label(*a)));
    } else if (const auto* o = std::get_if<ast::OutputArc>(&e.node)) {
      edges_.push_back(fmt::format("{} -> {};", quoted("t:", o->transition.text),
                                   quoted("m:", o->mission.text)));
    }
  }

  void mission(const ast::Mission& m, int depth) {
    std::string title = m.name ? fmt::format("Mission {} ({})", m.mid.text, *m.name)
                               : fmt::format("Mission {}", m.mid.text);
    if (!m.is_primitive()) {
      indent(depth);
      out_ += fmt::format("subgraph {} {{\n", quoted("cluster_", m.mid.text));
      indent(depth + 1);
      out_ += fmt::format("label=\"{}\"; style=rounded;\n", plain_escape(title));
      for (const ast::Element& child : m.children) element(child, depth + 1);
      indent(depth);
      out_ += "}\n";
      return;
    }
    std::string rows = fmt::format("<TR><TD><B>{}</B></TD></TR><TR><TD><I>{}</I></TD></TR>",
                                   escape_xml_text(title), ir::to_string(m.primitive->kind()));
    auto it = tasks_.find(m.mid.text);
    if (it != tasks_.end()) {
      for (const TaskMark& task : it->second) {
        rows += fmt::format("<TR><TD ALIGN=\"LEFT\">{} Task {}</TD></TR>",
                            task.token ? "&#9679;" : "&#9675;", escape_xml_text(task.id));
      }
    }
    indent(depth);
    out_ += fmt::format("{} [shape=none, margin=0, label=<<TABLE BORDER=\"1\" CELLBORDER=\"0\" "
                        "CELLSPACING=\"2\">{}</TABLE>>];\n",
                        quoted("m:", m.mid.text), rows);
  }

  std::map<std::string, std::vector<TaskMark>> tasks_;
  std::vector<std::string> edges_;
  std::string out_;
};

}  // namespace

std::string write_dot(const ast::MclDocument& document) {
  return DotWriter(document).write(document);
}

}  // namespace csl::frontend
