// The live controller as the graphical editor needs it: every element with its parent
// composite, each primitive whole (points, radius, width, name) so that moving one point
// can write the whole `update mission`, and the arcs (the state's summary has none).
// Read from the engine's own document, GET /api/v1/documents/controller.xml.
const kKinds = { TRAVEL: ["visit point", "visit line", "sweep area"], TRACK: ["loiter point", "patrol line", "patrol area"] };

function number(e, name) {
  const v = e.getAttribute(name);
  return v == null || v === "" ? null : Number(v);
}

export function emptyController() {
  return { missions: new Map(), transitions: new Map(), iarcs: new Map(), oarcs: new Map(), tokens: new Map(), tokened: new Set() };
}

// An IARC's CONDITION and ACTION as the text writer takes them (rpl-text.js): what a
// regrouping adds again.
function arcTest(e) {
  const cond = [...e.children].find((k) => k.tagName === "CONDITION");
  const action = [...e.children].find((k) => k.tagName === "ACTION");
  let condition = { status: "done", scope: "task" };
  if (cond?.getAttribute("timer")) condition = { timer: Number(cond.getAttribute("timer")) };
  else if (cond?.getAttribute("signal")) condition = { signal: cond.getAttribute("signal") };
  else if (cond) condition = { status: cond.getAttribute("onStatus"), scope: cond.getAttribute("scope") || "task" };
  return { condition, remove: action?.getAttribute("remove") || "one", clear: action?.getAttribute("clear") === "true" };
}

// {missions: id -> {id, name, parent, primitive|null}, transitions, iarcs (with condition,
// remove, clear), oarcs, tokens: task -> mission (TOKEN and TASK), tokened: the TOKENs' task ids}
export function readControllerXml(text) {
  const c = emptyController();
  const doc = new DOMParser().parseFromString(text, "application/xml");
  const walk = (node, parent) => {
    for (const e of node.children) {
      const id = e.getAttribute("id");
      switch (e.tagName) {
        case "MISSION": {
          const mid = e.getAttribute("mid");
          const body = [...e.children].find((k) => kKinds[k.tagName]);
          let primitive = null;
          if (body) {
            primitive = {
              kind: kKinds[body.tagName][Number(body.getAttribute("DIMENSION")) || 0],
              points: [...body.children].filter((p) => p.tagName === "POINT")
                .map((p) => { const alt = number(p, "ALT"); return alt == null ? [number(p, "LAT"), number(p, "LON")] : [number(p, "LAT"), number(p, "LON"), alt]; }),
            };
            if (number(body, "RADIUS") != null) primitive.radius = number(body, "RADIUS");
            if (number(body, "WIDTH") != null) primitive.width = number(body, "WIDTH");
            if (body.getAttribute("SIGNAL")) primitive.signal = body.getAttribute("SIGNAL");
          }
          c.missions.set(mid, { id: mid, name: e.getAttribute("name"), parent, primitive });
          if (!body) walk(e, mid);
          break;
        }
        case "TRANSITION": c.transitions.set(id, { id, parent }); break;
        case "IARC": c.iarcs.set(id, { id, parent, mission: e.getAttribute("mission"), transition: e.getAttribute("transition"), ...arcTest(e) }); break;
        case "OARC": c.oarcs.set(id, { id, parent, mission: e.getAttribute("mission"), transition: e.getAttribute("transition") }); break;
        case "TOKEN": case "TASK":
          c.tokens.set(id, e.getAttribute("mid"));
          if (e.tagName === "TOKEN") c.tokened.add(id);
          break;
        default: break;
      }
    }
  };
  if (doc.documentElement && doc.documentElement.tagName === "MCL") walk(doc.documentElement, null);
  return c;
}
