#include "ir/net_builder.h"

#include "support/numbers.h"

#include <algorithm>
#include <bit>
#include <string>
#include <string_view>
#include <utility>

#include "ir/checker_messages.h"
#include "ir/net_limits.h"
#include "ir/primitive_check.h"

namespace csl::ir {
namespace {

// A reference resolved either to a batch declaration or to a live Net entity.
struct Target {
  ElementKind kind = ElementKind::Mission;
  std::int32_t decl = -1;   // batch
  std::int32_t index = -1;  // net
  bool primitive = false;
  bool found = false;
};

// The batch's declared ids -> their declaration: open addressing over pointers to the
// ids in the AST (which outlives the Builder), so an entry is 16 bytes in one array, not
// a node with a copy of the string (a 100,000-mission controller declares 400,000 ids).
class DeclIndex {
 public:
  void reserve(std::size_t n) {
    if (n * 2 > slots_.size()) rehash(std::bit_ceil(std::max<std::size_t>(16, n * 2)));
  }
  // The declaration already holding `id`, or -1 after recording `index` for it.
  std::int32_t try_emplace(const std::string& id, std::int32_t index) {
    if ((used_ + 1) * 2 > slots_.size()) rehash(std::max<std::size_t>(16, slots_.size() * 2));
    const std::uint32_t hash = hash_of(id);
    std::size_t tombstone = kNone;
    for (std::size_t i = hash & mask_;; i = (i + 1) & mask_) {
      Slot& slot = slots_[i];
      if (slot.index == kEmpty) {
        Slot& target = tombstone != kNone ? slots_[tombstone] : slot;
        if (tombstone == kNone) ++used_;
        target = Slot{&id, hash, index};
        return -1;
      }
      if (slot.index == kErased) {
        if (tombstone == kNone) tombstone = i;
      } else if (slot.hash == hash && *slot.id == id) {
        return slot.index;
      }
    }
  }
  [[nodiscard]] std::int32_t find(std::string_view id) const {
    if (slots_.empty()) return -1;
    const std::uint32_t hash = hash_of(id);
    for (std::size_t i = hash & mask_;; i = (i + 1) & mask_) {
      const Slot& slot = slots_[i];
      if (slot.index == kEmpty) return -1;
      if (slot.index != kErased && slot.hash == hash && *slot.id == id) return slot.index;
    }
  }
  void erase(std::string_view id) {
    if (slots_.empty()) return;
    const std::uint32_t hash = hash_of(id);
    for (std::size_t i = hash & mask_;; i = (i + 1) & mask_) {
      Slot& slot = slots_[i];
      if (slot.index == kEmpty) return;
      if (slot.index != kErased && slot.hash == hash && *slot.id == id) {
        slot.index = kErased;
        return;
      }
    }
  }
  // Calls f(id, index) for every entry (in no particular order).
  template <class F>
  void for_each(F&& f) const {
    for (const Slot& slot : slots_) {
      if (slot.index >= 0) f(*slot.id, slot.index);
    }
  }

