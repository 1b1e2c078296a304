// The operator page: wires the model to the API, the event stream and the views. Each
// view is a module of its own (map, net, tasks, editor, vehicles, timeline) that reads
// the model and subscribes to its topics; window.cslPage exposes them for scripts, the
// tests; the graphical editor (tools.js, draft.js) draws into the map and the
// controller and writes the draft into the patch editor.
import { api } from "./api.js";
import { connectEvents, record, stats } from "./events.js";
import { Model } from "./model.js";
import { MapView } from "./map.js";
import { NetView } from "./net.js";
import { TasksView } from "./tasks.js";
import { EditorView } from "./editor.js";
import { VehiclesView } from "./vehicles.js";
import { TimelineView } from "./timeline.js";
import { Draft } from "./draft.js";
import { Tools } from "./tools.js";

const $ = (id) => document.getElementById(id);

// Fetches again what an event said changed, at most one request of each kind at a time
// (a burst of events costs one reload, not one each). Not a polling loop: only events
// start it.
function coalesced(load) {
  let running = null, again = false;
  const run = () => {
    if (running) { again = true; return running; }
    running = load().catch((e) => console.error(e)).finally(() => {
      running = null;
      if (again) { again = false; run(); }
    });
    return running;
  };
  return run;
}

async function start() {
  const model = new Model();
  const views = {
    map: new MapView($("map"), model),
    net: new NetView($("net"), model),
    tasks: new TasksView($("tasks"), { status: $("task-filter-status"), vehicle: $("task-filter-vehicle"),
                                       clear: $("task-filter-clear"), count: $("task-count") }, model),
    vehicles: new VehiclesView($("vehicles").querySelector("tbody"), model),
    editor: new EditorView({ editor: $("patch-editor"), highlight: $("patch-highlight"), gutter: $("patch-gutter"),
                             check: $("patch-check"), applySlot: $("patch-apply-slot"), result: $("patch-result"),
                             history: $("patch-history").querySelector("tbody"), roleNote: $("role-note") }, model),
    timeline: new TimelineView({ svg: $("timeline"), scrub: $("timeline-scrub"), time: $("timeline-time"),
                                 live: $("timeline-live"), mode: $("timeline-mode") }, model),
  };
  const draft = new Draft(views.editor, model);
  const toolNames = ["visit-point", "visit-line", "sweep-area", "loiter-point", "patrol-line", "patrol-area",
                     "transition", "iarc", "oarc", "token", "delete", "composite", "group"];
  views.tools = new Tools({
    buttons: Object.fromEntries(toolNames.map((n) => [n, $(`tool-${n}`)])),
    id: $("draw-id"), name: $("draw-name"), radius: $("draw-radius"), width: $("draw-width"), into: $("draw-into"),
    arcWhen: $("arc-when"), arcScope: $("arc-scope"), arcTimer: $("arc-timer"), arcRemove: $("arc-remove"),
    status: $("draw-status"), groupMake: $("group-make"),
  }, { model, map: views.map, net: views.net, editor: views.editor, draft });
  window.cslPage = { model, views, stats, api, draft };
  wireDraftButtons(draft, views.tools);
  // An applied draft is done: the next gesture starts a new one (Undo brings it back).
  views.editor.onApplied = (text) => { if (draft.text() === text) draft.set("rpl {}\n"); };

  try {
    model.me = await api.me();
  } catch (e) {
    if (e.status === 401) { $("login").hidden = false; $("layout").hidden = true; return; }
    throw e;
  }
  $("user").textContent = `${model.me.name} (${model.me.role})`;
  $("scope-note").textContent = model.me.role === "operator" && model.me.scope.length
    ? `scope: ${model.me.scope.join(", ")} (outlined in the controller)` : "";
  model.emit("me");

  // A reload an event asked for: the fetch is not the page's work, the update is (its
  // time is recorded as "reload").
  const reloadState = coalesced(async () => {
    const state = await api.state();
    const start = performance.now();
    if (!model.loadState(state)) reloadState();  // overtaken by the events: again
    record("reload", performance.now() - start);
  });
  const reloadPatches = coalesced(async () => model.loadPatches(await api.patches()));
  const reloadAll = coalesced(async () => {
    const [state, tracks, patches] = await Promise.all([api.state(), api.tracks(), api.patches()]);
    if (!model.loadState(state)) reloadState();
    model.loadTracks(tracks);
    model.loadPatches(patches);
    model.loadHistory(await api.history(0, state.time));
  });

  connectEvents({
    hello: () => { model.restartStream(); reloadAll(); },
    resync: () => { model.restartStream(); reloadAll(); },
    cycle: (e) => {
      const again = model.applyCycle(e);
      if (again.refetchState) reloadState();
      if (again.refetchPatches) reloadPatches();
    },
    vehicles: (e) => model.applyVehicles(e),
    open: () => { $("connection").textContent = "live"; $("connection").className = "conn-up"; },
    error: () => { $("connection").textContent = "reconnecting"; $("connection").className = "conn-down"; },
  });
  model.on("time", () => { $("run-clock").textContent = `t = ${model.live.time.toFixed(2)} s, cycle ${model.live.cycle}`; });

  $("map-fit").addEventListener("click", () => views.map.fit());
  $("map-unfollow").addEventListener("click", () => model.follow(null));
  model.on("follow", (id) => { $("map-unfollow").hidden = !id; if (id) $("map-unfollow").textContent = `Stop following ${id}`; });
  const background = () => {
    const file = $("map-bg-file").files[0];
    const bounds = $("map-bg-bounds").value.split(",").map(Number);
    if (!file || bounds.length !== 4 || bounds.some(Number.isNaN)) return;
    views.map.setBackground(URL.createObjectURL(file), bounds);
  };
  $("map-bg-file").addEventListener("change", background);
  $("map-bg-bounds").addEventListener("change", background);
}

