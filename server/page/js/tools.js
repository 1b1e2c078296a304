// The graphical editor's gestures (docs/PAGE.md, "Drawing a patch"): the tool buttons
// (#tool-*), the small form (id, name, radius, width, into; an input arc's condition and
// action), clicks on the map and in the controller, point drags. Each gesture becomes
// one command in the draft (draft.js), after the operator's scope is checked
// (scope.js); nothing reaches the engine before Check and Apply.
import { getText } from "./api.js";
import { readControllerXml, emptyController } from "./controller-doc.js";
import { pointsNeeded, readDocument, elementText } from "./rpl-text.js";
import { scopeRefusal, scopeOf } from "./scope.js";
import { draftDot, drawDraftOnMap } from "./draft-view.js";

// Each tool: what it makes and the prefix of the ids it proposes.
const kMissionTools = {
  "visit-point": { kind: "visit point", prefix: "visit" },
  "visit-line": { kind: "visit line", prefix: "line" },
  "sweep-area": { kind: "sweep area", prefix: "sweep" },
  "loiter-point": { kind: "loiter point", prefix: "loiter" },
  "patrol-line": { kind: "patrol line", prefix: "patrol" },
  "patrol-area": { kind: "patrol area", prefix: "zone" },
};
const kPrefix = { transition: "t", iarc: "a", oarc: "o", token: "k", composite: "c", group: "c" };
const kRadiusKinds = new Set(["loiter point", "patrol line", "patrol area"]);
const kWidthKinds = new Set(["sweep area", "patrol area"]);
const kDoubleClickPx = 6;   // a point this close to the one before ends a line (the double-click's clicks)
const kDegreesDecimals = 7;  // about 1 cm: what a click can mean

const round = (v) => Number(v.toFixed(kDegreesDecimals));

export class Tools {
  constructor(parts, { model, map, net, editor, draft }) {
    this.p = parts;  // {buttons: {name: element}, form fields..., status}
    this.model = model;
    this.map = map;
    this.net = net;
    this.editor = editor;
    this.draft = draft;
    this.controller = emptyController();
    this.controllerAsked = 0;  // loads of the controller document started
    this.controllerRead = 0;   // the newest of them that has been read
    this.tool = null;
    this.progress = [];   // the points of the line or area being drawn
    this.first = null;    // an arc's first end: {kind, id}
    this.group = [];      // the elements the group tool has collected: [{kind, id}]
    parts.groupMake.addEventListener("click", () => this.makeGroup());
    for (const [name, button] of Object.entries(parts.buttons)) {
      button.addEventListener("click", () => this.choose(name));
    }
    map.hooks.click = (lat, lon, e) => this.mapClick(lat, lon, e);
    map.hooks.dblclick = () => this.finishShape();
    // While a mission is being drawn, a click on a mission or a vehicle is a click in
    // the map (a point placed there).
    map.hooks.mission = (id, e) => (this.drawsMission() ? (this.mapClick(...map.latLonOf(e)), true) : this.pickElement({ kind: "mission", id }));
    map.hooks.vehicle = (e) => (this.drawsMission() ? (this.mapClick(...map.latLonOf(e)), true) : false);
    map.hooks.drag = (id, index, ll) => this.dragPoint(id, index, ll);
    map.hooks.screen = () => this.drawMap();
    net.extraDot = () => draftDot(this.draft.commands(), this.controller);
    net.draftMarks = () => this.draftMarks();
    net.pick = (hit) => this.pickElement(hit);
    document.addEventListener("keydown", (e) => {
      if (["INPUT", "SELECT", "TEXTAREA"].includes(e.target.tagName)) return;
      if (e.key === "Escape") this.cancel("cancelled");
      else if (e.key === "Enter" && this.progress.length) {
        e.preventDefault();  // not also a click on the focused tool button
        this.finishShape();
      } else if (e.key === "Enter" && this.tool === "group" && this.group.length) {
        e.preventDefault();
        this.makeGroup();
      }
    });
    parts.arcWhen.addEventListener("change", () => this.showArcFields());
    model.on("controller", () => this.loadController());
    model.on("draft", () => { this.fillInto(); this.drawMap(); this.net.schedule(false); this.propose(); });
    model.on("selection", () => this.drawMap());
    model.on("me", () => this.roles());
    this.showArcFields();
  }