 private:
  static constexpr std::int32_t kEmpty = -1;
  static constexpr std::int32_t kErased = -2;
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  struct Slot {
    const std::string* id = nullptr;
    std::uint32_t hash = 0;
    std::int32_t index = kEmpty;
  };
  static std::uint32_t hash_of(std::string_view id) {
    return static_cast<std::uint32_t>(std::hash<std::string_view>{}(id));
  }
  void rehash(std::size_t size) {
    std::vector<Slot> old = std::exchange(slots_, std::vector<Slot>(size));
    mask_ = size - 1;
    used_ = 0;
    for (const Slot& slot : old) {
      if (slot.index < 0) continue;
      std::size_t i = slot.hash & mask_;
      while (slots_[i].index != kEmpty) i = (i + 1) & mask_;
      slots_[i] = slot;
      ++used_;
    }
  }
  std::vector<Slot> slots_;
  std::size_t mask_ = 0;
  std::size_t used_ = 0;  // slots not empty (entries and tombstones)
};

// One declaration of the batch, in canonical order.
struct Decl {
  ElementKind kind;
  const ast::Element* element;
  std::int32_t scope;  // index of the enclosing composite's Decl; -1: the target scope
  std::int32_t added = -1;  // the entity's index once added
  std::size_t depth = 0;    // missions: mission_depth once added
  Target mission;           // arcs: what their references resolved to (resolve())
  Target transition;
};


class Builder {
 public:
  // allow_unknown: references that the batch does not declare are not errors (the
  // standalone check of an RPL ADD, which cannot see the controller).
  // syntax: the words of the messages (checker_messages.h). scope_depth: the
  // mission_depth of the scope the batch is added to (a lower bound when allow_unknown).
  Builder(Net& net, Diagnostics& diags, ast::Syntax syntax, std::size_t scope_depth,
          std::size_t max_depth, bool allow_unknown = false)
      : net_(net), diags_(diags), syntax_(syntax), words_(syntax), allow_unknown_(allow_unknown),
        scope_depth_(scope_depth), max_depth_(max_depth) {}

  // Sizes the tables for a batch (one allocation each instead of growing).
  void reserve(std::span<const ast::Element* const> elements) {
    std::size_t n = 0;
    for (const ast::Element* e : elements) n += count(*e);
    decls_.reserve(n);
    by_id_.reserve(n);
  }

  void collect(std::span<const ast::Element* const> elements, std::int32_t scope,
               const ast::Mission* owner) {
    // Canonical order: transitions, input arcs, output arcs, then missions (recursively).
    for (ElementKind pass : {ElementKind::Transition, ElementKind::InputArc,
                             ElementKind::OutputArc, ElementKind::Mission}) {
      for (const ast::Element* e : elements) {
        if (e->kind() == pass) declare(*e, scope);
      }
    }
    for (const ast::Element* e : elements) {
      if (e->kind() == ElementKind::Token || e->kind() == ElementKind::Task) {
        std::string where = owner ? "inside " + kind_name(ElementKind::Mission) + " '" + owner->mid.text + "'" : "here";
        diags_.error(e->location(), kind_name(e->kind()) + " '" + e->id().text + "' is not allowed " + where +
                                        words_.either("; TOKEN and TASK belong at the top level of MCL",
                                                      "; tokens and tasks belong at the top level of 'mcl' "
                                                      "(or in an RPL 'add')"));
      }
    }
  }

  void resolve() {
    for (Decl& d : decls_) {
      if (d.kind == ElementKind::InputArc) {
        const auto& arc = std::get<ast::InputArc>(d.element->node);
        d.mission = resolve_mission(arc.mission, ElementKind::InputArc, arc.id.text);
        d.transition = resolve_transition(arc.transition, ElementKind::InputArc, arc.id.text);
      } else if (d.kind == ElementKind::OutputArc) {
        const auto& arc = std::get<ast::OutputArc>(d.element->node);
        d.transition = resolve_transition(arc.transition, ElementKind::OutputArc, arc.id.text);
        d.mission = resolve_mission(arc.mission, ElementKind::OutputArc, arc.id.text);
      }
    }
  }

