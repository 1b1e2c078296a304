// The controller (#net) as the paper draws it: the server's Graphviz text
// (GET /api/v1/controller.dot: missions as places listing their tasks, a filled circle
// per token, transitions as bars, input arcs labelled with condition and action,
// composites as clusters) laid out by Graphviz in WebAssembly (@viz-js/viz). It is drawn
// again after a change to the controller or the tokens, at most once per `kRedrawMs`
// (or twice the time the last layout took);
// a transition that fired is highlighted for `kFiredMs`. The graphical editor adds the
// draft to the drawing (`extraDot`, dashed), marks what the draft deletes or moves
// (`draftMarks`, as classes) and takes clicks first (`pick`).
import { api } from "./api.js";
import { record } from "./events.js";

const kRedrawMs = 500;
const kFiredMs = 2000;

export class NetView {
  constructor(element, model) {
    this.element = element;
    this.model = model;
    this.viz = window.Viz ? window.Viz.instance() : Promise.reject(new Error("viz-js is missing"));
    this.pending = false;
    this.lastDraw = 0;
    this.lastCost = 0;  // ms the last layout took
    this.firedUntil = new Map();  // transition -> performance.now() deadline
    this.extraDot = null;  // () -> DOT statements added before the closing brace
    this.pick = null;      // ({kind, id}) -> true when the editor took the click
    this.draftMarks = null;  // () -> {deleted, moved, updated, grouping}: sets of keys (tools.js draftMarks)
    this.drawnDot = null;  // the controller's DOT, kept for a redraw of the draft alone
    model.on("controller", () => this.schedule());
    model.on("fired", (ids) => this.fired(ids));
    model.on("selection", () => this.mark());
    model.on("me", () => this.mark());
    element.addEventListener("click", (e) => {
      const hit = this.elementAt(e.target);
      if (hit && this.pick && this.pick(hit)) return;
      const node = e.target.closest("[data-mission-id]");
      if (node) this.model.select(node.getAttribute("data-mission-id"));
    });
  }

  schedule(fromServer = true) {
    if (fromServer) this.stale = true;
    if (this.pending) return;
    this.pending = true;
    // A large controller takes long to lay out: wait at least twice that between
    // layouts, so they never take more than a third of the page's time.
    const wait = Math.max(0, this.lastDraw + Math.max(kRedrawMs, 2 * this.lastCost) - performance.now());
    setTimeout(() => {
      const fetch = this.stale;
      this.stale = false;
      this.draw(fetch).finally(() => { this.pending = false; });
    }, wait);
  }

  // What a click in the drawing is: {kind: mission|transition, id} or {kind: edge, arc:
  // iarc|oarc, from, to}.
  elementAt(target) {
    const token = target.closest("[data-token-id]");
    if (token) return { kind: "token", id: token.getAttribute("data-token-id"), mission: token.getAttribute("data-token-mission") };
    const mark = target.closest("[data-draft-mark]");
    if (mark && /^token:/.test(mark.getAttribute("data-draft-mark"))) return { kind: "token", id: mark.getAttribute("data-draft-mark").slice(6), mission: null };
    const g = target.closest("[data-mission-id], [data-transition-id], [data-edge]");
    if (!g) return null;
    if (g.hasAttribute("data-transition-id")) return { kind: "transition", id: g.getAttribute("data-transition-id") };
    if (g.hasAttribute("data-mission-id")) return { kind: "mission", id: g.getAttribute("data-mission-id") };
    return { kind: "edge", arc: g.getAttribute("data-edge"), from: g.getAttribute("data-from"), to: g.getAttribute("data-to") };
  }

