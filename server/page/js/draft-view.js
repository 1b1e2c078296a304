// The draft drawn: its missions on the map (dashed, in magenta; the points draggable),
// the line or area being drawn, handles on the points of the selected mission, and the
// draft in the controller's drawing (DOT statements added to the server's: new elements
// dashed, deleted ones marked). Everything here is derived from the draft's text
// (draft.js), never kept on its own.
const d3 = window.d3;

function dotString(text) {
  return '"' + String(text).replace(/["\\]/g, "\\$&") + '"';
}

function conditionLabel(c) {
  const what = c.timer != null ? `timer ${c.timer} s` : c.signal != null ? `signal ${c.signal}` : `onStatus=${c.status} (${c.scope})`;
  return what;
}

// DOT statements for one element of the draft (a composite with its children).
function elementDot(e) {
  switch (e.type) {
    case "mission":
      if (!e.primitive) {
        return `subgraph ${dotString("cluster_" + e.id)} { label=${dotString(`Mission ${e.id} (draft)`)}; style="rounded,dashed"; color="#e0218a";\n` +
               e.children.map(elementDot).join("") + "}\n";
      }
      return `${dotString("m:" + e.id)} [shape=box, style="rounded,dashed", color="#e0218a", fontcolor="#a0105f", ` +
             `label=${dotString(`Mission ${e.id}${e.name ? ` (${e.name})` : ""}\n${e.primitive.kind}\n(draft)`)}];\n`;
    case "transition":
      return `${dotString("t:" + e.id)} [shape=box, style="filled,dashed", color="#e0218a", fillcolor="#e0218a", label="", width=0.1, height=0.7, xlabel=${dotString(`Transition ${e.id}`)}];\n`;
    case "iarc":
      return `${dotString("m:" + e.mission)} -> ${dotString("t:" + e.transition)} [id=${dotString("draft:" + e.id)}, style=dashed, color="#e0218a", label=${dotString(`${e.id}: ${conditionLabel(e.condition)}\nremove(${e.remove})`)}];\n`;
    case "oarc":
      return `${dotString("t:" + e.transition)} -> ${dotString("m:" + e.mission)} [id=${dotString("draft:" + e.id)}, style=dashed, color="#e0218a", label=${dotString(e.id)}];\n`;
    case "token": case "task":
      return `${dotString(`d:${e.type}:${e.id}`)} [shape=circle, style="filled,dashed", fillcolor="#e0218a", width=0.15, label="", xlabel=${dotString(`${e.type} ${e.id}`)}];\n` +
             `${dotString(`d:${e.type}:${e.id}`)} -> ${dotString("m:" + e.mission)} [style=dotted, arrowhead=none, color="#e0218a"];\n`;
    default: return "";
  }
}

// The draft's commands as DOT statements for the controller's drawing; `controller`
// (controller-doc.js) tells a composite deleted (a cluster, marked by net.js) from a
// mission or transition (a node, labelled here).
export function draftDot(commands, controller) {
  let out = "";
  const readded = new Set(commands.filter((c) => c.op === "add").map((c) => `${c.element.type}:${c.element.id}`));
  for (const c of commands) {
    if (c.op === "add") {
      const dot = elementDot(c.element);
      out += c.into != null && !["iarc", "oarc", "token", "task"].includes(c.element.type)
        ? `subgraph ${dotString("cluster_" + c.into)} {\n${dot}}\n` : dot;
    } else if (c.op === "delete") {
      const kind = c.kind || (controller?.transitions.has(String(c.id)) ? "transition" : "mission");
      const live = kind === "transition" ? controller?.transitions.get(String(c.id)) : kind === "mission" ? controller?.missions.get(String(c.id)) : null;
      if (live && !(kind === "mission" && !live.primitive)) {
        const prefix = kind === "transition" ? "t:" : "m:";
        const what = readded.has(`${kind}:${c.id}`) ? "deleted, added again" : "deleted";
        out += `${dotString(prefix + c.id)} [fontcolor="#c00000", color="#c00000", xlabel=${dotString(`${c.id}: ${what}`)}];\n`;
      }
    } else if (c.op === "update" && c.element.type === "mission") {
      out += `${dotString("m:" + c.element.id)} [fontcolor="#a0105f", xlabel="updated"];\n`;
    }
  }
  return out;
}

// Draws the draft on the map (MapView) from the draft's commands and what is being drawn.
export function drawDraftOnMap(map, commands, progress) {
  if (!map.projection) return;
  const shapes = [];
  const deleted = new Set();
  for (const c of commands) {
    if (c.op === "delete" && (!c.kind || c.kind === "mission")) deleted.add(String(c.id));
    const e = c.element;
    if (!e || e.type !== "mission" || !e.primitive || !e.primitive.points.length) continue;
    shapes.push({
      id: String(e.id), kind: e.primitive.kind, update: c.op === "update",
      points: e.primitive.points,
      xy: e.primitive.points.map((p) => map.projection.project(p[0], p[1])),
    });
  }
  const t = map.transform;
  map.draftLayer.selectAll("path.draft-mission").data(shapes.filter((s) => !s.kind.endsWith("point")), (s) => s.id)
    .join("path")
    .attr("class", (s) => `draft-mission${s.kind.endsWith("area") ? " area" : ""}`)
    .attr("data-draft-mission-id", (s) => s.id)
    .attr("d", (s) => "M" + s.xy.map((p) => p.join(",")).join("L") + (s.kind.endsWith("area") ? "Z" : ""))
    .on("click", (e, s) => map.missionClicked(e, s.id));
  // Points of the draft's missions and the selected live mission's, each draggable.
  const handles = [];
  for (const s of shapes) s.xy.forEach((xy, i) => handles.push({ id: s.id, xy: s.xy, index: i, draft: true, point: s.kind.endsWith("point") }));
  const selected = map.model.selectedMission;
  const live = (map.shapes || []).find((s) => s.id === selected && !s.point);
  if (live && !shapes.some((s) => s.id === live.id)) live.xy.forEach((xy, i) => handles.push({ id: live.id, xy: live.xy, index: i, draft: false }));
  map.draftScreen.selectAll("circle.draft-handle").data(handles, (h) => `${h.draft}:${h.id}:${h.index}`)
    .join((enter) => enter.append("circle").call(map.pointDrag((h) => h.index)).on("click", (e, h) => map.missionClicked(e, h.id)))
    .attr("class", (h) => `draft-handle${h.draft ? " draft" : ""}${h.point ? " point" : ""}`)
    .attr("data-draft-mission-id", (h) => (h.draft ? h.id : null))
    .attr("data-handle", (h) => `${h.id}:${h.index}`)
    .attr("r", (h) => (h.point ? 7 : 5))
    .attr("cx", (h) => t.applyX(h.xy[h.index][0])).attr("cy", (h) => t.applyY(h.xy[h.index][1]));
  // The line or area being drawn.
  const xy = (progress || []).map((p) => map.projection.project(p[0], p[1]));
  map.draftLayer.selectAll("path.draft-progress").data(xy.length ? [xy] : []).join("path")
    .attr("class", "draft-progress").attr("d", (d) => "M" + d.map((p) => p.join(",")).join("L"));
  map.draftScreen.selectAll("circle.draft-progress").data(xy).join("circle").attr("class", "draft-progress").attr("r", 4)
    .attr("cx", (p) => t.applyX(p[0])).attr("cy", (p) => t.applyY(p[1]));
  // Live missions the draft deletes.
  map.svg.selectAll("[data-mission-id]").classed("draft-deleted", function () { return deleted.has(this.getAttribute("data-mission-id")); });
  d3.select(map.draftScreen.node()).raise();
}