  AddedEntities add(MissionId scope, double since) {
    AddedEntities out;
    std::size_t per_kind[4] = {0, 0, 0, 0};
    for (const Decl& d : decls_) ++per_kind[static_cast<std::size_t>(d.kind)];
    net_.reserve(per_kind[0], per_kind[1], per_kind[2], per_kind[3]);
    out.order.reserve(decls_.size());
    out.missions.reserve(per_kind[0]);
    out.transitions.reserve(per_kind[1]);
    out.input_arcs.reserve(per_kind[2]);
    out.output_arcs.reserve(per_kind[3]);
    auto scope_of = [&](const Decl& d) {
      return d.scope < 0 ? scope : MissionId(decls_[d.scope].added);
    };
    for (Decl& d : decls_) {
      if (d.kind != ElementKind::Mission) continue;
      const auto& m = std::get<ast::Mission>(d.element->node);
      MissionId id = net_.add_mission(scope_of(d), m.mid.text, m.name, m.primitive, m.location);
      d.added = id.index;
      out.missions.push_back(id);
      out.order.push_back(ElementKind::Mission);
    }
    for (Decl& d : decls_) {
      if (d.kind != ElementKind::Transition) continue;
      const auto& t = std::get<ast::Transition>(d.element->node);
      TransitionId id = net_.add_transition(scope_of(d), t.id.text, t.location);
      d.added = id.index;
      out.transitions.push_back(id);
      out.order.push_back(ElementKind::Transition);
    }
    for (Decl& d : decls_) {
      if (d.kind != ElementKind::InputArc) continue;
      const auto& a = std::get<ast::InputArc>(d.element->node);
      InputArcId id = net_.add_input_arc(scope_of(d), a.id.text, MissionId(index_of(d.mission)),
                                         TransitionId(index_of(d.transition)), a.condition,
                                         a.action, a.action_written, a.location, since,
                                         a.clear_signal);
      d.added = id.index;
      out.input_arcs.push_back(id);
      out.order.push_back(ElementKind::InputArc);
    }
    for (Decl& d : decls_) {
      if (d.kind != ElementKind::OutputArc) continue;
      const auto& a = std::get<ast::OutputArc>(d.element->node);
      OutputArcId id = net_.add_output_arc(scope_of(d), a.id.text,
                                           TransitionId(index_of(d.transition)),
                                           MissionId(index_of(d.mission)), a.location);
      d.added = id.index;
      out.output_arcs.push_back(id);
      out.order.push_back(ElementKind::OutputArc);
    }
    return out;
  }

 private:
  // "MISSION" ... "TASK" in XML, "mission" ... "task" in the text syntax.
  [[nodiscard]] std::string kind_name(ElementKind k) const { return words_.element(k); }

  static std::size_t count(const ast::Element& e) {
    std::size_t n = 1;
    if (const auto* m = std::get_if<ast::Mission>(&e.node)) {
      for (const ast::Element& c : m->children) n += count(c);
    }
    return n;
  }

  void declare(const ast::Element& e, std::int32_t scope) {
    const ast::Ref& id = e.id();
    claim_id(e, id, static_cast<std::int32_t>(decls_.size()));
    const std::size_t depth = (scope < 0 ? scope_depth_ : decls_[scope].depth) + 1;
    decls_.push_back(Decl{e.kind(), &e, scope, -1, depth, {}, {}});
    std::int32_t self = static_cast<std::int32_t>(decls_.size() - 1);
    if (const auto* m = std::get_if<ast::Mission>(&e.node)) {
      if (depth > max_depth_) {
        // Once per batch: what is below the first too-deep mission is deeper still.
        if (!too_deep_reported_) {
          diags_.error(m->location, "MISSION '" + m->mid.text + "' would be nested " +
                                        (allow_unknown_ ? "at least " : "") + std::to_string(depth) +
                                        " levels deep; missions nest at most " +
                                        std::to_string(max_depth_) + " levels (--max-depth)");
          too_deep_reported_ = true;
        }
        return;
      }
      if (m->primitive) {
        check_primitive(*m->primitive, m->mid.text, diags_, syntax_);
        if (!m->children.empty()) {
          diags_.error(m->location,
                       words_.text() ? "mission '" + m->mid.text + "' has a primitive and also child elements; "
                                           "a mission is either primitive ('= PRIMITIVE;') or composite ('{ ... }')"
                                     : "MISSION '" + m->mid.text + "' has a " +
                                           std::string(to_string(m->primitive->behavior)) +
                                           " and also child elements; a mission is either "
                                           "primitive (one TRAVEL or TRACK) or composite");
        }
      } else {
        std::vector<const ast::Element*> children;
        children.reserve(m->children.size());
        for (const ast::Element& c : m->children) children.push_back(&c);
        collect(children, self, m);
      }
    } else if (const auto* a = std::get_if<ast::InputArc>(&e.node)) {
      if (const auto* t = std::get_if<ast::TimerCondition>(&a->condition.test)) {
        if (!(t->seconds > 0)) {
          diags_.error(a->condition.location, kind_name(ElementKind::InputArc) + " '" + a->id.text +
                                                  "': the timer must be a positive number of "
                                                  "seconds, not " + format_number(t->seconds));
        }
      }
    }
  }

