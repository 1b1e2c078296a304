#include "frontend/text/detail/ast_builder.h"

#include <fmt/format.h>

#include "frontend/text/detail/lexical.h"
#include "support/numbers.h"

namespace csl::frontend::detail {
namespace {

using P = grammar::CSLParser;
using antlr4::Token;

// A token that ANTLR's recovery conjured up ("<missing ';'>") is not in the input.
bool real(const Token* t) { return t != nullptr && t->getTokenIndex() != INVALID_INDEX; }

class Builder {
 public:
  explicit Builder(ErrorSink& sink) : sink_(sink) {}

  std::optional<ast::Document> document(P::DocumentContext* c) {
    if (c == nullptr) return std::nullopt;
    if (c->mcl() != nullptr) {
      ast::MclDocument mcl;
      mcl.location = at(c->mcl()->getStart());
      for (auto* e : c->mcl()->element()) append(mcl.elements, element(e, nullptr));
      return ast::Document{std::move(mcl)};
    }
    if (c->rpl() != nullptr) {
      ast::RplProgram rpl;
      rpl.location = at(c->rpl()->getStart());
      for (auto* command : c->rpl()->command()) {
        if (auto built = this->command(command)) rpl.commands.push_back(std::move(*built));
      }
      return ast::Document{std::move(rpl)};
    }
    return std::nullopt;
  }

 private:
  Location at(const Token* t) const {
    if (!real(t)) return Location{sink_.file(), 0, 0};
    return sink_.at(t->getLine(), t->getCharPositionInLine());
  }
  Location at(antlr4::ParserRuleContext* c) const { return at(c->getStart()); }

  static void append(std::vector<ast::Element>& out, std::optional<ast::Element> e) {
    if (e) out.push_back(std::move(*e));
  }

  // ---- words -----------------------------------------------------------------------

  std::optional<std::string> quoted(P::QuotedContext* c) {
    if (c == nullptr || c->exception != nullptr || !real(c->getStart())) return std::nullopt;
    const Token* t = c->getStart();
    std::string text = t->getText();
    bool closed = t->getType() == P::STRING;
    std::string_view inside(text);
    inside.remove_prefix(1);
    if (closed && !inside.empty()) inside.remove_suffix(1);
    Unquoted u = unquote(inside);
    if (u.error) {
      sink_.error(sink_.at(t->getLine(), t->getCharPositionInLine() + 1 + u.error_offset), *u.error);
      return std::nullopt;
    }
    return std::move(u.text);
  }

  std::optional<ast::Ref> id(P::IdContext* c) {
    if (c == nullptr || c->exception != nullptr || c->children.empty()) return std::nullopt;
    ast::Ref ref;
    if (c->quoted() != nullptr) {
      auto text = quoted(c->quoted());
      if (!text) return std::nullopt;
      ref.text = std::move(*text);
      ref.location = at(c->quoted()->getStart());
      return ref;
    }
    antlr4::tree::TerminalNode* word = c->NUMBER() != nullptr ? c->NUMBER() : c->IDENT();
    if (word == nullptr || !real(word->getSymbol())) return std::nullopt;
    ref.text = word->getText();
    ref.location = at(word->getSymbol());
    return ref;
  }

  std::optional<double> number(P::NumberContext* c) {
    if (c == nullptr || c->exception != nullptr || c->NUMBER() == nullptr) return std::nullopt;
    const Token* t = c->NUMBER()->getSymbol();
    if (!real(t)) return std::nullopt;
    std::string text = t->getText();
    std::optional<double> value = parse_number(text);
    if (!value) sink_.error(at(t), fmt::format("number out of range: {}", text));
    return value;
  }

  // ---- MCL elements ----------------------------------------------------------------

