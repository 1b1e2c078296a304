// The map (#map): a local projection with a metre grid and a scale bar (no tiles), an
// optional background image the user gives with its bounds, mission geometry coloured by
// the status of its tasks, each vehicle's recent track, its planned route from the CCS
// (dashed: through its assigned tasks in step order), and the vehicles as icons turned
// to their heading. Drag pans, the wheel zooms; clicking a vehicle follows it, clicking
// a mission selects it everywhere. The graphical editor (tools.js) draws the draft into
// `draftLayer` (zoomed) and `draftScreen` (screen space) and gets the map's clicks,
// mission clicks and point drags through `hooks`.
import { LocalProjection, niceBelow, formatMetres } from "./projection.js";

const d3 = window.d3;
const kStatusRank = { assigned: 4, todo: 3, done: 2, cancelled: 1 };

// The status a mission is drawn in: the most active of its tasks'.
function missionStatus(tasks) {
  let best = null;
  for (const t of tasks) if (!best || kStatusRank[t.status] > kStatusRank[best]) best = t.status;
  return best || "none";
}

export class MapView {
  constructor(svgElement, model) {
    this.model = model;
    this.svg = d3.select(svgElement);
    this.projection = null;
    this.transform = d3.zoomIdentity;
    this.background = null;  // {url, bounds: [s, w, n, e]}
    this.svg.append("rect").attr("class", "map-sea").attr("width", "100%").attr("height", "100%");
    this.gridLayer = this.svg.append("g").attr("class", "grid");
    this.world = this.svg.append("g").attr("class", "world");
    this.bgLayer = this.world.append("g").attr("class", "background");
    this.geometryLayer = this.world.append("g").attr("class", "geometry");
    this.trackLayer = this.world.append("g").attr("class", "tracks");
    this.routeLayer = this.world.append("g").attr("class", "routes");
    this.draftLayer = this.world.append("g").attr("class", "draft");
    this.pointLayer = this.svg.append("g").attr("class", "points");
    this.draftScreen = this.svg.append("g").attr("class", "draft-screen");
    // click(lat, lon, event), dblclick(lat, lon, event), mission(id, event) and
    // vehicle(event) -> true when taken,
    // drag(missionId, pointIndex, [lat, lon]) at the end of a drag, screen() after each
    // redraw of the screen layers.
    this.hooks = { click: null, dblclick: null, mission: null, vehicle: null, drag: null, screen: null };
    this.vehicleLayer = this.svg.append("g").attr("class", "vehicles");
    this.scaleBar = this.svg.append("g").attr("class", "scale-bar");
    this.userMoved = false;  // until the user pans or zooms, the map fits what there is
    this.zoom = d3.zoom().scaleExtent([0.01, 200]).on("zoom", (e) => {
      if (e.sourceEvent) this.userMoved = true;
      this.transform = e.transform;
      this.world.attr("transform", e.transform);
      this.drawScreenLayers();
    });
    this.svg.call(this.zoom).on("dblclick.zoom", null);
    this.svg.on("click.edit", (e) => { if (this.projection && this.hooks.click) this.hooks.click(...this.latLonOf(e), e); });
    this.svg.on("dblclick.edit", (e) => { if (this.projection && this.hooks.dblclick) this.hooks.dblclick(...this.latLonOf(e), e); });
    model.on("tasks", () => this.drawGeometry());
    // The first vehicles event may come before the controller: fit again when it does.
    model.on("controller", () => {
      this.ensureProjection();
      if (!this.userMoved && !this.model.followed) this.fit();
      this.drawGeometry();
    });
    model.on("vehicles", () => { this.ensureProjection(); this.drawMoving(); });
    model.on("selection", () => this.drawGeometry());
    model.on("view", () => { this.drawGeometry(); this.drawMoving(); });
    model.on("follow", () => this.drawMoving());
    // The size is kept from the observer: asking the element (getBoundingClientRect) in
    // a redraw would force a layout of the whole page, 1,000 table rows included.
    this.width = 600;
    this.height = 400;
    new ResizeObserver(([entry]) => {
      this.width = entry.contentRect.width || 600;
      this.height = entry.contentRect.height || 400;
      this.drawScreenLayers();
    }).observe(svgElement);
  }