  // Registers the id for the declaration `index`; false when it is already taken
  // (reported). One probe of the table: the common case is a fresh id.
  bool claim_id(const ast::Element& e, const ast::Ref& id, std::int32_t index) {
    const std::int32_t taken = by_id_.try_emplace(id.text, index);
    if (taken >= 0) {
      // Declarations are visited in canonical order; report at the later one in the text.
      const ast::Element* first = decls_[taken].element;
      const ast::Element* second = &e;
      if (location_less(second->location(), first->location())) std::swap(first, second);
      const ast::Ref& at = second->id();
      Diagnostic& d = diags_.error(at.location.known() ? at.location : second->location(),
                                   "duplicate id '" + id.text + "': already used by " +
                                       kind_name(first->kind()) + " at " + describe(first->location()));
      d.notes.push_back(DiagnosticNote{first->location(), "'" + id.text + "' first declared here"});
      return false;
    }
    if (auto ref = net_empty_ ? std::nullopt : net_.find(id.text)) {
      by_id_.erase(id.text);
      Location first = entity_location(*ref);
      Diagnostic& d = diags_.error(id.location.known() ? id.location : e.location(),
                                   "duplicate id '" + id.text + "': already used by " +
                                       kind_name(ref->kind) + " at " + describe(first) +
                                       " in the controller");
      d.notes.push_back(DiagnosticNote{first, "'" + id.text + "' declared here"});
      return false;
    }
    return true;
  }

  Location entity_location(ElementRef ref) const {
    switch (ref.kind) {
      case ElementKind::Mission: return net_.mission(ref.mission()).location;
      case ElementKind::Transition: return net_.transition(ref.transition()).location;
      case ElementKind::InputArc: return net_.input_arc(ref.input_arc()).location;
      case ElementKind::OutputArc: return net_.output_arc(ref.output_arc()).location;
      case ElementKind::Token:
      case ElementKind::Task: break;
    }
    return Location{};
  }

  Target lookup(const std::string& id) const {
    Target t;
    if (const std::int32_t found = by_id_.find(id); found >= 0) {
      const Decl& d = decls_[found];
      t.kind = d.kind;
      t.decl = found;
      t.found = true;
      if (d.kind == ElementKind::Mission) t.primitive = std::get<ast::Mission>(d.element->node).is_primitive();
      return t;
    }
    if (auto ref = net_.find(id)) {
      t.kind = ref->kind;
      t.index = ref->index;
      t.found = true;
      if (ref->kind == ElementKind::Mission) t.primitive = net_.mission(ref->mission()).is_primitive();
    }
    return t;
  }

  // After add(): the Net index of a resolved reference.
  std::int32_t index_of(const Target& t) const { return t.decl >= 0 ? decls_[t.decl].added : t.index; }

  std::vector<std::string> candidates(ElementKind kind, bool primitive_only) const {
    std::vector<std::string> out;
    by_id_.for_each([&](const std::string& id, std::int32_t index) {
      const Decl& d = decls_[index];
      if (d.kind != kind) return;
      if (primitive_only && !std::get<ast::Mission>(d.element->node).is_primitive()) return;
      out.emplace_back(id);
    });
    for (std::string& id : net_.ids_of(kind)) {
      if (primitive_only && !net_.mission(net_.find_mission(id)).is_primitive()) continue;
      out.push_back(std::move(id));
    }
    std::sort(out.begin(), out.end(), [](const std::string& a, const std::string& b) { return natural_less(a, b); });
    return out;
  }