  // The drawing (net.js) fetches its own DOT on the same "controller" event, so for the
  // length of one fetch it can show a token or an arc this document does not have yet: a
  // click on one reads the document again before it refuses (`knownAfterReload`). Loads
  // can overlap; an older answer never replaces a newer one.
  async loadController() {
    const asked = ++this.controllerAsked;
    try {
      const doc = readControllerXml(await getText("/api/v1/documents/controller.xml"));
      if (asked > this.controllerRead) { this.controller = doc; this.controllerRead = asked; }
    } catch (e) {
      console.error(e);
    }
    this.fillInto();
    this.propose();
  }

  async knownAfterReload(known) {
    if (known()) return true;
    await this.loadController();
    return known();
  }

  roles() {
    const me = this.model.me;
    const viewer = !me || me.role === "viewer";
    for (const b of Object.values(this.p.buttons)) b.disabled = viewer;
    if (viewer) this.status("hint", "Drawing needs the operator or admin role.");
    this.fillInto();
  }

  // The "into" choices: the top level (not for a scoped operator) and every composite.
  fillInto() {
    const scope = scopeOf(this.model.me);
    const keep = this.p.into.value;
    const composites = [...this.controller.missions.values()].filter((m) => !m.primitive).map((m) => m.id);
    for (const c of this.draft.commands()) if (c.op === "add" && c.element.type === "mission" && !c.element.primitive) composites.push(String(c.element.id));
    const options = [["", "top level"], ...composites.map((id) => [id, id])];
    this.p.into.replaceChildren(...options.map(([v, label]) => Object.assign(document.createElement("option"), { value: v, textContent: label })));
    this.p.into.value = options.some(([v]) => v === keep) && !(scope && keep === "") ? keep : (scope ? scope[0] : "");
  }

  showArcFields() {
    const timer = this.p.arcWhen.value === "timer";
    this.p.arcScope.hidden = timer;
    this.p.arcTimer.hidden = !timer;
  }

  status(state, text) {
    this.p.status.setAttribute("data-state", state);
    this.p.status.className = `draw-${state}`;
    this.p.status.textContent = text;
  }

  choose(name) {
    this.cancel(null);
    if (name === "transition") { this.addTransition(); return; }
    if (name === "composite") { this.addComposite(); return; }
    this.tool = this.tool === name ? null : name;
    for (const [n, b] of Object.entries(this.p.buttons)) b.classList.toggle("active", n === this.tool);
    this.map.svg.classed("drawing", this.tool != null);
    // The map stops fitting itself to the run: it must not move under a drawing.
    if (this.tool) this.map.userMoved = true;
    this.status("hint", this.hint());
    this.propose();
  }

  drawsMission() { return kMissionTools[this.tool] != null; }

  hint() {
    const m = kMissionTools[this.tool];
    if (m) return m.kind.endsWith("point") ? `Click in the map to place the ${m.kind}.`
      : `Click the points of the ${m.kind}; double-click (or Enter) ends it, Esc cancels.`;
    return {
      iarc: this.first ? `Now click a transition in the controller.` : "Input arc: click a mission (map or controller), then a transition.",
      oarc: this.first ? `Now click a mission (map or controller).` : "Output arc: click a transition in the controller, then a mission.",
      token: "Click a mission to put a token (a new task) on it, or a token (a ● row in the controller) to remove it.",
      delete: "Click a mission, transition, arc or token (a ● row in the controller) to delete it.",
      group: "Group: click the missions and transitions to put into a new composite, then \"group them\" (or Enter).",
    }[this.tool] || "Choose a tool, or drag a point of a mission to move it.";
  }

  cancel(why) {
    this.progress = [];
    this.first = null;
    this.group = [];
    this.p.groupMake.disabled = true;
    this.net.mark();
    if (why) this.status("hint", `Drawing ${why}. ${this.hint()}`);
    this.drawMap();
  }

