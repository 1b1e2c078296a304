// The patch editor: RPL text with highlighting (#patch-editor over a highlighted
// backdrop); Check (#patch-check) runs the server's dry run and shows the diagnostics at
// their lines and the pre-patch report; Apply (#patch-apply, operators and admins only)
// submits, asking for confirmation when the check warned; the result goes into
// #patch-result, the history below it. Its text is the draft the graphical editor
// (draft.js, tools.js) writes into with setText().
import { api } from "./api.js";
import { highlightLines } from "./highlight.js";

function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  for (const c of children) e.append(c);
  return e;
}

// What in a pre-patch report asks for a second look before applying: warnings, and
// tasks cancelled, vehicles released or transitions that become dead.
export function reportWarns(report) {
  return (report.warnings || 0) > 0 || (report.cancelled_tasks || []).length > 0 ||
         (report.released || []).length > 0 || (report.became_dead || []).length > 0;
}

export class EditorView {
  constructor(parts, model) {
    this.p = parts;  // {editor, highlight, gutter, check, applySlot, result, history, roleNote}
    this.model = model;
    this.diagnostics = [];   // [{line, severity, message}]
    this.lastCheck = null;   // {text, ok, warns}
    this.apply = null;       // the Apply button, when the user may apply
    this.onApplied = null;   // (text) -> void, when a patch submitted from here was applied
    this.p.editor.addEventListener("input", () => this.render());
    this.p.editor.addEventListener("scroll", () => this.syncScroll());
    this.p.check.addEventListener("click", () => this.check());
    model.on("me", () => this.roles());
    model.on("patches", () => this.drawHistory());
    this.render();
  }

  text() { return this.p.editor.value; }
  setText(text) { this.p.editor.value = text; this.diagnostics = []; this.render(); }

  roles() {
    const me = this.model.me;
    this.p.applySlot.replaceChildren();
    this.apply = null;
    if (!me) return;
    if (me.role === "viewer") {
      this.p.check.disabled = true;
      this.p.roleNote.textContent = `${me.name} is a viewer: patches need the operator or admin role`;
      return;
    }
    this.apply = el("button", { type: "button", id: "patch-apply" }, "Apply");
    this.apply.addEventListener("click", () => this.applyPatch());
    this.p.applySlot.append(this.apply);
    this.p.roleNote.textContent = me.role === "operator" && me.scope.length
      ? `you may change only inside ${me.scope.join(", ")}` : "";
  }

  render() {
    const lines = highlightLines(this.text());
    const marked = new Map();
    for (const d of this.diagnostics) {
      if (d.line > 0 && (!marked.has(d.line) || d.severity === "error")) marked.set(d.line, d.severity);
    }
    this.p.highlight.innerHTML = lines.map((html, i) => {
      const sev = marked.get(i + 1);
      return `<span class="code-line${sev ? ` diag-${sev}` : ""}" data-line="${i + 1}">${html || " "}</span>`;
    }).join("\n") + "\n";
    this.p.gutter.innerHTML = lines.map((_, i) => {
      const sev = marked.get(i + 1);
      return `<span class="${sev ? `diag-${sev}` : ""}" data-line="${i + 1}">${i + 1}</span>`;
    }).join("\n") + "\n";
    this.syncScroll();
  }

  syncScroll() {
    this.p.highlight.scrollTop = this.p.editor.scrollTop;
    this.p.highlight.scrollLeft = this.p.editor.scrollLeft;
    this.p.gutter.scrollTop = this.p.editor.scrollTop;
  }

  showDiagnostics(list) {
    this.diagnostics = list.map((d) => ({
      line: d.line ?? lineOf(d.location), severity: d.severity || "error", message: d.message,
    }));
    this.render();
    if (!this.diagnostics.length) return null;
    return el("ul", { class: "diagnostics" }, ...this.diagnostics.map((d) =>
      el("li", { class: `diag-${d.severity}`, "data-line": d.line }, `line ${d.line}: ${d.severity}: ${d.message}`)));
  }

  result(state, ...children) {
    this.p.result.className = `result-${state}`;
    this.p.result.setAttribute("data-state", state);
    this.p.result.replaceChildren(...children);
  }