  // `composite`: the composite mission the element is written in (nullptr elsewhere).
  std::optional<ast::Element> element(P::ElementContext* c, const ast::Mission* composite) {
    if (c == nullptr) return std::nullopt;
    if (c->mission() != nullptr) return wrap(mission(c->mission()));
    if (c->transition() != nullptr) return wrap(transition(c->transition()));
    if (c->iarc() != nullptr) return wrap(iarc(c->iarc()));
    if (c->oarc() != nullptr) return wrap(oarc(c->oarc()));
    if (c->tokenElement() != nullptr) {
      auto token = pair<ast::Token>(c->tokenElement()->id(0), c->tokenElement()->id(1), c->tokenElement());
      if (token && composite != nullptr) return misplaced("token", token->task, *composite);
      return wrap(std::move(token));
    }
    if (c->taskElement() != nullptr) {
      auto task = pair<ast::Task>(c->taskElement()->id(0), c->taskElement()->id(1), c->taskElement());
      if (task && composite != nullptr) return misplaced("task", task->task, *composite);
      return wrap(std::move(task));
    }
    return std::nullopt;
  }

  template <typename T>
  static std::optional<ast::Element> wrap(std::optional<T> node) {
    if (!node) return std::nullopt;
    return ast::Element{std::move(*node)};
  }

  std::optional<ast::Element> misplaced(std::string_view what, const ast::Ref& task, const ast::Mission& composite) {
    sink_.error(task.location, fmt::format("{} {} cannot be inside composite mission {}: tokens and tasks "
                                           "belong at the top level of 'mcl' (or in an RPL 'add')",
                                           what, format_id(task.text), format_id(composite.mid.text)));
    return std::nullopt;
  }

  std::optional<ast::Mission> mission(P::MissionContext* c) {
    auto mid = id(c->id());
    P::MissionBodyContext* body = c->missionBody();
    if (!mid || body == nullptr) return std::nullopt;
    ast::Mission m;
    m.mid = std::move(*mid);
    m.location = at(c);
    if (c->name != nullptr) {
      auto name = quoted(c->name);
      if (!name) return std::nullopt;
      m.name = std::move(*name);
    }
    if (body->primitive() != nullptr) {
      auto p = primitive(body->primitive(), m);
      if (!p) return std::nullopt;
      m.primitive = std::move(*p);
    } else if (body->LBRACE() == nullptr) {
      return std::nullopt;  // neither form: a syntax error was reported
    } else {
      for (auto* e : body->element()) append(m.children, element(e, &m));
    }
    return m;
  }

  std::optional<ast::Primitive> primitive(P::PrimitiveContext* c, const ast::Mission& owner) {
    P::PrimitiveKindContext* kind = c->primitiveKind();
    if (kind == nullptr || kind->children.size() != 2) return std::nullopt;
    ast::Primitive p;
    p.location = at(c);
    const std::size_t first = kind->getStart()->getType();
    const std::size_t second = kind->getStop() != nullptr ? kind->getStop()->getType() : 0;
    p.behavior = (first == P::K_VISIT || first == P::K_SWEEP) ? ir::Behavior::Travel : ir::Behavior::Track;
    p.dimension = second == P::K_POINT ? 0 : second == P::K_LINE ? 1 : 2;
    bool ok = true;
    if (c->K_AT() != nullptr) {
      auto name = id(c->id());
      if (!name) return std::nullopt;
      p.at_signal = std::move(*name);
    }
    for (auto* pc : c->point()) {
      auto pt = point(pc);
      if (pt) p.points.push_back(*pt);
      else ok = false;
    }
    bool has_reference = false;
    for (auto* o : c->primitiveOption()) {
      const Token* word = o->getStart();
      auto twice = [&](std::string_view option) {
        sink_.error(at(word), fmt::format("{} given twice for mission {}", option, format_id(owner.mid.text)));
        ok = false;
      };
      if (o->K_RADIUS() != nullptr) {
        if (p.radius) twice("radius");
        auto value = number(o->number());
        if (value) p.radius = value; else ok = false;
      } else if (o->K_WIDTH() != nullptr) {
        if (p.width) twice("width");
        auto value = number(o->number());
        if (value) p.width = value; else ok = false;
      } else if (o->K_REFERENCE() != nullptr) {
        if (has_reference) twice("reference");
        has_reference = true;
        auto frame = id(o->id());
        if (!frame) { ok = false; continue; }
        if (frame->text != "INERTIAL") {
          sink_.error(frame->location, fmt::format("unknown reference frame {}: the only reference frame is INERTIAL",
                                                   format_id(frame->text)));
          ok = false;
        }
      }
    }
    if (!ok) return std::nullopt;
    return p;
  }