  // The id the next gesture gets: the form's, else a proposal (shown as the placeholder).
  proposalPrefix() {
    if (kMissionTools[this.tool]) return kMissionTools[this.tool].prefix;
    return kPrefix[this.tool] || "visit";
  }
  propose() {
    this.p.id.placeholder = this.draft.proposeId(this.proposalPrefix(), this.controller);
  }
  takeId(prefix) {
    const typed = this.p.id.value.trim();
    this.p.id.value = "";
    return typed || this.draft.proposeId(prefix, this.controller);
  }
  into() { return this.p.into.value === "" ? null : this.p.into.value; }

  // Adds one command to the draft, unless the draft does not read or the operator's
  // scope refuses it: then the page says why and the draft stays as it was.
  commit(command, done) {
    const refusal = this.refusal([command]);
    if (refusal) { this.status("refused", refusal); return false; }
    if (command.replace) this.draft.replace(command.replace, { ...command, replace: undefined });
    else this.draft.append(command);
    this.status("added", done);
    if (command.op === "add" && command.element.type === "mission" && !command.element.primitive) this.fillInto();
    return true;
  }

  // Why the draft cannot take `commands` (the role, a draft that does not read, the
  // operator's scope, each command judged after the ones before it); null when it can.
  refusal(commands) {
    if (!this.model.me || this.model.me.role === "viewer") return "Refused: drawing needs the operator or admin role.";
    const unreadable = this.draft.unreadable();
    if (unreadable) return `Not added: ${unreadable}.`;
    const draft = [...this.draft.commands()];
    for (const c of commands) {
      const why = scopeRefusal(c, this.model.me, this.controller, draft);
      if (why) return `Refused: ${why}.`;
      draft.push(c);
    }
    return null;
  }

  missionElement(kind, points) {
    const e = { type: "mission", id: this.takeId(kMissionTools[this.tool].prefix), name: this.p.name.value.trim() || null,
                primitive: { kind, points } };
    const radius = Number(this.p.radius.value), width = Number(this.p.width.value);
    if (kRadiusKinds.has(kind) && this.p.radius.value !== "" && Number.isFinite(radius)) e.primitive.radius = radius;
    if (kWidthKinds.has(kind) && this.p.width.value !== "" && Number.isFinite(width)) e.primitive.width = width;
    this.p.name.value = "";
    return e;
  }

  mapClick(lat, lon) {
    const m = kMissionTools[this.tool];
    if (!m) return;
    const point = [round(lat), round(lon)];
    if (m.kind.endsWith("point")) {
      const e = this.missionElement(m.kind, [point]);
      this.commit({ op: "add", into: this.into(), element: e }, `Added mission ${e.id} (${m.kind}).`);
      return;
    }
    this.progress.push(point);
    this.status("hint", `${this.progress.length} point(s): double-click (or Enter) ends the ${m.kind}, Esc cancels.`);
    this.drawMap();
  }

  // Ends the line or area: the double-click's own clicks add the last point twice, so
  // points within kDoubleClickPx of the one before are dropped.
  finishShape() {
    const m = kMissionTools[this.tool];
    if (!m || m.kind.endsWith("point")) return;
    const points = [];
    for (const p of this.progress) {
      const last = points[points.length - 1];
      if (last) {
        const [x0, y0] = this.map.toScreen(last[0], last[1]), [x1, y1] = this.map.toScreen(p[0], p[1]);
        if (Math.hypot(x1 - x0, y1 - y0) < kDoubleClickPx) continue;
      }
      points.push(p);
    }
    if (points.length < pointsNeeded(m.kind)) {
      this.progress = points;
      this.status("hint", `A ${m.kind} needs at least ${pointsNeeded(m.kind)} points: ${points.length} so far.`);
      this.drawMap();
      return;
    }
    this.progress = [];
    const e = this.missionElement(m.kind, points);
    this.commit({ op: "add", into: this.into(), element: e }, `Added mission ${e.id} (${m.kind}, ${points.length} points).`);
    this.drawMap();
  }

