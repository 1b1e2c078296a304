// The RPL text syntax (docs/SYNTAX.md) as the graphical editor writes and reads it:
// commands printed in the canonical form `cslc to-text` writes (so a drawn draft is
// already canonical), and a small reader of patches and controllers that gives each
// top-level command (or element) with its place in the text. The server's reader stays
// the judge: this one only has to understand what the page draws; what it cannot read
// is shown as "the draft does not parse" and the drawing waits for a text it can read.

const kKeywords = new Set(["mcl", "rpl", "mission", "transition", "iarc", "oarc", "token", "task",
  "visit", "sweep", "loiter", "patrol", "point", "line", "area", "alt", "radius", "width", "reference",
  "when", "scope", "timer", "remove", "one", "all", "todo", "assigned", "done", "cancelled", "in",
  "add", "into", "delete", "update", "signal", "at", "clear"]);
const kNumber = /^[+-]?(\d+(\.\d+)?|\.\d+)([eE][+-]?\d+)?$/;
const kIdentifier = /^[A-Za-z_][A-Za-z0-9_]*$/;

export const kPrimitives = ["visit point", "visit line", "sweep area", "loiter point", "patrol line", "patrol area"];

// The fewest points each primitive needs (the checker's rule, docs/SYNTAX.md).
export function pointsNeeded(kind) {
  return kind.endsWith("point") ? 1 : kind.endsWith("line") ? 2 : 3;
}