// Undo/redo, a new draft, saving it (a download, .csl or .xml) and loading a .csl or
// .xml file into it. XML goes through the server's writers (POST /api/v1/convert): the
// page writes and reads only the text syntax.
function wireDraftButtons(draft, tools) {
  const enable = () => { $("draft-undo").disabled = !draft.canUndo(); $("draft-redo").disabled = !draft.canRedo(); };
  draft.model.on("draft", enable);
  $("draft-undo").addEventListener("click", () => draft.undo());
  $("draft-redo").addEventListener("click", () => draft.redo());
  $("draft-new").addEventListener("click", () => draft.set("rpl {}\n"));
  const download = (name, text, type) => {
    const a = Object.assign(document.createElement("a"), { href: URL.createObjectURL(new Blob([text], { type })), download: name });
    a.click();
    setTimeout(() => URL.revokeObjectURL(a.href), 1000);
  };
  // Saves `text` (the text syntax) as NAME.csl, or as NAME.xml converted by the server.
  const save = async (name, text) => {
    if ($("draft-format").value !== "xml") {
      download(`${name}.csl`, text, "text/plain");
      return `${name}.csl`;
    }
    const made = await api.convert(text, "xml");
    if (!made.ok) {
      const d = (made.body.diagnostics || [])[0];
      throw new Error(`${made.body.error}${d ? ` (line ${d.line}: ${d.message})` : ""}`);
    }
    download(`${name}.xml`, made.text, "application/xml");
    return `${name}.xml`;
  };
  const saved = (what) => (file) => tools.status("added", `Saved ${what} as ${file}.`);
  const failed = (e) => tools.status("refused", `Not saved: ${e.message}.`);
  $("draft-save-rpl").addEventListener("click", () => save("patch", draft.text()).then(saved("the draft"), failed));
  $("draft-save-mcl").addEventListener("click", () => {
    const made = tools.asController();
    if (made.error) tools.status("refused", `Not saved: ${made.error}.`);
    else save("controller", made.text).then(saved("the draft as a controller"), failed);
  });
  $("draft-load").addEventListener("change", async () => {
    const file = $("draft-load").files[0];
    $("draft-load").value = "";
    if (!file) return;
    let text = await file.text();
    if (/^\s*(\uFEFF)?\s*</.test(text)) {
      const made = await api.convert(text, "text");
      if (!made.ok) {
        const d = (made.body.diagnostics || [])[0];
        tools.status("refused", `Not loaded: ${file.name}: ${made.body.error}${d ? ` (line ${d.line}: ${d.message})` : ""}.`);
        return;
      }
      text = made.text;
    }
    tools.loadText(text);
  });
}

start().catch((e) => {
  const p = document.createElement("p");
  p.className = "fatal";
  p.textContent = `The page failed to start: ${e.message}`;
  document.body.prepend(p);
});