  addTransition() {
    const id = this.takeId(kPrefix.transition);
    this.commit({ op: "add", into: this.into(), element: { type: "transition", id } },
                `Added transition ${id}: connect it with the input and output arc tools.`);
  }

  // A composite mission (empty) into the chosen one; "into" then chooses it, so what is
  // drawn next is grouped in it.
  addComposite() {
    const id = this.takeId(kPrefix.composite);
    const name = this.p.name.value.trim() || null;
    this.p.name.value = "";
    if (this.commit({ op: "add", into: this.into(), element: { type: "mission", id, name, children: [] } },
                    `Added composite ${id}: what is drawn next goes into it ("into").`)) {
      this.p.into.value = id;
    }
  }

  // A mission, transition or arc clicked (map or controller) while a tool wants one;
  // true when the tool took it.
  pickElement(hit) {
    // A token's row in a mission is the mission for every tool but token and delete.
    if (hit.kind === "token" && this.tool !== "token" && this.tool !== "delete") {
      if (hit.mission == null) return false;
      hit = { kind: "mission", id: hit.mission };
    }
    switch (this.tool) {
      case "iarc": return this.arcEnd(hit, "mission", "transition");
      case "oarc": return this.arcEnd(hit, "transition", "mission");
      case "token": {
        if (hit.kind === "token") { this.deleteToken(hit); return true; }
        if (hit.kind !== "mission") return false;
        const id = this.takeId(kPrefix.token);
        this.commit({ op: "add", into: null, element: { type: "token", id, mission: hit.id } }, `Added token ${id} in mission ${hit.id}.`);
        return true;
      }
      case "delete": this.deleteElement(hit); return true;
      case "group": this.toggleGroup(hit); return true;
      default: return false;
    }
  }

  arcEnd(hit, firstKind, secondKind) {
    if (!this.first) {
      if (hit.kind !== firstKind) { this.status("hint", `First click a ${firstKind}.`); return true; }
      this.first = hit;
      this.status("hint", this.hint());
      return true;
    }
    if (hit.kind !== secondKind) { this.status("hint", `Now click a ${secondKind}.`); return true; }
    const [mission, transition] = firstKind === "mission" ? [this.first.id, hit.id] : [hit.id, this.first.id];
    this.first = null;
    if (this.tool === "iarc") {
      const when = this.p.arcWhen.value;
      const condition = when === "timer" ? { timer: Number(this.p.arcTimer.value) || 0 }
        : { status: when, scope: this.p.arcScope.value };
      const id = this.takeId(kPrefix.iarc);
      this.commit({ op: "add", into: this.into(), element: { type: "iarc", id, mission, transition, condition, remove: this.p.arcRemove.value, clear: false } },
                  `Added input arc ${id}: ${mission} -> ${transition}.`);
    } else {
      const id = this.takeId(kPrefix.oarc);
      this.commit({ op: "add", into: this.into(), element: { type: "oarc", id, transition, mission } },
                  `Added output arc ${id}: ${transition} -> ${mission}.`);
    }
    return true;
  }

  // Deleting what the draft adds takes its command out of the draft; deleting a live
  // element adds `delete KIND ID` (Check then shows the cascade and the cancelled tasks).
  async deleteElement(hit) {
    if (hit.kind === "token") { await this.deleteToken(hit); return; }
    let kind = hit.kind, id = hit.id;
    if (kind === "edge") {
      const [arcKind, mission, transition] = hit.arc === "iarc" ? ["iarc", hit.from, hit.to] : ["oarc", hit.to, hit.from];
      const inDraft = this.draft.commands().find((c) => c.op === "add" && c.element.type === arcKind && String(c.element.mission) === mission && String(c.element.transition) === transition);
      if (inDraft) { this.draft.replace(inDraft, null); this.status("added", `Took ${arcKind} ${inDraft.element.id} out of the draft.`); return; }
      const live = () => [...this.controller[arcKind + "s"].values()].find((a) => a.mission === mission && a.transition === transition);
      if (!await this.knownAfterReload(() => live() != null)) { this.status("hint", "That arc is not in the controller."); return; }
      kind = arcKind; id = live().id;
    }
    const added = this.draft.commands().find((c) => c.op === "add" && c.element.type === kind && String(c.element.id) === id);
    if (added) { this.draft.replace(added, null); this.status("added", `Took ${kind} ${id} out of the draft.`); return; }
    this.commit({ op: "delete", kind, id }, `Added delete ${kind} ${id}: Check shows what it cancels.`);
  }

