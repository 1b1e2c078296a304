// The page's text syntax writer and reader (server/page/js/rpl-text.js) against cslc's:
// what `cslc to-text` prints is read by the page and written back unchanged, and a draft
// the page writes is what cslc to-text prints for it. No browser.
//   CSLC=build/tools/cslc/cslc node --test tests/page/rpl-text.test.mjs
import { test } from "node:test";
import assert from "node:assert/strict";
import { spawnSync } from "node:child_process";
import { mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { source } from "./harness.mjs";
import { readDocument, commandText, elementText } from "../../server/page/js/rpl-text.js";

const cslc = process.env.CSLC;
assert.ok(cslc, "set CSLC to the cslc binary");

// The page's printing of a whole document, as its draft and "Save as controller" write it.
function print(doc) {
  if (!doc.items.length) return `${doc.kind} {}\n`;
  const line = doc.kind === "rpl" ? (c) => `  ${commandText(c)}` : (e) => `  ${elementText(e, "  ")}`;
  return `${doc.kind} {\n${doc.items.map(line).join("\n")}\n}\n`;
}

// The golden to-text cases (tests/golden/to-text: each `.expected` is what `cslc to-text`
// printed for its file, checked by the golden test) cover every element, condition,
// primitive option, RPL command, signal and id form.
test("the page writes back unchanged what cslc to-text prints for each golden to-text case", () => {
  const dir = join(source, "tests/golden/to-text");
  let compared = 0;
  for (const name of readdirSync(dir).filter((n) => n.endsWith(".expected")).sort()) {
    const m = /^exit: 0\n--- stdout\n([\s\S]*)--- stderr\n/.exec(readFileSync(join(dir, name), "utf8"));
    if (!m) continue;
    const doc = readDocument(m[1]);
    assert.ok(doc.ok, `${name}: line ${doc.line}: ${doc.error}`);
    assert.equal(print(doc), m[1], name);
    ++compared;
  }
  assert.ok(compared >= 25, `only ${compared} cases compared`);
});

// And cslc itself, on a draft as the page draws it.
test("cslc to-text prints a drawn draft unchanged", () => {
  const draft = "rpl {\n" + [
    { op: "add", into: null, element: { type: "mission", id: "visit1", name: "Point \"C\"", primitive: { kind: "visit point", points: [[35.7123456, -120.7706369]] } } },
    { op: "add", into: "Z", element: { type: "mission", id: "zone1", name: null, primitive: { kind: "patrol area", points: [[35.7, -120.7], [35.71, -120.7, 120], [35.71, -120.69]], radius: 50, width: 30.5 } } },
    { op: "add", into: null, element: { type: "transition", id: "t1" } },
    { op: "add", into: null, element: { type: "iarc", id: "a1", mission: "visit1", transition: "t1", condition: { status: "done", scope: "mission" }, remove: "all" } },
    { op: "add", into: null, element: { type: "iarc", id: "a2", mission: "zone1", transition: "t1", condition: { timer: 20 }, remove: "one" } },
    { op: "add", into: null, element: { type: "oarc", id: "o1", transition: "t1", mission: "7" } },
    { op: "add", into: null, element: { type: "token", id: "k1", mission: "visit1" } },
    { op: "update", element: { type: "mission", id: "sector 7", name: null, primitive: { kind: "loiter point", points: [[1, 2]], radius: 20 } } },
    { op: "delete", kind: "mission", id: "done" },
  ].map((c) => `  ${commandText(c)}`).join("\n") + "\n}\n";
  const dir = mkdtempSync(join(tmpdir(), "csl-rpl-text-"));
  try {
    writeFileSync(join(dir, "draft.csl"), draft);
    const r = spawnSync(cslc, ["to-text", join(dir, "draft.csl")], { encoding: "utf8" });
    assert.equal(r.status, 0, r.stderr);
    assert.equal(r.stdout, draft);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});

test("a draft the page cannot read says where", () => {
  const doc = readDocument("rpl {\n  add mission x = visit point (1, 2);\n  add mission y = (1, 2);\n}\n");
  assert.equal(doc.ok, false);
  assert.equal(doc.line, 3);
  assert.match(doc.error, /expected 'visit' or 'sweep' or 'loiter' or 'patrol', found '\('/);
});
