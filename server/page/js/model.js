// What the page knows of the run, fed by the API and the event stream, and what the
// operator has chosen (the selected mission, the followed vehicle, the time viewed).
// Views subscribe to topics: "tasks", "vehicles", "controller", "patches", "selection",
// "follow", "time", "view", "me", and "draft" (the draft patch's text changed: draft.js).

export const kStaleSeconds = 3;  // a vehicle whose last report is older is stale

function emptyRun() {
  return {
    time: 0,
    cycle: -1,
    tasks: new Map(),       // id -> {id, mission, status, agent, created, assigned, ended, step}
    vehicles: new Map(),    // id -> {id, lat, lon, alt, heading, task, status, distance, reported}
    missions: new Map(),    // id -> {id, name, parent, primitive, points}
    transitions: new Map(), // id -> {id, scope, last_fired}
    tokens: new Map(),      // mission -> count
  };
}

export class Model {
  constructor() {
    this.me = null;
    this.live = emptyRun();
    this.past = null;              // the run at an earlier time while scrubbing; null: live
    this.tracks = new Map();       // vehicle -> [[time, lat, lon, alt], ...]
    this.patches = new Map();      // number -> {number, author, submitted, status, diagnostics, cycle, time}
    this.firings = [];             // [{time, transition}]
    this.selectedMission = null;
    this.followed = null;
    this.listeners = new Map();
    this.trackLimit = 600;
    // How fresh the live run is, so that a state answer and the event stream, which travel
    // on separate connections, never undo each other: the cycle of the last state loaded
    // (events up to it are in it) and the latest cycle an event told of.
    this.stateCycle = -1;
    this.eventCycle = -1;
  }

  on(topic, fn) {
    if (!this.listeners.has(topic)) this.listeners.set(topic, []);
    this.listeners.get(topic).push(fn);
  }
  emit(topic, detail) {
    for (const fn of this.listeners.get(topic) || []) fn(detail);
  }

  // The run as the views draw it: live, or the time scrubbed to.
  view() { return this.past || this.live; }
  isLive() { return this.past === null; }

  // --- loading (GET /api/v1/state, /tracks, /patches, /history) ---

  // A new event stream (hello) or events lost (resync): the next state is loaded whatever
  // its cycle (a restarted engine numbers its cycles on from its journal, maybe below the
  // last one seen).
  restartStream() {
    this.stateCycle = -1;
    this.eventCycle = -1;
  }

  // Returns false, loading nothing, when the state is older than a state or an event
  // already taken in: its answer was overtaken (a busy server answers late, and the
  // events of the cycles after it can arrive first). Fetch it again: the server updates
  // its state before it sends a cycle's event, so an answer asked for now is as new.
  loadState(s) {
    if (s.cycle < Math.max(this.stateCycle, this.eventCycle)) return false;
    this.stateCycle = s.cycle;
    const run = this.live;
    const old = run.tasks;
    run.time = s.time;
    run.cycle = s.cycle;
    run.tasks = new Map();
    for (const t of s.tasks) {
      const before = old.get(t.id) || {};
      run.tasks.set(t.id, {
        id: t.id, mission: t.mission, status: t.status, agent: t.agent, step: t.step,
        created: t.created,
        assigned: before.assigned ?? (t.status === "assigned" ? t.status_time : null),
        ended: before.ended ?? (t.status === "done" || t.status === "cancelled" ? t.status_time : null),
      });
    }
    const vehicles = new Map();
    for (const r of s.resources) {
      const before = run.vehicles.get(r.id) || {};
      vehicles.set(r.id, {
        ...before, id: r.id, lat: r.lat, lon: r.lon, alt: r.alt, heading: r.heading,
        task: r.task, status: r.status, distance: before.distance ?? 0, reported: before.reported ?? s.time,
      });
    }
    run.vehicles = vehicles;
    run.missions = new Map(s.controller.missions.map((m) => [m.id, m]));
    run.transitions = new Map(s.controller.transitions.map((t) => [t.id, t]));
    run.tokens = new Map();
    for (const k of s.tokens) run.tokens.set(k.mission, (run.tokens.get(k.mission) || 0) + 1);
    this.emit("controller");
    this.emit("tasks", null);
    this.emit("vehicles");
    this.emit("time");
    return true;
  }

  loadTracks(answer) {
    for (const t of answer.tracks) {
      this.tracks.set(t.vehicle, t.points.slice(-this.trackLimit));
      const v = this.live.vehicles.get(t.vehicle);
      if (v) { v.distance = t.distance; v.reported = t.reported; }
    }
    this.emit("vehicles");
  }

  // The page's own submission got its 202 (patch `number`): known as pending, unless the
  // event stream (or a patches answer) has already told its outcome, which happens when
  // the engine applies it before the POST's answer is handled here.
  submitted(number, author, time) {
    const known = this.patches.get(number);
    this.patches.set(number, known ? { ...known, author: known.author || author, submitted: known.submitted || time }
                                   : { number, author, status: "pending", submitted: time });
    this.emit("patches");
  }

  loadPatches(answer) {
    this.patches = new Map(answer.patches.map((p) => [p.number, p]));
    this.emit("patches");
  }

