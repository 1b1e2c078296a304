// A scoped operator's gestures, judged on the page by the server's rules
// (docs/SERVER.md, "Scopes"), so that a gesture outside the operator's composites is
// refused with a reason before it reaches the draft. The server checks again on Check
// and Apply: this only spares the operator a draft the server would refuse.

// The operator's scope, or null when nothing is out of bounds (an admin, an unscoped
// operator).
export function scopeOf(me) {
  return me && me.role === "operator" && me.scope && me.scope.length ? me.scope : null;
}

// Whether composite `id` is one of `scope` or inside one: its parents from the live
// controller, or from the draft's `add into` commands for composites added there.
function insideScope(id, scope, controller, draftParents) {
  const seen = new Set();
  for (let at = id; at != null && !seen.has(at); ) {
    if (scope.includes(at)) return true;
    seen.add(at);
    const m = controller.missions.get(at);
    at = m ? m.parent : draftParents.get(at) ?? null;
  }
  return false;
}

// The parent composite of an element of the live controller or the draft (null: the top
// level; undefined: unknown).
function parentOf(kind, id, controller, draftParents) {
  const table = { mission: controller.missions, transition: controller.transitions, iarc: controller.iarcs, oarc: controller.oarcs }[kind];
  const known = table ? table.get(id) : null;
  if (known) return known.parent;
  if (kind === "token" || kind === "task") {
    const mission = controller.tokens.get(id);
    return mission != null ? mission : undefined;
  }
  return draftParents.has(id) ? draftParents.get(id) : undefined;
}

// Why `command` is outside the operator's scope; null when it is inside (or there is no
// scope). `draft` is the draft's commands so far.
export function scopeRefusal(command, me, controller, draft) {
  const scope = scopeOf(me);
  if (!scope) return null;
  const where = `outside your scope (${scope.join(", ")})`;
  const draftParents = new Map();  // id -> parent, of what the draft adds
  for (const c of draft) if (c.op === "add") draftParents.set(String(c.element.id), c.into ?? null);
  const inside = (composite) => composite != null && insideScope(composite, scope, controller, draftParents);
  if (command.op === "add") {
    const e = command.element;
    if (e.type === "token" || e.type === "task") {
      // A token belongs to its mission: inside when the mission is.
      const parent = parentOf("mission", e.mission, controller, draftParents);
      return parent !== undefined && (inside(parent) || scope.includes(e.mission)) ? null
        : `a token in mission '${e.mission}' would be ${where}`;
    }
    if (command.into == null) return `'${e.id}' would be added at the top level, ${where}: choose one of your composites in "into"`;
    return inside(command.into) ? null : `'${e.id}' would be added into '${command.into}', ${where}`;
  }
  const kind = command.op === "update" ? command.element.type : command.kind || "mission";
  const id = command.op === "update" ? command.element.id : command.id;
  if (command.op === "delete" && scope.includes(id)) return `'${id}' is one of your scopes: deleting it is ${where}`;
  const parent = parentOf(kind, String(id), controller, draftParents);
  if (kind === "token" || kind === "task") {
    const mparent = parent === undefined ? undefined : parentOf("mission", parent, controller, draftParents);
    return mparent !== undefined && inside(mparent) ? null : `task '${id}' is ${where}`;
  }
  return parent !== undefined && inside(parent) ? null : `${kind} '${id}' is ${where}`;
}