  std::optional<ast::Point> point(P::PointContext* c) {
    auto numbers = c->number();
    if (numbers.size() < 2) return std::nullopt;
    auto lat = number(numbers[0]);
    auto lon = number(numbers[1]);
    ast::Point pt;
    pt.location = at(c);
    if (!lat || !lon) return std::nullopt;
    pt.lat = *lat;
    pt.lon = *lon;
    if (c->K_ALT() != nullptr) {
      if (numbers.size() < 3) return std::nullopt;
      auto alt = number(numbers[2]);
      if (!alt) return std::nullopt;
      pt.alt = alt;
    }
    return pt;
  }

  std::optional<ast::Transition> transition(P::TransitionContext* c) {
    auto tid = id(c->id());
    if (!tid) return std::nullopt;
    return ast::Transition{std::move(*tid), at(c)};
  }

  std::optional<ast::InputArc> iarc(P::IarcContext* c) {
    auto ids = c->id();
    if (ids.size() != 3 || c->condition() == nullptr) return std::nullopt;
    auto aid = id(ids[0]);
    auto mission = id(ids[1]);
    auto transition = id(ids[2]);
    auto condition = this->condition(c->condition());
    if (!aid || !mission || !transition || !condition) return std::nullopt;
    ast::InputArc a;
    a.id = std::move(*aid);
    a.mission = std::move(*mission);
    a.transition = std::move(*transition);
    a.condition = std::move(*condition);
    a.location = at(c);
    if (P::RemoveActionContext* action = c->removeAction(); action != nullptr) {
      if (action->K_ALL() == nullptr && action->K_ONE() == nullptr) return std::nullopt;
      a.action = action->K_ALL() != nullptr ? ir::RemoveAction::All : ir::RemoveAction::One;
      a.action_written = true;
    }
    a.clear_signal = c->K_CLEAR() != nullptr;
    return a;
  }

  std::optional<ast::Condition> condition(P::ConditionContext* c) {
    ast::Condition condition;
    condition.location = at(c);
    if (c->K_TIMER() != nullptr) {
      auto seconds = number(c->number());
      if (c->K_SCOPE() != nullptr) {
        sink_.error(at(c->K_SCOPE()->getSymbol()),
                    "a timer condition has no scope: scope applies to status conditions only");
        return std::nullopt;
      }
      if (!seconds) return std::nullopt;
      condition.test = ast::TimerCondition{*seconds};
      return condition;
    }
    if (c->K_SIGNAL() != nullptr) {
      auto name = id(c->id());
      if (c->K_SCOPE() != nullptr) {
        sink_.error(at(c->K_SCOPE()->getSymbol()),
                    "a signal condition has no scope: scope applies to status conditions only");
        return std::nullopt;
      }
      if (!name) return std::nullopt;
      condition.test = ast::SignalCondition{std::move(*name)};
      return condition;
    }
    P::TaskStatusContext* status = c->taskStatus();
    if (status == nullptr || !real(status->getStart())) return std::nullopt;
    auto parsed = ir::parse_task_status(status->getStart()->getText());
    if (!parsed) return std::nullopt;
    ast::StatusCondition test{*parsed, ir::Scope::Task};
    if (c->K_SCOPE() != nullptr) {
      if (c->scope() == nullptr || !real(c->scope()->getStart())) return std::nullopt;
      test.scope = c->scope()->K_MISSION() != nullptr ? ir::Scope::Mission : ir::Scope::Task;
    }
    condition.test = test;
    return condition;
  }

  std::optional<ast::OutputArc> oarc(P::OarcContext* c) {
    auto ids = c->id();
    if (ids.size() != 3) return std::nullopt;
    auto aid = id(ids[0]);
    auto transition = id(ids[1]);
    auto mission = id(ids[2]);
    if (!aid || !transition || !mission) return std::nullopt;
    return ast::OutputArc{std::move(*aid), std::move(*transition), std::move(*mission), at(c)};
  }