  // A token clicked (token or delete tool): one the draft adds is taken out of the draft;
  // a live one gets `delete token ID` (docs/SEMANTICS.md section 5: the token goes, its
  // task stays with its status).
  async deleteToken(hit) {
    const added = this.draft.commands().find((c) => c.op === "add" && c.element.type === "token" && String(c.element.id) === hit.id);
    if (added) { this.draft.replace(added, null); this.status("added", `Took token ${hit.id} out of the draft.`); return; }
    if (!await this.knownAfterReload(() => this.controller.tokened.has(hit.id))) {
      this.status("hint", `Task ${hit.id} holds no token of the controller.`);
      return;
    }
    if (this.draft.commands().some((c) => c.op === "delete" && c.kind === "token" && String(c.id) === hit.id)) {
      this.status("hint", `The draft already deletes token ${hit.id}.`);
      return;
    }
    this.commit({ op: "delete", kind: "token", id: hit.id }, `Added delete token ${hit.id}: task ${hit.id} stays, without its token.`);
  }

  // --- grouping existing elements into a new composite ---

  toggleGroup(hit) {
    if (hit.kind !== "mission" && hit.kind !== "transition") {
      this.status("hint", "Group takes missions and transitions (their arcs come with them).");
      return;
    }
    const i = this.group.findIndex((g) => g.kind === hit.kind && g.id === hit.id);
    if (i >= 0) this.group.splice(i, 1);
    else this.group.push({ kind: hit.kind, id: hit.id });
    this.p.groupMake.disabled = !this.group.length;
    this.status("hint", this.group.length
      ? `Group: ${this.group.map((g) => `${g.kind} ${g.id}`).join(", ")}; click more, then "group them" (or Enter).`
      : this.hint());
    this.drawMap();
    this.net.mark();
  }

  // The element of the live controller as the text writer takes it: a primitive mission
  // (with the draft's update of it, if any), a transition, or a composite with everything
  // declared inside it (missions, transitions, arcs).
  liveElement(kind, id) {
    const c = this.controller;
    if (kind === "transition") return { type: "transition", id };
    const m = c.missions.get(id);
    if (m.primitive) return { type: "mission", id, name: m.name, primitive: structuredClone(m.primitive) };
    const children = [];
    for (const t of c.transitions.values()) if (t.parent === id) children.push({ type: "transition", id: t.id });
    for (const a of c.iarcs.values()) if (a.parent === id) children.push({ type: "iarc", id: a.id, mission: a.mission, transition: a.transition, condition: a.condition, remove: a.remove, clear: a.clear });
    for (const a of c.oarcs.values()) if (a.parent === id) children.push({ type: "oarc", id: a.id, transition: a.transition, mission: a.mission });
    for (const k of c.missions.values()) if (k.parent === id) children.push(this.liveElement("mission", k.id));
    return { type: "mission", id, name: m.name, children };
  }

  // Whether composite `parent` of the live controller is `ancestor` or inside it.
  within(parent, ancestors) {
    for (let at = parent, n = 0; at != null && n < 10000; at = this.controller.missions.get(at)?.parent, ++n) {
      if (ancestors.has(at)) return true;
    }
    return false;
  }