  // The dry run; resolves to {ok, warns, report}.
  async check() {
    const text = this.text();
    this.result("checking", "checking...");
    const { status, body } = await api.postPatch(text, { dryRun: true });
    if (status !== 200) {
      this.lastCheck = { text, ok: false, warns: false };
      this.result("refused", el("p", { class: "error" }, `${refusal(status)}: ${body.error}`),
                  this.showDiagnostics(body.diagnostics || []) || "");
      return this.lastCheck;
    }
    const warns = reportWarns(body);
    this.lastCheck = { text, ok: true, warns, report: body };
    // Findings are listed in the report, not marked in the text: their locations are the
    // controller's as well as the patch's, and the report does not say which.
    const diag = this.showDiagnostics(body.apply_diagnostics || []);
    this.result(warns ? "warned" : "checked", el("p", {}, warns ? "The check warned: read the report before applying." : "The check passed."),
                diag || "", reportView(body));
    return this.lastCheck;
  }

  async applyPatch() {
    const text = this.text();
    // Checked again against the state now: an earlier check may be out of date.
    const checked = await this.check();
    if (!checked.ok) return;  // the check's refusal is shown
    if (checked.warns && !window.confirm("The check warned (see the report). Apply this patch anyway?")) {
      this.result("cancelled", el("p", {}, "Not applied: cancelled after the check's warnings."), reportView(checked.report));
      return;
    }
    const { status, body } = await api.postPatch(text, { dryRun: false });
    if (status !== 202) {
      this.result("refused", el("p", { class: "error" }, `${refusal(status)}: ${body.error}`),
                  this.showDiagnostics(body.diagnostics || []) || "");
      return;
    }
    this.pendingNumber = body.number;
    this.pendingText = text;
    this.result("submitted", el("p", { "data-patch-number": body.number }, `Submitted as patch ${body.number}: pending until the engine applies it.`));
    // After the "submitted" line: when the outcome is known already, drawHistory (on
    // "patches") replaces it with the outcome at once.
    this.model.submitted(body.number, this.model.me?.name || "", this.model.live.time);
  }

  drawHistory() {
    const patches = [...this.model.patches.values()].sort((a, b) => b.number - a.number);
    this.p.history.replaceChildren(...patches.map((p) =>
      el("tr", { "data-patch-number": p.number, class: `patch-${p.status}`, title: p.diagnostics || "" },
         el("td", {}, String(p.number)), el("td", {}, p.author || "(folder)"),
         el("td", {}, p.submitted ? p.submitted.toFixed(2) : ""), el("td", {}, p.status),
         el("td", {}, p.time != null ? p.time.toFixed(2) : ""))));
    const mine = this.pendingNumber != null ? this.model.patches.get(this.pendingNumber) : null;
    if (mine && mine.status !== "pending") {
      if (mine.status === "applied" && this.onApplied) this.onApplied(this.pendingText);
      this.result(mine.status, el("p", { "data-patch-number": mine.number },
        `Patch ${mine.number} ${mine.status}${mine.time != null ? ` at ${mine.time.toFixed(2)} s` : ""}.`),
        mine.diagnostics ? el("pre", {}, mine.diagnostics) : "");
      this.pendingNumber = null;
    }
  }
}

function refusal(status) {
  return { 401: "Not logged in", 403: "Refused by the server", 409: "The run has ended", 413: "Too large", 422: "The patch has errors" }[status] || `HTTP ${status}`;
}

// "patch:3:5" or "line 3" -> 3
function lineOf(location) {
  if (!location) return 0;
  const m = /(?:^|:)(\d+):\d+$/.exec(location) || /^line (\d+)$/.exec(location);
  return m ? Number(m[1]) : 0;
}

// The pre-patch report as the page shows it.
function reportView(r) {
  const list = (title, items) => items && items.length
    ? el("div", {}, el("b", {}, title + ": "), items.join(", ")) : "";
  const timing = r.seconds_before != null || r.seconds_after != null
    ? el("div", {}, el("b", {}, "timing: "), `${fmt(r.seconds_before)} s before, ${fmt(r.seconds_after)} s after`) : "";
  return el("div", { class: "report" },
    el("div", {}, el("b", {}, "changes: "), (r.changes || []).map((c) => `${c.change} ${c.kind} ${c.id}${c.cascade ? " (cascade)" : ""}`).join(", ") || "none"),
    list("cancelled tasks", r.cancelled_tasks),
    list("released vehicles", (r.released || []).map((v) => `${v.agent} (task ${v.task})`)),
    list("become dead", r.became_dead),
    list("no longer dead", r.no_longer_dead),
    list("enabled now", r.enabled_now),
    list("new warnings", (r.new_findings || []).map((f) => `${f.code}: ${f.message}`)),
    timing,
    el("div", {}, el("b", {}, "warnings: "), String(r.warnings || 0)));
}

function fmt(v) { return v == null ? "?" : Number(v).toFixed(1); }
