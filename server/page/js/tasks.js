// The tasks table: id, mission, status, vehicle, created, assigned, ended; filtered by
// status and vehicle (and by the selected mission), sorted by a clicked column. Each row
// has data-task-id and data-status. Rows are kept per task and only changed tasks are
// rewritten, so an event touching a few of 1,000 tasks stays cheap.

const kColumns = ["id", "mission", "status", "agent", "created", "assigned", "ended"];

function cellText(t, key) {
  const v = t[key];
  if (v == null || v === "") return "";
  return typeof v === "number" ? v.toFixed(2) : String(v);
}

// One collator for every comparison: localeCompare with options builds one per call
// (10,000 calls to sort 1,000 tasks).
const kCollator = new Intl.Collator(undefined, { numeric: true });

function compare(a, b) {
  if (typeof a === "number" && typeof b === "number") return a - b;
  if (a == null) return b == null ? 0 : 1;
  if (b == null) return -1;
  return kCollator.compare(String(a), String(b));
}

export class TasksView {
  constructor(table, controls, model) {
    this.table = table;
    this.tbody = table.querySelector("tbody");
    this.controls = controls;  // {status, vehicle, clear, count}
    this.model = model;
    this.rows = new Map();  // task id -> tr
    this.sortKey = "created";
    this.sortDir = 1;
    for (const th of table.querySelectorAll("th[data-sort]")) {
      th.addEventListener("click", () => {
        const key = th.getAttribute("data-sort");
        this.sortDir = this.sortKey === key ? -this.sortDir : 1;
        this.sortKey = key;
        this.drawAll();
      });
    }
    controls.status.addEventListener("change", () => this.drawAll());
    controls.vehicle.addEventListener("change", () => this.drawAll());
    controls.clear.addEventListener("click", () => this.model.select(null));
    model.on("tasks", (changed) => (changed ? this.update(changed) : this.drawAll()));
    model.on("view", () => this.drawAll());
    model.on("selection", () => this.drawAll());
    model.on("vehicles", () => this.vehicleOptions());
  }

  vehicleOptions() {
    const select = this.controls.vehicle;
    const ids = [...this.model.view().vehicles.keys()].sort();
    const have = [...select.options].slice(1).map((o) => o.value);
    if (have.join("\n") === ids.join("\n")) return;
    const current = select.value;
    select.replaceChildren(new Option("all", ""), ...ids.map((id) => new Option(id, id)));
    select.value = ids.includes(current) ? current : "";
  }

  visible(t) {
    const status = this.controls.status.value;
    const vehicle = this.controls.vehicle.value;
    const mission = this.model.selectedMission;
    return (!status || t.status === status) && (!vehicle || t.agent === vehicle) && (!mission || t.mission === mission);
  }

  row(t) {
    let tr = this.rows.get(t.id);
    if (!tr) {
      tr = document.createElement("tr");
      for (let i = 0; i < kColumns.length; ++i) tr.appendChild(document.createElement("td"));
      tr.setAttribute("data-task-id", t.id);
      tr.addEventListener("click", () => this.model.select(this.model.view().tasks.get(t.id)?.mission ?? null));
      this.rows.set(t.id, tr);
    }
    // Rewritten only when something shown changed (reading 7,000 cells costs more).
    const signature = kColumns.map((key) => t[key]).join("\u0000");
    if (tr.csl_signature === signature) return tr;
    tr.csl_signature = signature;
    tr.setAttribute("data-status", t.status);
    tr.className = `status-${t.status}`;
    kColumns.forEach((key, i) => {
      const text = cellText(t, key);
      if (tr.children[i].textContent !== text) tr.children[i].textContent = text;
    });
    return tr;
  }

  // Everything again: after a filter, a sort, a scrub or a reload.
  drawAll() {
    const run = this.model.view();
    for (const id of this.rows.keys()) if (!run.tasks.has(id)) this.rows.delete(id);
    const shown = [...run.tasks.values()].filter((t) => this.visible(t));
    const key = this.sortKey, dir = this.sortDir;
    shown.sort((a, b) => dir * compare(a[key], b[key]) || compare(a.id, b.id));
    // Only the rows out of place move (a new task, a changed order): rewriting 1,000 rows
    // for one new task costs a layout of the whole table.
    const rows = shown.map((t) => this.row(t));
    const body = this.tbody;
    rows.forEach((tr, i) => {
      const here = body.children[i];
      if (here !== tr) body.insertBefore(tr, here || null);
    });
    while (body.children.length > rows.length) body.lastElementChild.remove();
    for (const th of this.table.querySelectorAll("th[data-sort]")) {
      th.classList.toggle("sorted", th.getAttribute("data-sort") === key);
      th.classList.toggle("descending", th.getAttribute("data-sort") === key && dir < 0);
    }
    this.controls.count.textContent = `${shown.length} of ${run.tasks.size}`;
    this.controls.clear.hidden = !this.model.selectedMission;
    if (this.controls.clear.hidden === false) this.controls.clear.textContent = `mission ${this.model.selectedMission} only: show all`;
  }

  // Only the tasks an event changed; the order is redone when it may have changed.
  update(changed) {
    if (!this.model.isLive()) return;
    const run = this.model.view();
    let reorder = false;
    for (const id of changed) {
      const t = run.tasks.get(id);
      if (!t) continue;
      const tr = this.rows.get(id);
      const wasShown = tr !== undefined && tr.parentNode === this.tbody;
      if (!tr || wasShown !== this.visible(t) || ["status", "agent", "assigned", "ended"].includes(this.sortKey)) reorder = true;
      this.row(t);
    }
    if (reorder) this.drawAll();
  }
}