  // [lat, lon] under a mouse event, and the screen position of a point.
  latLonOf(event) {
    const [x, y] = d3.pointer(event, this.svg.node());
    return this.projection.unproject(this.transform.invertX(x), this.transform.invertY(y));
  }
  toScreen(lat, lon) {
    const [x, y] = this.projection.project(lat, lon);
    return [this.transform.applyX(x), this.transform.applyY(y)];
  }

  // A mission clicked: the editor's tool takes it first, else it selects.
  missionClicked(e, id) {
    e.stopPropagation();
    if (this.hooks.mission && this.hooks.mission(id, e)) return;
    this.model.select(id);
  }

  // d3.drag for a point of a mission; the editor gets the new place at the end. A drag
  // shorter than 4 px is a click.
  pointDrag(index) {
    let moved = false;
    const map = this;
    return d3.drag().clickDistance(4).subject((e) => ({ x: e.x, y: e.y }))
      .on("start", () => { moved = false; })
      .on("drag", function (e) {
        moved = true;
        d3.select(this).attr("cx", e.x).attr("cy", e.y).classed("dragging", true);
      })
      .on("end", function (e, s) {
        const [x, y] = s.xy[typeof index === "function" ? index(s) : index];
        d3.select(this).attr("cx", map.transform.applyX(x)).attr("cy", map.transform.applyY(y)).classed("dragging", false);
        if (!moved || !map.hooks.drag) return;
        const ll = map.projection.unproject(map.transform.invertX(e.x), map.transform.invertY(e.y));
        map.hooks.drag(s.id, typeof index === "function" ? index(s) : index, ll);
      });
  }

  size() {
    return [this.width, this.height];
  }

  // The origin is the first thing there is to draw (a vehicle or a mission point).
  ensureProjection() {
    if (this.projection) return;
    const run = this.model.view();
    let origin = null;
    for (const v of run.vehicles.values()) { origin = [v.lat, v.lon]; break; }
    if (!origin) for (const m of run.missions.values()) if (m.points && m.points.length) { origin = m.points[0]; break; }
    if (!origin) return;
    this.projection = new LocalProjection(origin[0], origin[1]);
    this.fit();
  }

  // Zooms to show every vehicle and mission.
  fit() {
    if (!this.projection) return;
    const run = this.model.view();
    const pts = [];
    for (const v of run.vehicles.values()) pts.push(this.projection.project(v.lat, v.lon));
    for (const m of run.missions.values()) for (const p of m.points || []) pts.push(this.projection.project(p[0], p[1]));
    if (!pts.length) return;
    const [w, h] = this.size();
    const xs = pts.map((p) => p[0]), ys = pts.map((p) => p[1]);
    const x0 = Math.min(...xs), x1 = Math.max(...xs), y0 = Math.min(...ys), y1 = Math.max(...ys);
    const k = Math.min(w / Math.max(x1 - x0, 200), h / Math.max(y1 - y0, 200)) * 0.8;
    const t = d3.zoomIdentity.translate(w / 2, h / 2).scale(k).translate(-(x0 + x1) / 2, -(y0 + y1) / 2);
    this.svg.call(this.zoom.transform, t);
  }

  setBackground(url, bounds) {
    this.background = url ? { url, bounds } : null;
    this.drawBackground();
  }

  drawBackground() {
    this.bgLayer.selectAll("image").remove();
    if (!this.background || !this.projection) return;
    const [s, w, n, e] = this.background.bounds;
    const [x0, y0] = this.projection.project(n, w);
    const [x1, y1] = this.projection.project(s, e);
    this.bgLayer.append("image").attr("href", this.background.url).attr("x", x0).attr("y", y0)
      .attr("width", x1 - x0).attr("height", y1 - y0).attr("preserveAspectRatio", "none").attr("opacity", 0.8);
  }