  // RPL cannot re-parent: the group is `delete` of each live element, then `add` of the
  // new composite and `add into` it of each element again, with the arcs the deletes
  // took with them (docs/PAGE.md, "Grouping"). {take: draft items moved, commands} or {error}.
  groupCommands(members, id, name, into) {
    const ctl = this.controller;
    const draft = this.draft.commands();
    const take = [], deletes = [], adds = [], arcs = [], after = [];
    const removed = new Set();       // "mission:X", "transition:T": live elements the deletes remove
    const composites = new Set();    // live composites deleted (their subtree goes with them)
    const moved = new Set();         // the members, as "kind:id"
    const addOf = (kind, eid) => draft.find((c) => c.op === "add" && c.element.type === kind && String(c.element.id) === eid);
    for (const m of members) {
      moved.add(`${m.kind}:${m.id}`);
      const added = addOf(m.kind, m.id);
      if (added) { take.push(added); adds.push({ op: "add", into: id, element: added.element }); continue; }
      const live = m.kind === "mission" ? ctl.missions.get(m.id) : ctl.transitions.get(m.id);
      if (!live) return { error: `${m.kind} ${m.id} is not in the controller or the draft` };
      if (draft.some((c) => c.op === "delete" && (c.kind || "mission") === m.kind && String(c.id) === m.id)) return { error: `the draft deletes ${m.kind} ${m.id} already` };
      if (m.kind === "mission" && members.some((o) => o.kind === "mission" && o.id !== m.id && this.within(live.parent, new Set([o.id])))) {
        return { error: `mission ${m.id} is inside ${live.parent}, also grouped: group the composite alone` };
      }
      deletes.push({ op: "delete", kind: m.kind, id: m.id });
      removed.add(`${m.kind}:${m.id}`);
      const element = this.liveElement(m.kind, m.id);
      const update = draft.find((c) => c.op === "update" && c.element.type === "mission" && String(c.element.id) === m.id);
      if (update) { take.push(update); element.primitive = structuredClone(update.element.primitive); element.name = update.element.name; }
      adds.push({ op: "add", into: id, element });
      if (m.kind === "mission" && !live.primitive) composites.add(m.id);
    }
    // A deleted composite takes its whole subtree.
    for (const k of ctl.missions.values()) if (this.within(k.parent, composites)) removed.add(`mission:${k.id}`);
    for (const t of ctl.transitions.values()) if (this.within(t.parent, composites)) removed.add(`transition:${t.id}`);
    const inGroup = (kind, eid) => moved.has(`${kind}:${eid}`) || (kind === "mission" ? this.within(ctl.missions.get(eid)?.parent, composites) : this.within(ctl.transitions.get(eid)?.parent, composites));
    // The live arcs the deletes take (cascade) and that are not in a deleted subtree's
    // text: added again, inside the new composite when both ends are grouped, else where
    // they were declared. An arc the draft deletes stays deleted.
    for (const kind of ["iarc", "oarc"]) {
      for (const a of ctl[kind + "s"].values()) {
        if (!removed.has(`mission:${a.mission}`) && !removed.has(`transition:${a.transition}`)) continue;
        if (this.within(a.parent, composites)) continue;
        if (draft.some((c) => c.op === "delete" && c.kind === kind && String(c.id) === a.id)) continue;
        const element = kind === "iarc"
          ? { type: "iarc", id: a.id, mission: a.mission, transition: a.transition, condition: a.condition, remove: a.remove, clear: a.clear }
          : { type: "oarc", id: a.id, transition: a.transition, mission: a.mission };
        const update = kind === "iarc" && draft.find((c) => c.op === "update" && c.element.type === "iarc" && String(c.element.id) === a.id);
        if (update) { take.push(update); Object.assign(element, { condition: update.element.condition, remove: update.element.remove, clear: update.element.clear }); }
        arcs.push({ op: "add", into: inGroup("mission", a.mission) && inGroup("transition", a.transition) ? id : a.parent, element });
      }
    }
    // The draft's own adds that the deletes would undo (arcs and tokens at a removed
    // element), or that name a moved composite of the draft: moved after the group.
    // (An element the draft adds and the group moves counts as removed here: its add
    // comes after them now.)
    const movedDraft = new Set(members.filter((m) => addOf(m.kind, m.id)).map((m) => `${m.kind}:${m.id}`));
    const gone = (key) => removed.has(key) || movedDraft.has(key);
    for (const c of draft) {
      if (c.op !== "add" || take.includes(c)) continue;
      const e = c.element;
      const hits = (["iarc", "oarc"].includes(e.type) && (gone(`mission:${e.mission}`) || gone(`transition:${e.transition}`))) ||
        (["token", "task"].includes(e.type) && gone(`mission:${e.mission}`)) || (c.into != null && movedDraft.has(`mission:${c.into}`));
      if (hits) { take.push(c); after.push({ op: "add", into: c.into, element: e }); }
    }
    const composite = { op: "add", into, element: { type: "mission", id, name, children: [] } };
    return { take, commands: [...deletes, composite, ...adds, ...arcs, ...after] };
  }