  // TOKEN and TASK: `token TASK in MISSION;`.
  template <typename T>
  std::optional<T> pair(P::IdContext* task_id, P::IdContext* mission_id, antlr4::ParserRuleContext* c) {
    auto task = id(task_id);
    auto mission = id(mission_id);
    if (!task || !mission) return std::nullopt;
    return T{std::move(*mission), std::move(*task), at(c)};
  }

  // ---- RPL commands ----------------------------------------------------------------

  std::optional<ast::Command> command(P::CommandContext* c) {
    if (c->addCommand() != nullptr) return add(c->addCommand());
    if (c->deleteCommand() != nullptr) return remove(c->deleteCommand());
    if (c->updateCommand() != nullptr) return update(c->updateCommand());
    return std::nullopt;
  }

  std::optional<ast::Command> add(P::AddCommandContext* c) {
    ast::AddCommand command;
    command.location = at(c);
    if (c->K_INTO() != nullptr) {
      auto parent = id(c->id());
      if (!parent) return std::nullopt;
      command.parent = std::move(*parent);
    }
    auto e = element(c->element(), nullptr);
    if (!e) return std::nullopt;
    command.element = std::move(*e);
    return ast::Command{std::move(command)};
  }

  std::optional<ast::Command> remove(P::DeleteCommandContext* c) {
    auto target = id(c->id());
    if (!target) return std::nullopt;
    ast::DeleteCommand command{std::move(*target), std::nullopt, at(c)};
    if (P::ElementKindContext* kind = c->elementKind(); kind != nullptr) {
      if (!real(kind->getStart())) return std::nullopt;
      switch (kind->getStart()->getType()) {
        case P::K_MISSION: command.kind = ir::ElementKind::Mission; break;
        case P::K_TRANSITION: command.kind = ir::ElementKind::Transition; break;
        case P::K_IARC: command.kind = ir::ElementKind::InputArc; break;
        case P::K_OARC: command.kind = ir::ElementKind::OutputArc; break;
        case P::K_TOKEN: command.kind = ir::ElementKind::Token; break;
        case P::K_TASK: command.kind = ir::ElementKind::Task; break;
        default: return std::nullopt;
      }
    }
    return ast::Command{std::move(command)};
  }

  std::optional<ast::Command> update(P::UpdateCommandContext* c) {
    P::ElementContext* e = c->element();
    if (e == nullptr) return std::nullopt;
    auto refuse = [&](const std::string& what) -> std::optional<ast::Command> {
      sink_.error(at(e), fmt::format("cannot update {}: only primitive missions and input arcs can be "
                                     "updated; use delete then add", what));
      return std::nullopt;
    };
    auto word = [](std::string_view kind, P::IdContext* i) {
      return i != nullptr ? fmt::format("{} {}", kind, i->getText()) : std::string(kind);
    };
    if (e->transition() != nullptr) return refuse(word("transition", e->transition()->id()));
    if (e->oarc() != nullptr) return refuse(word("oarc", e->oarc()->id(0)));
    if (e->tokenElement() != nullptr) return refuse(word("token", e->tokenElement()->id(0)));
    if (e->taskElement() != nullptr) return refuse(word("task", e->taskElement()->id(0)));
    ast::UpdateCommand command;
    command.location = at(c);
    if (e->mission() != nullptr) {
      auto m = mission(e->mission());
      if (!m) return std::nullopt;
      if (!m->is_primitive()) return refuse(fmt::format("composite mission {}", format_id(m->mid.text)));
      command.target = m->mid;
      command.replacement = std::move(*m);
    } else if (e->iarc() != nullptr) {
      auto a = iarc(e->iarc());
      if (!a) return std::nullopt;
      command.target = a->id;
      command.replacement = std::move(*a);
    } else {
      return std::nullopt;
    }
    return ast::Command{std::move(command)};
  }

  ErrorSink& sink_;
};

}  // namespace

std::optional<ast::Document> build_document(grammar::CSLParser::DocumentContext* tree, ErrorSink& sink) {
  return Builder(sink).document(tree);
}

}  // namespace csl::frontend::detail