  // Lines and polygons live in the zoomed group (strokes do not scale); points and
  // vehicles are drawn in screen space so they keep their size.
  drawGeometry() {
    if (!this.projection) return;
    const run = this.model.view();
    const byMission = new Map();
    for (const t of run.tasks.values()) {
      if (!byMission.has(t.mission)) byMission.set(t.mission, []);
      byMission.get(t.mission).push(t);
    }
    const shapes = [];
    for (const m of run.missions.values()) {
      if (!m.points || !m.points.length) continue;
      const tasks = byMission.get(m.id) || [];
      const kind = m.primitive || "";
      shapes.push({
        id: m.id, kind, status: missionStatus(tasks), tasks: tasks.length,
        xy: m.points.map((p) => this.projection.project(p[0], p[1])),
        area: kind.endsWith("area"), point: kind.endsWith("point"),
      });
    }
    const selected = this.model.selectedMission;
    // Most task changes (a new agent, a new step) leave every mission's colour as it was.
    const signature = `${selected}\u0000` + shapes.map((g) => `${g.id}\u0001${g.status}\u0001${g.tasks}\u0001${g.xy.join(" ")}`).join("\u0000");
    if (signature === this.geometrySignature) return;
    this.geometrySignature = signature;
    this.shapes = shapes;
    this.geometryLayer.selectAll("path.mission").data(shapes.filter((s) => !s.point), (s) => s.id)
      .join("path")
      .attr("class", (s) => `mission status-${s.status}${s.id === selected ? " selected" : ""}${s.area ? " area" : ""}`)
      .attr("data-mission-id", (s) => s.id)
      .attr("d", (s) => "M" + s.xy.map((p) => p.join(",")).join("L") + (s.area ? "Z" : ""))
      .on("click", (e, s) => this.missionClicked(e, s.id))
      .selectAll("title").data((s) => [s]).join("title").text((s) => `Mission ${s.id} (${s.kind}): ${s.tasks} task(s), ${s.status}`);
    this.drawScreenLayers();
  }

  // A track point as "x,y", projected once (a point keeps its text while it is kept).
  projected(p) {
    if (p.xy === undefined) p.xy = this.projection.project(p[1], p[2]).map((v) => v.toFixed(1)).join(",");
    return p.xy;
  }

  // Tracks and planned routes (zoomed group), then vehicles (screen space).
  drawMoving() {
    if (!this.projection) return;
    const run = this.model.view();
    const live = this.model.isLive();
    const tracks = [];
    for (const [id, points] of this.model.tracks) {
      const shown = live ? points : points.filter((p) => p[0] <= run.time);
      if (shown.length > 1) tracks.push({ id, d: "M" + shown.map((p) => this.projected(p)).join("L") });
    }
    this.trackLayer.selectAll("path").data(tracks, (t) => t.id).join("path").attr("class", "track").attr("d", (t) => t.d);
    // The CCS's plan: each vehicle's assigned tasks by step, from where it is.
    const plans = new Map();
    for (const t of run.tasks.values()) {
      if (t.status !== "assigned" || !t.agent) continue;
      const m = run.missions.get(t.mission);
      if (!m || !m.points || !m.points.length) continue;
      if (!plans.has(t.agent)) plans.set(t.agent, []);
      plans.get(t.agent).push({ step: t.step, points: m.points });
    }
    const routes = [];
    for (const [agent, steps] of plans) {
      const v = run.vehicles.get(agent);
      if (!v) continue;
      steps.sort((a, b) => a.step - b.step);
      const xy = [this.projection.project(v.lat, v.lon)];
      for (const s of steps) for (const p of s.points) xy.push(this.projection.project(p[0], p[1]));
      routes.push({ id: agent, d: "M" + xy.map((p) => p.join(",")).join("L") });
    }
    this.routeLayer.selectAll("path").data(routes, (r) => r.id).join("path").attr("class", "route").attr("d", (r) => r.d);
    if (live && this.model.followed) {
      const v = run.vehicles.get(this.model.followed);
      if (v) {
        const [x, y] = this.projection.project(v.lat, v.lon);
        this.svg.call(this.zoom.translateTo, x, y);
        return;  // the zoom handler draws the screen layers
      }
    }
    this.drawScreenLayers();
  }