  // The journal's task events give each task's assigned and ended times; its firings
  // and patches feed the timeline.
  loadHistory(h) {
    for (const e of h.task_events) {
      const t = this.live.tasks.get(e.task);
      if (!t) continue;
      if (e.to === "assigned" && t.assigned == null) t.assigned = e.time;
      if (e.to === "done" || e.to === "cancelled") t.ended = e.time;
    }
    this.firings = h.firings.map((f) => ({ time: f.time, transition: f.transition }));
    for (const p of h.patches) {
      const known = this.patches.get(p.number) || {};
      this.patches.set(p.number, { ...known, ...p, submitted: known.submitted ?? 0 });
    }
    this.emit("tasks", null);
    this.emit("patches");
    this.emit("time");
  }

  // --- the event stream ---

  // event: cycle. Returns what the page should fetch again: new tasks or a patch change
  // the controller and the tasks' missions, which the event does not carry.
  applyCycle(e) {
    const run = this.live;
    run.time = Math.max(run.time, e.time);
    run.cycle = Math.max(run.cycle, e.cycle);
    this.eventCycle = Math.max(this.eventCycle, e.cycle);
    const changed = [];
    let unknownTask = false;
    // The state loaded already holds the task changes of its cycle and those before.
    for (const c of e.cycle <= this.stateCycle ? [] : e.tasks) {
      let t = run.tasks.get(c.task);
      if (!t) {
        t = { id: c.task, mission: c.mission, status: c.to, agent: c.agent, step: -1,
              created: e.time, assigned: null, ended: null };
        run.tasks.set(c.task, t);
        unknownTask = true;
      }
      t.status = c.to;
      t.agent = c.agent;
      if (c.to === "assigned" && t.assigned == null) t.assigned = e.time;
      if (c.to === "done" || c.to === "cancelled") t.ended = e.time;
      changed.push(c.task);
    }
    for (const id of e.firings) {
      this.firings.push({ time: e.time, transition: id });
      const tr = run.transitions.get(id);
      if (tr) tr.last_fired = e.time;
    }
    if (e.patch) {
      const known = this.patches.get(e.patch.number) || { number: e.patch.number, submitted: 0 };
      this.patches.set(e.patch.number, { ...known, status: e.patch.status, author: e.patch.author || known.author,
                                         cycle: e.cycle, time: e.time });
    }
    if (changed.length) this.emit("tasks", changed);
    if (e.firings.length) this.emit("fired", e.firings);
    if (e.patch) this.emit("patches");
    this.emit("time");
    return { refetchState: unknownTask || !!e.patch || e.firings.length > 0, refetchPatches: !!e.patch };
  }

  // event: vehicles
  applyVehicles(e) {
    const run = this.live;
    if (e.time != null) run.time = Math.max(run.time, e.time);
    for (const r of e.vehicles) {
      const v = run.vehicles.get(r.id) || { id: r.id, status: "idle", distance: 0, reported: run.time };
      v.lat = r.lat; v.lon = r.lon; v.alt = r.alt; v.heading = r.heading; v.task = r.task;
      v.status = r.task ? "assigned" : "idle";
      if (r.distance != null) v.distance = r.distance;
      if (r.reported != null) v.reported = r.reported;
      run.vehicles.set(r.id, v);
      let track = this.tracks.get(r.id);
      if (!track) { track = []; this.tracks.set(r.id, track); }
      const last = track[track.length - 1];
      if (!last || last[1] !== r.lat || last[2] !== r.lon) track.push([run.time, r.lat, r.lon, r.alt]);
      if (track.length > this.trackLimit) track.splice(0, track.length - this.trackLimit);
    }
    this.emit("vehicles");
    this.emit("time");
  }

  // --- what the operator chose ---

  select(missionId) {
    this.selectedMission = this.selectedMission === missionId ? null : missionId;
    this.emit("selection", this.selectedMission);
  }
  follow(vehicleId) {
    this.followed = vehicleId;
    this.emit("follow", vehicleId);
  }

  // The run at `time` from the journal (GET /api/v1/history?to=time) and the kept
  // tracks: each task's last status change up to then, each vehicle's last position.
  showPast(time, history) {
    const run = emptyRun();
    run.time = time;
    run.missions = this.live.missions;
    run.transitions = this.live.transitions;
    for (const e of history.task_events) {
      let t = run.tasks.get(e.task);
      if (!t) {
        t = { id: e.task, mission: e.mission, status: e.to, agent: e.agent, step: -1,
              created: e.time, assigned: null, ended: null };
        run.tasks.set(e.task, t);
      }
      t.status = e.to;
      t.agent = e.agent;
      if (e.to === "assigned" && t.assigned == null) t.assigned = e.time;
      if (e.to === "done" || e.to === "cancelled") t.ended = e.time;
    }
    for (const [id, v] of this.live.vehicles) {
      const track = this.tracks.get(id) || [];
      let at = null;
      for (const p of track) if (p[0] <= time) at = p;
      if (!at) continue;  // older than the kept track
      run.vehicles.set(id, { ...v, lat: at[1], lon: at[2], alt: at[3], heading: null, reported: at[0], task: null });
    }
    for (const t of run.tasks.values()) {
      const v = t.status === "assigned" ? run.vehicles.get(t.agent) : null;
      if (v) { v.task = t.id; v.status = "assigned"; }
    }
    this.past = run;
    this.emit("view");
  }
  showLive() {
    this.past = null;
    this.emit("view");
  }
}