  // `fromServer` false: only the draft changed, the controller's DOT is drawn again.
  async draw(fromServer = true) {
    this.lastDraw = performance.now();
    try {
      const [viz, fetched] = await Promise.all([this.viz, fromServer || this.drawnDot == null ? api.controllerDot() : this.drawnDot]);
      this.drawnDot = fetched;
      const extra = this.extraDot ? this.extraDot() : "";
      const dot = extra ? fetched.replace(/}\s*$/, `${extra}}\n`) : fetched;
      const start = performance.now();
      let svg;
      try {
        svg = viz.renderSVGElement(dot);
      } catch (e) {
        // A draft Graphviz cannot draw (the text is the operator's) leaves the live
        // controller drawn.
        if (dot === fetched) throw e;
        svg = viz.renderSVGElement(fetched);
      }
      svg.removeAttribute("width");
      svg.removeAttribute("height");
      this.element.replaceChildren(svg);
      // Graphviz names each node by its DOT id: "m:ID" missions, "t:ID" transitions,
      // "cluster_ID" composites.
      for (const g of svg.querySelectorAll("g.node, g.cluster")) {
        const title = g.querySelector("title")?.textContent || "";
        if (title.startsWith("m:")) g.setAttribute("data-mission-id", title.slice(2));
        else if (title.startsWith("t:")) g.setAttribute("data-transition-id", title.slice(2));
        else if (title.startsWith("d:")) g.setAttribute("data-draft-mark", title.slice(2));
        else if (title.startsWith("cluster_")) {
          g.setAttribute("data-mission-id", title.slice(8));
          g.setAttribute("data-composite", "");
        }
      }
      // A token is a row "● Task ID" of its mission's table (frontend/dot/dot_writer.cpp).
      for (const text of svg.querySelectorAll("g.node[data-mission-id] text")) {
        const m = /^\u25CF Task (.+)$/.exec(text.textContent);
        if (!m) continue;
        text.setAttribute("data-token-id", m[1]);
        text.setAttribute("data-token-mission", text.closest("[data-mission-id]").getAttribute("data-mission-id"));
      }
      // Edges are titled "m:1->t:T1": an arc is found by its two ends (the draft's own
      // edges have an id "draft:ID").
      for (const g of svg.querySelectorAll("g.edge")) {
        const m = /^([mt]):(.*)->([mt]):(.*)$/.exec(g.querySelector("title")?.textContent || "");
        if (!m) continue;
        g.setAttribute("data-edge", m[1] === "m" ? "iarc" : "oarc");
        g.setAttribute("data-from", m[2]);
        g.setAttribute("data-to", m[4]);
        if ((g.getAttribute("id") || "").startsWith("draft:")) g.setAttribute("data-draft-edge", g.getAttribute("id").slice(6));
      }
      this.mark();
      this.lastCost = performance.now() - start;
      record("net", this.lastCost);  // the layout, off the event handlers
      this.element.dispatchEvent(new CustomEvent("net-drawn", { bubbles: true }));
    } catch (e) {
      this.element.textContent = `The controller cannot be drawn: ${e.message}`;
    }
  }

  fired(ids) {
    const until = performance.now() + kFiredMs;
    for (const id of ids) this.firedUntil.set(id, until);
    this.mark();
    setTimeout(() => this.mark(), kFiredMs + 50);
  }

  // Selection, firing highlight and the user's scope, as classes on the drawn nodes.
  mark() {
    const now = performance.now();
    const selected = this.model.selectedMission;
    const scope = this.model.me && this.model.me.role === "operator" ? this.model.me.scope : [];
    for (const g of this.element.querySelectorAll("[data-mission-id]")) {
      const id = g.getAttribute("data-mission-id");
      g.classList.toggle("selected", id === selected);
      if (g.hasAttribute("data-composite")) g.classList.toggle("in-scope", scope.includes(id));
    }
    for (const g of this.element.querySelectorAll("[data-transition-id]")) {
      const until = this.firedUntil.get(g.getAttribute("data-transition-id"));
      g.classList.toggle("fired", until !== undefined && until > now);
    }
    // The draft's deletions and regroupings (docs/PAGE.md, "The draft in the controller").
    const marks = this.draftMarks ? this.draftMarks() : { deleted: new Set(), moved: new Set(), updated: new Set(), grouping: new Set() };
    const keyOf = (g) => g.hasAttribute("data-mission-id") ? `m:${g.getAttribute("data-mission-id")}`
      : g.hasAttribute("data-transition-id") ? `t:${g.getAttribute("data-transition-id")}`
      : g.hasAttribute("data-token-id") ? `k:${g.getAttribute("data-token-id")}`
      : g.hasAttribute("data-draft-edge") ? null : `${g.getAttribute("data-edge")}:${g.getAttribute("data-from")}:${g.getAttribute("data-to")}`;
    for (const g of this.element.querySelectorAll("[data-mission-id], [data-transition-id], [data-token-id], [data-edge]")) {
      const key = keyOf(g);
      g.classList.toggle("draft-deleted", key != null && marks.deleted.has(key));
      g.classList.toggle("draft-moved", key != null && marks.moved.has(key));
      g.classList.toggle("draft-updated", key != null && marks.updated.has(key));
      g.classList.toggle("grouping", key != null && marks.grouping.has(key));
    }
  }
}
