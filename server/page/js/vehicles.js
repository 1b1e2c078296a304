// The vehicles panel: each vehicle's status, current task, distance flown (as reported
// to the server since it started) and the age of its last report in the run's time,
// stale (highlighted) after kStaleSeconds. Each row is the vehicle's element:
// data-vehicle-id, with data-lat, data-lon, data-heading and data-stale.
import { kStaleSeconds } from "./model.js";
import { formatMetres } from "./projection.js";

const d3 = window.d3;

export class VehiclesView {
  constructor(tbody, model) {
    this.tbody = d3.select(tbody);
    this.model = model;
    this.drawnAt = null;
    for (const topic of ["vehicles", "view", "follow"]) model.on(topic, () => this.draw());
    // The ages grow with the run's time (a cycle event); a vehicles event drew already.
    model.on("time", () => { if (this.model.view().time !== this.drawnAt) this.draw(); });
  }

  draw() {
    const run = this.model.view();
    this.drawnAt = run.time;
    const vehicles = [...run.vehicles.values()].sort((a, b) => a.id.localeCompare(b.id));
    const rows = this.tbody.selectAll("tr").data(vehicles, (v) => v.id).join((enter) => {
      const tr = enter.append("tr").attr("data-vehicle-id", (v) => v.id);
      for (let i = 0; i < 5; ++i) tr.append("td");
      tr.on("click", (e, v) => this.model.follow(v.id));
      return tr;
    });
    rows.each(function (v) {
      const age = Math.max(0, run.time - (v.reported ?? run.time));
      const stale = age > kStaleSeconds;
      this.setAttribute("data-lat", v.lat);
      this.setAttribute("data-lon", v.lon);
      this.setAttribute("data-heading", v.heading ?? "");
      this.setAttribute("data-stale", stale ? "true" : "false");
      this.classList.toggle("stale", stale);
      const cells = this.children;
      cells[0].textContent = v.id;
      cells[1].textContent = v.status || "";
      cells[2].textContent = v.task || "";
      cells[3].textContent = formatMetres(v.distance || 0);
      cells[4].textContent = `${age.toFixed(1)} s${stale ? " (stale)" : ""}`;
    });
    rows.classed("followed", (v) => v.id === this.model.followed);
  }
}