  makeGroup() {
    if (this.tool !== "group" || !this.group.length) return;
    const unreadable = this.draft.unreadable();
    if (unreadable) { this.status("refused", `Not grouped: ${unreadable}.`); return; }
    const id = this.takeId(kPrefix.group);
    const name = this.p.name.value.trim() || null;
    const made = this.groupCommands(this.group, id, name, this.into());
    if (made.error) { this.status("refused", `Not grouped: ${made.error}.`); return; }
    const refusal = this.refusal(made.commands);
    if (refusal) { this.status("refused", refusal); return; }
    this.p.name.value = "";
    const count = this.group.length;
    const deletes = made.commands.filter((c) => c.op === "delete").length;
    this.group = [];
    this.p.groupMake.disabled = true;
    this.draft.edit(made.take, made.commands);
    this.fillInto();
    this.status("added", `Grouped ${count} element(s) into ${id}: ${deletes} delete(s) and ${made.commands.length - deletes} add(s); Check shows the tasks the deletes cancel.`);
    this.net.mark();
  }

  // What the draft takes away or moves, as the controller's drawing marks it
  // (net.js): {deleted, moved} sets of "m:ID", "t:ID", "iarc:MISSION:TRANSITION",
  // "oarc:TRANSITION:MISSION", "k:TASK" (a token), and `grouping`, the group tool's picks.
  draftMarks() {
    const ctl = this.controller;
    const commands = this.draft.commands();
    const deleted = new Set(), moved = new Set(), updated = new Set();
    const readded = new Set();
    for (const c of commands) if (c.op === "add") readded.add(`${c.element.type === "transition" ? "t" : c.element.type === "mission" ? "m" : c.element.type}:${c.element.id}`);
    const gone = new Set();  // live missions and transitions deleted, with subtrees
    for (const c of commands) {
      if (c.op === "update") updated.add(`m:${c.element.id}`);
      if (c.op !== "delete") continue;
      const kind = c.kind || (ctl.missions.has(String(c.id)) ? "mission" : ctl.transitions.has(String(c.id)) ? "transition" : ctl.iarcs.has(String(c.id)) ? "iarc" : ctl.oarcs.has(String(c.id)) ? "oarc" : "token");
      const id = String(c.id);
      if (kind === "mission" || kind === "transition") gone.add(`${kind === "mission" ? "m" : "t"}:${id}`);
      else if (kind === "iarc" && ctl.iarcs.has(id)) deleted.add(`iarc:${ctl.iarcs.get(id).mission}:${ctl.iarcs.get(id).transition}`);
      else if (kind === "oarc" && ctl.oarcs.has(id)) deleted.add(`oarc:${ctl.oarcs.get(id).transition}:${ctl.oarcs.get(id).mission}`);
      else if (kind === "token") deleted.add(`k:${id}`);
    }
    const composites = new Set([...gone].filter((k) => k.startsWith("m:") && ctl.missions.get(k.slice(2)) && !ctl.missions.get(k.slice(2)).primitive).map((k) => k.slice(2)));
    for (const m of ctl.missions.values()) if (this.within(m.parent, composites)) gone.add(`m:${m.id}`);
    for (const t of ctl.transitions.values()) if (this.within(t.parent, composites)) gone.add(`t:${t.id}`);
    for (const key of gone) (readded.has(key) ? moved : deleted).add(key);
    for (const a of ctl.iarcs.values()) if (gone.has(`m:${a.mission}`) || gone.has(`t:${a.transition}`)) deleted.add(`iarc:${a.mission}:${a.transition}`);
    for (const a of ctl.oarcs.values()) if (gone.has(`m:${a.mission}`) || gone.has(`t:${a.transition}`)) deleted.add(`oarc:${a.transition}:${a.mission}`);
    for (const [task, mission] of ctl.tokens) if (ctl.tokened.has(task) && gone.has(`m:${mission}`)) deleted.add(`k:${task}`);
    const grouping = new Set(this.group.map((g) => `${g.kind === "mission" ? "m" : "t"}:${g.id}`));
    return { deleted, moved, updated, grouping };
  }