  drawScreenLayers() {
    if (!this.projection) return;
    const t = this.transform;
    const run = this.model.view();
    // Points and the grid change only with the zoom, the size or the geometry: a
    // vehicles event leaves them alone.
    const key = `${t.x},${t.y},${t.k},${this.width},${this.height}`;
    if (key !== this.drawnKey || this.shapes !== this.drawnShapes || this.model.selectedMission !== this.drawnSelection) {
      this.drawnKey = key;
      this.drawnShapes = this.shapes;
      this.drawnSelection = this.model.selectedMission;
      this.drawPoints();
      this.drawGrid();
      if (this.hooks.screen) this.hooks.screen();
    }
    const vehicles = [...run.vehicles.values()];
    const g = this.vehicleLayer.selectAll("g.vehicle").data(vehicles, (v) => v.id).join((enter) => {
      const e = enter.append("g").attr("class", "vehicle").attr("data-map-vehicle-id", (v) => v.id);
      e.append("path").attr("class", "icon").attr("d", "M0,-11L7,8L0,4L-7,8Z");
      e.append("text").attr("class", "label").attr("x", 10).attr("y", -8);
      e.on("click", (ev, v) => {
        ev.stopPropagation();
        if (!(this.hooks.vehicle && this.hooks.vehicle(ev))) this.model.follow(v.id);
      });
      return e;
    });
    g.attr("transform", (v) => {
      const [x, y] = this.projection.project(v.lat, v.lon);
      return `translate(${t.applyX(x)},${t.applyY(y)})`;
    }).classed("followed", (v) => v.id === this.model.followed);
    g.select("path.icon").attr("transform", (v) => `rotate(${v.heading ?? 0})`);
    g.select("text.label").text((v) => v.task ? `${v.id} → ${v.task}` : v.id);
  }

  drawPoints() {
    const t = this.transform;
    const selected = this.model.selectedMission;
    const points = (this.shapes || []).filter((s) => s.point);
    this.pointLayer.selectAll("circle.mission").data(points, (s) => s.id).join((enter) => enter.append("circle")
      .on("click", (e, s) => this.missionClicked(e, s.id)).call(this.pointDrag(0)))
      .attr("class", (s) => `mission status-${s.status}${s.id === selected ? " selected" : ""}`)
      .attr("data-mission-id", (s) => s.id)
      .attr("r", 7)
      .attr("cx", (s) => t.applyX(s.xy[0][0])).attr("cy", (s) => t.applyY(s.xy[0][1]))
      .selectAll("title").data((s) => [s]).join("title").text((s) => `Mission ${s.id} (${s.kind}): ${s.tasks} task(s), ${s.status}`);
  }

  // Grid lines every "nice" number of metres (about 100 px apart) and a scale bar.
  drawGrid() {
    const [w, h] = this.size();
    const t = this.transform;
    const step = niceBelow(120 / t.k);
    const x0 = t.invertX(0), x1 = t.invertX(w), y0 = t.invertY(0), y1 = t.invertY(h);
    const xs = d3.range(Math.ceil(x0 / step) * step, x1, step);
    const ys = d3.range(Math.ceil(y0 / step) * step, y1, step);
    this.gridLayer.selectAll("line.gx").data(xs.length < 200 ? xs : []).join("line").attr("class", "gx")
      .attr("x1", (x) => t.applyX(x)).attr("x2", (x) => t.applyX(x)).attr("y1", 0).attr("y2", h);
    this.gridLayer.selectAll("line.gy").data(ys.length < 200 ? ys : []).join("line").attr("class", "gy")
      .attr("y1", (y) => t.applyY(y)).attr("y2", (y) => t.applyY(y)).attr("x1", 0).attr("x2", w);
    const bar = niceBelow(150 / t.k);
    this.scaleBar.attr("transform", `translate(16,${h - 18})`);
    this.scaleBar.selectAll("rect").data([bar]).join("rect").attr("width", bar * t.k).attr("height", 5);
    this.scaleBar.selectAll("text").data([bar]).join("text").attr("y", -5)
      .text(`${formatMetres(bar)} (grid ${formatMetres(step)})`);
  }
}