export function quote(text) {
  return '"' + text.replace(/[\\"\n\r\t]/g, (c) => ({ "\\": "\\\\", '"': '\\"', "\n": "\\n", "\r": "\\r", "\t": "\\t" }[c])) + '"';
}

// An id bare when it reads back as the same id, else quoted (format_id).
export function formatId(id) {
  return kNumber.test(id) || (kIdentifier.test(id) && !kKeywords.has(id)) ? id : quote(id);
}

// csl::format_number: the shortest text that reads back exactly (fmt's "{}"), 0 for -0.
// The page's numbers (degrees rounded to 7 decimals, metres) never reach the range
// where fmt and JavaScript choose exponents differently (>= 1e16 or < 1e-4).
export function formatNumber(v) {
  return v === 0 ? "0" : String(v);
}

function pointText([lat, lon, alt]) {
  return `(${formatNumber(lat)}, ${formatNumber(lon)}${alt != null ? ` alt ${formatNumber(alt)}` : ""})`;
}

export function primitiveText(p) {
  const where = p.signal != null ? `at signal ${formatId(p.signal)}` : p.points.map(pointText).join(" ");
  return `${p.kind} ${where}${p.radius != null ? ` radius ${formatNumber(p.radius)}` : ""}` +
         `${p.width != null ? ` width ${formatNumber(p.width)}` : ""}`;
}

function conditionText(c) {
  if (c.timer != null) return `timer ${formatNumber(c.timer)}`;
  if (c.signal != null) return `signal ${formatId(c.signal)}`;
  return `${c.status} scope ${c.scope || "task"}`;
}

// One element in the canonical form; a composite's children on lines of their own,
// transitions, iarcs, oarcs then missions (the canonical order).
export function elementText(e, indent = "") {
  switch (e.type) {
    case "mission": {
      const head = `mission ${formatId(e.id)}${e.name != null ? " " + quote(e.name) : ""}`;
      if (e.primitive) return `${head} = ${primitiveText(e.primitive)};`;
      if (!e.children.length) return `${head} {}`;
      const order = ["transition", "iarc", "oarc", "mission"];
      const children = [...e.children].sort((a, b) => order.indexOf(a.type) - order.indexOf(b.type));
      return `${head} {\n${children.map((c) => `${indent}  ${elementText(c, indent + "  ")}`).join("\n")}\n${indent}}`;
    }
    case "transition": return `transition ${formatId(e.id)};`;
    case "iarc": return `iarc ${formatId(e.id)}: ${formatId(e.mission)} -> ${formatId(e.transition)} when ` +
                        `${conditionText(e.condition)} remove ${e.remove || "one"}${e.clear ? " clear" : ""};`;
    case "oarc": return `oarc ${formatId(e.id)}: ${formatId(e.transition)} -> ${formatId(e.mission)};`;
    case "token": case "task": return `${e.type} ${formatId(e.id)} in ${formatId(e.mission)};`;
    default: throw new Error(`unknown element ${e.type}`);
  }
}

export function commandText(c, indent = "  ") {
  if (c.op === "delete") return `delete ${c.kind ? c.kind + " " : ""}${formatId(c.id)};`;
  if (c.op === "update") return `update ${elementText(c.element, indent)}`;
  return `add ${c.into != null ? `into ${formatId(c.into)}: ` : ""}${elementText(c.element, indent)}`;
}

// --- reading ---

const kToken = /\s+|\/\/[^\n]*|\/\*[\s\S]*?\*\/|("(?:[^"\\\n]|\\.)*")|([+-]?(?:\d+(?:\.\d+)?|\.\d+)(?:[eE][+-]?\d+)?)|([A-Za-z_][A-Za-z0-9_]*)|(->|[{}();:,=])/y;

function tokenize(text) {
  const tokens = [];
  kToken.lastIndex = 0;
  while (kToken.lastIndex < text.length) {
    const at = kToken.lastIndex;
    const m = kToken.exec(text);
    if (!m) throw new ReadError(`unexpected character '${text[at]}'`, at);
    const [all, string, number, word, punct] = m;
    if (string) tokens.push({ t: "id", v: JSON.parse(string), at, end: at + all.length, quoted: true });
    else if (number) tokens.push({ t: "number", v: number, at, end: at + all.length });
    else if (word) tokens.push({ t: kKeywords.has(word) ? "kw" : "id", v: word, at, end: at + all.length });
    else if (punct) tokens.push({ t: "p", v: punct, at, end: at + all.length });
  }
  return tokens;
}

class ReadError extends Error {
  constructor(message, at) { super(message); this.at = at; }
}

class Reader {
  constructor(text) { this.text = text; this.tokens = tokenize(text); this.i = 0; }
  peek(k = 0) { return this.tokens[this.i + k]; }
  is(v, k = 0) { const t = this.peek(k); return t && (t.t === "kw" || t.t === "p") && t.v === v; }
  fail(what) {
    const t = this.peek();
    throw new ReadError(`expected ${what}${t ? `, found '${t.v}'` : " before the end"}`, t ? t.at : this.text.length);
  }
  take(v) { if (!this.is(v)) this.fail(`'${v}'`); return this.tokens[this.i++]; }
  id() {
    const t = this.peek();
    if (!t || (t.t !== "id" && t.t !== "number")) this.fail("an id");
    this.i++;
    return t.v;
  }
  number() {
    const t = this.peek();
    if (!t || t.t !== "number") this.fail("a number");
    this.i++;
    return Number(t.v);
  }
  word(options) {
    const t = this.peek();
    if (!t || t.t !== "kw" || !options.includes(t.v)) this.fail(options.map((o) => `'${o}'`).join(" or "));
    this.i++;
    return t.v;
  }

  element() {
    const kind = this.word(["mission", "transition", "iarc", "oarc", "token", "task"]);
    if (kind === "transition") { const id = this.id(); this.take(";"); return { type: kind, id }; }
    if (kind === "token" || kind === "task") {
      const id = this.id(); this.take("in"); const mission = this.id(); this.take(";");
      return { type: kind, id, mission };
    }
    if (kind === "oarc") {
      const id = this.id(); this.take(":"); const transition = this.id(); this.take("->"); const mission = this.id(); this.take(";");
      return { type: kind, id, transition, mission };
    }
    if (kind === "iarc") return this.iarc();
    const id = this.id();
    const next = this.peek();
    const name = next && next.quoted && (this.is("=", 1) || this.is("{", 1)) ? this.id() : null;
    if (this.is("{")) {
      this.take("{");
      const children = [];
      while (!this.is("}")) children.push(this.element());
      this.take("}");
      return { type: "mission", id, name, children };
    }
    this.take("=");
    const primitive = this.primitive();
    this.take(";");
    return { type: "mission", id, name, primitive };
  }

  iarc() {
    const id = this.id(); this.take(":"); const mission = this.id(); this.take("->"); const transition = this.id();
    this.take("when");
    let condition;
    if (this.is("timer")) { this.i++; condition = { timer: this.number() }; }
    else if (this.is("signal")) { this.i++; condition = { signal: this.id() }; }
    else {
      condition = { status: this.word(["todo", "assigned", "done", "cancelled"]), scope: "task" };
      if (this.is("scope")) { this.i++; condition.scope = this.word(["task", "mission"]); }
    }
    let remove = "one";
    if (this.is("remove")) { this.i++; remove = this.word(["one", "all"]); }
    const clear = this.is("clear") ? (this.i++, true) : false;
    this.take(";");
    return { type: "iarc", id, mission, transition, condition, remove, clear };
  }

  primitive() {
    const first = this.word(["visit", "sweep", "loiter", "patrol"]);
    const second = this.word({ visit: ["point", "line"], sweep: ["area"], loiter: ["point"], patrol: ["line", "area"] }[first]);
    const p = { kind: `${first} ${second}`, points: [] };
    if (this.is("at")) { this.i++; this.take("signal"); p.signal = this.id(); }
    else {
      while (this.is("(")) {
        this.take("(");
        const point = [this.number()];
        this.take(",");
        point.push(this.number());
        if (this.is("alt")) { this.i++; point.push(this.number()); }
        this.take(")");
        p.points.push(point);
      }
      if (!p.points.length) this.fail("a point '('");
    }
    for (;;) {
      if (this.is("radius")) { this.i++; p.radius = this.number(); }
      else if (this.is("width")) { this.i++; p.width = this.number(); }
      else if (this.is("reference")) { this.i++; this.id(); }
      else break;
    }
    return p;
  }

  command() {
    const op = this.word(["add", "delete", "update"]);
    if (op === "delete") {
      const kind = ["mission", "transition", "iarc", "oarc", "token", "task"].find((k) => this.is(k)) || null;
      if (kind) this.i++;
      const id = this.id();
      this.take(";");
      return { op, kind, id };
    }
    if (op === "update") return { op, element: this.element() };
    let into = null;
    if (this.is("into")) { this.i++; into = this.id(); this.take(":"); }
    return { op, into, element: this.element() };
  }
}

// A document's text -> {ok, kind: "rpl"|"mcl", items, open, close} where each item is a
// command (rpl) or an element (mcl) with `start`/`end` offsets, `open` the offset after
// the document's `{` and `close` that of its `}`; or {ok: false, error, line}.
export function readDocument(text) {
  try {
    const r = new Reader(text);
    const kind = r.word(["rpl", "mcl"]);
    const open = r.take("{").end;
    const items = [];
    while (!r.is("}")) {
      const start = r.peek() ? r.peek().at : text.length;
      const item = kind === "rpl" ? r.command() : r.element();
      items.push({ ...item, start, end: r.tokens[r.i - 1].end });
    }
    const close = r.take("}").at;
    if (r.peek()) r.fail("the end after '}'");
    return { ok: true, kind, items, open, close };
  } catch (e) {
    if (!(e instanceof ReadError)) throw e;
    return { ok: false, error: e.message, line: text.slice(0, e.at).split("\n").length };
  }
}

// Every id a command or element declares or names (for proposing unused ones).
export function idsIn(items, into = new Set()) {
  const visit = (e) => {
    for (const k of ["id", "mission", "transition", "into"]) if (e[k] != null) into.add(String(e[k]));
    if (e.element) visit(e.element);
    for (const c of e.children || []) visit(c);
  };
  for (const item of items) visit(item);
  return into;
}
