// The timeline: patches (diamonds, coloured by outcome) and firings (ticks) on the run's
// time axis. The slider scrubs to an earlier time: the page asks the journal for what
// happened up to then (GET /api/v1/history?to=T) and the map and tables show that state
// until "Back to live".
import { api } from "./api.js";

const d3 = window.d3;

export class TimelineView {
  constructor(parts, model) {
    this.p = parts;  // {svg, scrub, time, live, mode}
    this.model = model;
    this.svg = d3.select(parts.svg);
    this.axis = this.svg.append("g").attr("class", "axis");
    this.marks = this.svg.append("g").attr("class", "marks");
    this.cursor = this.svg.append("line").attr("class", "cursor");
    this.request = 0;
    model.on("time", () => this.drawSoon());
    model.on("patches", () => this.drawSoon());
    model.on("view", () => this.drawSoon());
    parts.scrub.addEventListener("input", () => this.scrub(Number(parts.scrub.value)));
    parts.live.addEventListener("click", () => {
      model.showLive();
      parts.live.disabled = true;
      parts.mode.textContent = "live";
    });
    this.scheduled = false;
  }

  // Drawn once per frame at most: a stream of events must not redraw every mark each.
  drawSoon() {
    if (this.scheduled) return;
    this.scheduled = true;
    requestAnimationFrame(() => { this.scheduled = false; this.draw(); });
  }

  draw() {
    const live = this.model.live;
    const end = Math.max(live.time, 1);
    const width = this.p.svg.getBoundingClientRect().width || 600;
    const x = d3.scaleLinear().domain([0, end]).range([10, width - 10]);
    this.axis.attr("transform", "translate(0,40)").call(d3.axisBottom(x).ticks(Math.max(2, width / 90)).tickFormat((t) => `${t} s`));
    const firings = this.model.firings.slice(-2000);
    this.marks.selectAll("line.firing").data(firings).join("line").attr("class", "firing")
      .attr("x1", (f) => x(f.time)).attr("x2", (f) => x(f.time)).attr("y1", 22).attr("y2", 36)
      .selectAll("title").data((f) => [f]).join("title").text((f) => `${f.transition} fired at ${f.time.toFixed(2)} s`);
    const patches = [...this.model.patches.values()].filter((p) => p.time != null || p.submitted);
    this.marks.selectAll("path.patch").data(patches, (p) => p.number).join("path")
      .attr("class", (p) => `patch patch-${p.status}`)
      .attr("d", (p) => `M${x(p.time ?? p.submitted)},4l6,7l-6,7l-6,-7z`)
      .selectAll("title").data((p) => [p]).join("title").text((p) => `patch ${p.number} by ${p.author || "(folder)"}: ${p.status}`);
    const shown = this.model.view().time;
    this.cursor.attr("x1", x(shown)).attr("x2", x(shown)).attr("y1", 0).attr("y2", 40);
    this.p.scrub.max = String(end);
    if (this.model.isLive()) this.p.scrub.value = String(end);
    this.p.time.textContent = `${shown.toFixed(2)} s`;
  }

  async scrub(time) {
    const mine = ++this.request;
    this.p.mode.textContent = `at ${time.toFixed(2)} s (scrubbed)`;
    this.p.live.disabled = false;
    const history = await api.history(0, time);
    if (mine !== this.request) return;  // a later position was asked for meanwhile
    this.model.showPast(time, history);
  }
}