  // A point of a mission dragged: a mission the draft adds or updates gets its command
  // changed; a live one gets one `update mission` (the whole primitive, that point moved).
  dragPoint(id, index, [lat, lon]) {
    const point = [round(lat), round(lon)];
    const existing = this.draft.commands().find((c) => c.element && c.element.type === "mission" && String(c.element.id) === id && c.element.primitive && (c.op === "add" || c.op === "update"));
    let element;
    if (existing) element = structuredClone(existing.element);
    else {
      const live = this.controller.missions.get(id);
      if (!live || !live.primitive) { this.status("refused", `Mission ${id} is not a primitive mission of the controller.`); return; }
      if (live.primitive.signal != null) { this.status("refused", `Mission ${id} is placed at a signal: it has no point to move.`); return; }
      element = { type: "mission", id, name: live.name, primitive: structuredClone(live.primitive) };
    }
    const old = element.primitive.points[index];
    element.primitive.points[index] = old && old.length > 2 ? [...point, old[2]] : point;
    const command = existing ? { op: existing.op, into: existing.into, element, replace: existing } : { op: "update", element };
    this.commit(command, `${existing ? "Changed" : "Added update of"} mission ${id}: point ${index + 1} moved.`);
  }

  drawMap() {
    drawDraftOnMap(this.map, this.draft.commands(), this.progress);
    const grouping = new Set(this.group.filter((g) => g.kind === "mission").map((g) => g.id));
    this.map.svg.selectAll("[data-mission-id]").classed("grouping", function () { return grouping.has(this.getAttribute("data-mission-id")); });
  }

  // --- files ---

  // The draft as a new controller: allowed when it only adds (at the top level, or into
  // composites it adds itself). Returns {text} or {error}.
  asController() {
    const commands = this.draft.commands();
    const unreadable = this.draft.unreadable();
    if (unreadable) return { error: unreadable };
    const roots = [];
    const composites = new Map();
    for (const c of commands) {
      if (c.op !== "add") return { error: `the draft ${c.op}s ${c.kind || c.element?.type || ""} ${c.id ?? c.element.id}: a controller can only be made of adds (save the patch instead)` };
      const e = structuredClone(c.element);
      if (e.type === "mission" && !e.primitive) composites.set(String(e.id), e);
      if (c.into == null) roots.push(e);
      else if (composites.has(String(c.into))) composites.get(String(c.into)).children.push(e);
      else return { error: `the draft adds into '${c.into}', a composite of the live controller: save the patch instead` };
    }
    const order = ["transition", "iarc", "oarc", "mission", "token", "task"];
    roots.sort((a, b) => order.indexOf(a.type) - order.indexOf(b.type));
    return { text: roots.length ? `mcl {\n${roots.map((e) => `  ${elementText(e, "  ")}`).join("\n")}\n}\n` : "mcl {}\n" };
  }

  // A .csl file into the draft: a patch as it is; a controller as one add per element.
  loadText(text) {
    const doc = readDocument(text);
    if (!doc.ok) { this.status("refused", `Not loaded: line ${doc.line}: ${doc.error}.`); return; }
    if (doc.kind === "rpl") this.draft.set(text);
    else this.draft.set(doc.items.length ? `rpl {\n${doc.items.map((e) => `  add ${elementText(e, "  ")}`).join("\n")}\n}\n` : "rpl {}\n");
    this.fillInto();
    this.status("added", doc.kind === "rpl" ? "Loaded the patch into the draft." : `Loaded the controller into the draft: ${doc.items.length} add(s).`);
  }
}