  // The reference's target (reported when it is not a primitive mission).
  Target resolve_mission(const ast::Ref& ref, ElementKind arc_kind, const std::string& arc_id) {
    Target t = lookup(ref.text);
    if (t.found && t.kind == ElementKind::Mission && t.primitive) return t;  // the common case
    std::string arc = kind_name(arc_kind) + " '" + arc_id + "'";
    if (!t.found) {
      if (allow_unknown_) return t;
      diags_.error(ref.location, "unknown mission '" + ref.text + "' in " + arc +
                                     known_ids_hint("primitive missions", ref.text,
                                                    candidates(ElementKind::Mission, true)));
    } else if (t.kind != ElementKind::Mission) {
      diags_.error(ref.location, "'" + ref.text + "' in " + arc + " is a " + kind_name(t.kind) +
                                     ", not a mission");
    } else if (!t.primitive) {
      diags_.error(ref.location, arc + " connects composite mission '" + ref.text +
                                     "'; arcs connect primitive missions" +
                                     known_ids_hint("primitive missions", ref.text,
                                                    candidates(ElementKind::Mission, true)));
    }
    return t;
  }

  // The reference's target (reported when it is not a transition).
  Target resolve_transition(const ast::Ref& ref, ElementKind arc_kind, const std::string& arc_id) {
    Target t = lookup(ref.text);
    if (t.found && t.kind == ElementKind::Transition) return t;  // the common case
    std::string arc = kind_name(arc_kind) + " '" + arc_id + "'";
    if (!t.found) {
      if (allow_unknown_) return t;
      diags_.error(ref.location, "unknown transition '" + ref.text + "' in " + arc +
                                     known_ids_hint("transitions", ref.text,
                                                    candidates(ElementKind::Transition, false)));
    } else if (t.kind != ElementKind::Transition) {
      diags_.error(ref.location, "'" + ref.text + "' in " + arc + " is a " + kind_name(t.kind) +
                                     ", not a transition");
    }
    return t;
  }

  Net& net_;
  Diagnostics& diags_;
  ast::Syntax syntax_;
  Words words_;
  bool allow_unknown_;
  std::size_t scope_depth_;
  std::size_t max_depth_;
  bool too_deep_reported_ = false;
  // Loading a controller adds into an empty Net: no id can collide with it.
  bool net_empty_ = net_.mission_count() + net_.transition_count() + net_.input_arc_count() +
                        net_.output_arc_count() == 0;
  std::vector<Decl> decls_;
  DeclIndex by_id_;
};

}  // namespace

std::optional<AddedEntities> add_elements(Net& net, MissionId scope,
                                          std::span<const ast::Element* const> elements,
                                          double since, Diagnostics& diagnostics, ast::Syntax syntax) {
  std::size_t errors_before = diagnostics.error_count();
  Builder builder(net, diagnostics, syntax, mission_depth(net, scope), net.max_depth());
  builder.reserve(elements);
  builder.collect(elements, -1, nullptr);
  builder.resolve();
  if (diagnostics.error_count() != errors_before) return std::nullopt;
  return builder.add(scope, since);
}

bool check_elements(std::span<const ast::Element* const> elements, Diagnostics& diagnostics,
                    ast::Syntax syntax, std::size_t max_depth) {
  std::size_t errors_before = diagnostics.error_count();
  Net empty;
  Builder builder(empty, diagnostics, syntax, 0, max_depth);
  builder.reserve(elements);
  builder.collect(elements, -1, nullptr);
  builder.resolve();
  return diagnostics.error_count() == errors_before;
}

bool check_elements_standalone(std::span<const ast::Element* const> elements,
                               Diagnostics& diagnostics, ast::Syntax syntax,
                               std::size_t scope_depth, std::size_t max_depth) {
  std::size_t errors_before = diagnostics.error_count();
  Net empty;
  Builder builder(empty, diagnostics, syntax, scope_depth, max_depth, /*allow_unknown=*/true);
  builder.reserve(elements);
  builder.collect(elements, -1, nullptr);
  builder.resolve();
  return diagnostics.error_count() == errors_before;
}

}  // namespace csl::ir
