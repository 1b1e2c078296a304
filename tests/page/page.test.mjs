// The operator page in a real browser (docs/PAGE.md): Debian's chromium driven by
// playwright-core against cslrun --sim --serve on an ephemeral port, one server per test.
//   CSLRUN=build/tools/cslrun/cslrun node --test tests/page/page.test.mjs
import { describe, test, before, after } from "node:test";
import assert from "node:assert/strict";
import { readdirSync, readFileSync } from "node:fs";
import { spawnSync } from "node:child_process";
import { launchBrowser, makeUsers, startServer, tempDir, source, join, rmSync, writeFileSync } from "./harness.mjs";

const cslrun = process.env.CSLRUN;
assert.ok(cslrun, "set CSLRUN to the cslrun binary");
const cslc = process.env.CSLC;
assert.ok(cslc, "set CSLC to the cslc binary");

const fig5 = ["--fleet", join(source, "examples/fleets/two-uavs.xml"),
              "--initial", join(source, "examples/fig5-constrained-concurrency.xml"), "--speed", "5"];
// Figure 5 paced fast: the test that draws a net waits for the fleet to fly it.
const fig5Fast = fig5.map((a, i) => (fig5[i - 1] === "--speed" ? "100" : a));
// And slow: the test that groups mission 1 needs its tasks assigned (not yet done).
const fig5Slow = fig5.map((a, i) => (fig5[i - 1] === "--speed" ? "2" : a));
const zones = ["--fleet", join(source, "examples/fleets/two-uavs.xml"),
               "--initial", join(source, "tests/server/data/zones.csl"), "--speed", "5"];
// Generous: the machine may be loaded. 15 s was not enough for Figure 5's first
// assignment at speed 5 to show (#tasks ... [data-status='assigned']) while the DDS
// process tests ran beside it on two busy cores (2026-12-16); a wait ends when its
// condition holds, so this costs nothing when the page is on time.
const kWait = 30000;

let dir, browser, users;
const servers = [];

before(async () => {
  dir = tempDir();
  users = makeUsers(cslrun, dir, [["viewer", "viewer"], ["ann", "operator"], ["zed", "operator", "--scope", "Z"], ["ada", "admin"]]);
  browser = await launchBrowser();
});

after(async () => {
  for (const s of servers) await s.stop();
  if (browser) await browser.close();
  rmSync(dir, { recursive: true, force: true });
});

// A fresh server and a page logged in as `who` through /?token=.
// `slowControllerMs`: every answer of GET /api/v1/documents/controller.xml comes that much
// later, so the drawing (its own DOT) is ahead of the document the tools read.
async function open(args, who, { slowControllerMs = 0 } = {}) {
  const server = await startServer(cslrun, dir, [...args, "--users", users.file]);
  servers.push(server);
  const context = await browser.newContext();  // a cookie jar of its own
  if (slowControllerMs > 0) {
    await context.route("**/api/v1/documents/controller.xml", async (route) => {
      await new Promise((resolve) => setTimeout(resolve, slowControllerMs));
      await route.continue().catch(() => {});  // the page may be closed by then
    });
  }
  const page = await context.newPage();
  page.setDefaultTimeout(kWait);
  const errors = [];
  page.on("pageerror", (e) => errors.push(e.message));
  await page.goto(`${server.base}/?token=${users.tokens[who]}`);
  assert.equal(new URL(page.url()).search, "", "the token left the address");
  // A cslrun built without the page's libraries (server/page/node_modules) serves a page
  // that says so and draws nothing: fail now with its words, not after every wait's bound.
  const fatal = await page.evaluate(() => document.querySelector("p.fatal")?.textContent ?? "");
  assert.equal(fatal, "", "the page cannot start");
  return { server, page, errors, context };
}

async function finish({ server, page, errors, context }) {
  await context.close();
  await server.stop();
  assert.deepEqual(errors, [], "the page threw");
}

async function typePatch(page, text) {
  await page.fill("#patch-editor", text);
}

// --- the graphical editor ---

// A click at a fraction of #map's width and height.
async function clickMap(page, fx, fy, { double = false } = {}) {
  const box = await page.locator("#map").boundingBox();
  const x = box.x + box.width * fx, y = box.y + box.height * fy;
  if (double) await page.mouse.dblclick(x, y);
  else await page.mouse.click(x, y);
}

// A click on an element of the controller's drawing. The drawing is replaced when the run
// changes (every 0.5 s at most): a click on a node just replaced is lost, so it is
// clicked again until the editor's status says it was taken.
async function clickNet(page, selector) {
  for (let attempt = 0; attempt < 5; ++attempt) {
    const before = await page.textContent("#draw-status");
    await page.locator(`#net ${selector}`).dispatchEvent("click");
    const taken = await page.waitForFunction((b) => document.querySelector("#draw-status").textContent !== b, before, { timeout: 2000 })
      .then(() => true, () => false);
    if (taken) return;
  }
  assert.fail(`the click on ${selector} was never taken`);
}

// Check, and what it said: {state, errors: [diagnostic texts], text}.
async function checkDraft(page) {
  await page.click("#patch-check");
  await page.waitForSelector("#patch-result:is(.result-checked, .result-warned, .result-refused)");
  return page.evaluate(() => ({
    state: document.querySelector("#patch-result").dataset.state,
    errors: [...document.querySelectorAll("#patch-result li.diag-error")].map((li) => li.textContent),
    text: document.querySelector("#patch-result").textContent,
  }));
}

// What `cslc to-text` prints for a text.
function cslcConvert(command, text) {
  const file = join(dir, `draft-${process.pid}-${Math.random().toString(36).slice(2)}.csl`);
  writeFileSync(file, text);
  const r = spawnSync(cslc, [command, file], { encoding: "utf8" });
  assert.equal(r.status, 0, r.stderr);
  return r.stdout;
}
const cslcToText = (text) => cslcConvert("to-text", text);
const cslcToXml = (text) => cslcConvert("to-xml", text);

const controllerXml = (page) => page.evaluate(async () => (await fetch("/api/v1/documents/controller.xml")).text());
const idsOf = (xml) => [...xml.matchAll(/<(MISSION mid|TRANSITION id|IARC id|OARC id|TOKEN mid="[^"]*" id)="([^"]*)"/g)].map((m) => `${m[1].split(" ")[0]}:${m[2]}`).sort();

// Two at a time: each has its own server and browser context. Each wait is bounded
// (kWait), each test by kTestTimeout, all of them by the suite's timeout.
const kTestTimeout = 90000;
describe("the operator page", { concurrency: 2, timeout: 170000 }, () => {
test("logging in through /?token= shows the two vehicles of Figure 5 moving, the tasks and the patch hooks", { timeout: kTestTimeout }, async () => {
  const run = await open(fig5, "ann");
  const { page } = run;
  await page.waitForFunction(() => document.querySelectorAll("[data-vehicle-id]").length === 2);
  await page.waitForFunction(() => document.querySelectorAll("[data-task-id]").length >= 2);
  for (const hook of ["#patch-editor", "#patch-check", "#patch-apply", "#patch-result", "#map"]) {
    assert.equal(await page.locator(hook).count(), 1, hook);
  }
  const positions = () => page.$$eval("[data-vehicle-id]", (rows) => rows.map((r) => `${r.dataset.lat},${r.dataset.lon}`));
  const first = await positions();
  await page.waitForFunction((before) => {
    const now = [...document.querySelectorAll("[data-vehicle-id]")].map((r) => `${r.dataset.lat},${r.dataset.lon}`);
    return now.every((p, i) => p !== before[i]);
  }, first);
  assert.equal(await page.locator("#map [data-map-vehicle-id]").count(), 2, "both vehicles are on the map");
  await page.waitForSelector("#net [data-transition-id='T1']");
  // Clicking a vehicle follows it.
  await page.click("#vehicles [data-vehicle-id='uav2']");
  await page.waitForSelector("#map [data-map-vehicle-id='uav2'].followed");
  await page.waitForSelector("#map-unfollow:has-text('uav2')");
  await finish(run);
});

test("a patch that adds a mission with a token shows its task in the table and on the map, and not when scrubbed back before it", { timeout: kTestTimeout }, async () => {
  const run = await open(fig5, "ann");
  const { page } = run;
  await page.waitForSelector("[data-task-id]");
  page.on("dialog", (d) => d.accept());
  await typePatch(page, "rpl {\n  add mission P = visit point (35.71, -120.77);\n  add token p1 in P;\n}\n");
  await page.click("#patch-apply");
  await page.waitForSelector("#patch-result [data-patch-number]");
  await page.waitForSelector("#tasks [data-task-id='p1']");
  await page.waitForSelector("#map [data-mission-id='P']");
  await page.waitForSelector("#patch-history [data-patch-number='1'].patch-applied");
  await page.waitForSelector("#patch-result.result-applied");
  // Clicking the mission in the controller selects it on the map and in the table.
  await page.click("#net [data-mission-id='P']");
  await page.waitForSelector("#map [data-mission-id='P'].selected");
  await page.waitForFunction(() => [...document.querySelectorAll("#tasks [data-task-id]")].map((r) => r.dataset.taskId).join() === "p1");
  await page.click("#task-filter-clear");
  await page.waitForSelector("#tasks [data-task-id='1']");
  // Scrubbed back before the patch, the table shows the run as it was then.
  await page.$eval("#timeline-scrub", (s) => { s.value = "0.5"; s.dispatchEvent(new Event("input")); });
  await page.waitForSelector("#timeline-mode:has-text('scrubbed')");
  await page.waitForSelector("#tasks [data-task-id='p1']", { state: "detached" });
  await page.waitForSelector("#tasks [data-task-id='1']");
  await page.click("#timeline-live");
  await page.waitForSelector("#tasks [data-task-id='p1']");
  await finish(run);
});

test("a patch with an error shows the diagnostic at its line", { timeout: kTestTimeout }, async () => {
  const run = await open(fig5, "ann");
  const { page } = run;
  await page.waitForSelector("[data-task-id]");
  await typePatch(page, "rpl {\n  add mission P = visit point (35.71, -120.77);\n  add token p1 in NOPE;\n}\n");
  await page.click("#patch-check");
  await page.waitForSelector("#patch-result.result-refused");
  await page.waitForSelector("#patch-gutter .diag-error[data-line='3']");
  await page.waitForSelector("#patch-highlight .code-line.diag-error[data-line='3']");
  const item = await page.textContent("#patch-result li[data-line='3']");
  assert.match(item, /NOPE/);
  assert.equal(await page.locator("#patch-gutter [data-line='2'].diag-error").count(), 0, "line 2 is not marked");
  await finish(run);
});

test("a delete whose check warns asks for confirmation, and cancelling applies nothing", { timeout: kTestTimeout }, async () => {
  const run = await open(fig5, "ann");
  const { page, server } = run;
  await page.waitForSelector("#tasks [data-task-id='1'][data-status='assigned']");
  let asked = "";
  page.on("dialog", (d) => { asked = d.message(); d.dismiss(); });
  await typePatch(page, "rpl {\n  delete mission 1;\n}\n");
  await page.click("#patch-apply");
  await page.waitForSelector("#patch-result.result-cancelled");
  assert.match(asked, /warned/);
  assert.match(await page.textContent("#patch-result"), /cancelled tasks: .*1/);
  const patches = await page.evaluate(async () => (await (await fetch("/api/v1/patches")).json()).patches);
  assert.deepEqual(patches, [], "no patch was submitted");
  assert.deepEqual(readdirSync(join(server.out, "rpl")).filter((f) => f.endsWith(".xml")), []);
  await finish(run);
});

test("a transition that fires is highlighted in the controller and marked on the timeline", { timeout: kTestTimeout }, async () => {
  const run = await open(fig5, "ann");
  const { page } = run;
  await page.waitForSelector("[data-task-id]");
  page.on("dialog", (d) => d.accept());
  // X fires 20 s of the run (4 s here) after the patch: after the page drew it.
  await typePatch(page, "rpl {\n  add mission Q = visit point (35.71, -120.77);\n  add transition X;\n" +
                        "  add iarc a1: Q -> X when timer 20 remove one;\n  add token q in Q;\n}\n");
  await page.click("#patch-apply");
  await page.waitForSelector("#net [data-transition-id='X']");
  const firingsBefore = await page.locator("#timeline line.firing").count();
  await page.waitForSelector("#net [data-transition-id='X'].fired");
  await page.waitForFunction((n) => document.querySelectorAll("#timeline line.firing").length > n, firingsBefore);
  await finish(run);
});

test("a viewer has no Apply", { timeout: kTestTimeout }, async () => {
  const run = await open(fig5, "viewer");
  const { page } = run;
  await page.waitForFunction(() => document.querySelectorAll("[data-vehicle-id]").length === 2);
  await page.waitForSelector("#role-note:has-text('viewer')");
  assert.equal(await page.locator("#patch-apply").count(), 0);
  assert.equal(await page.locator("#patch-check").isDisabled(), true);
  // A vehicle whose last report is more than 3 s of the run old is stale.
  const stale = await page.evaluate(() => {
    const { model } = window.cslPage;
    const v = model.live.vehicles.get("uav1");
    model.applyVehicles({ time: model.live.time + 4, vehicles: [{ ...v, reported: model.live.time }] });
    const row = (id) => document.querySelector(`#vehicles [data-vehicle-id='${id}']`);
    return [row("uav1").classList.contains("stale"), row("uav1").dataset.stale, row("uav2").dataset.stale];
  });
  assert.deepEqual(stale, [true, "true", "true"], "both are 4 s behind the run's time now");
  await finish(run);
});

test("an operator sees its scope, a patch outside it gets the server's refusal shown, and a gesture outside it is refused on the page", { timeout: kTestTimeout }, async () => {
  const run = await open(zones, "zed");
  const { page } = run;
  await page.waitForSelector("#net [data-composite][data-mission-id='Z'].in-scope");
  assert.match(await page.textContent("#role-note"), /inside Z/);
  await typePatch(page, "rpl {\n  add mission P = visit point (35.71, -120.77);\n}\n");
  await page.click("#patch-apply");
  await page.waitForSelector("#patch-result.result-refused");
  assert.match(await page.textContent("#patch-result"), /Refused by the server: .*outside your scope \(Z\)/);
  await page.waitForSelector("#patch-gutter .diag-error[data-line='2']");
  const patches = await page.evaluate(async () => (await (await fetch("/api/v1/patches")).json()).patches);
  assert.deepEqual(patches, []);
  // Drawing: into Z (proposed) is inside the scope; the top level and mission 7 are not,
  // and the page refuses those gestures with the reason, the draft unchanged.
  await page.click("#draft-new");
  assert.equal(await page.inputValue("#draw-into"), "Z");
  await page.click("#tool-visit-point");
  await clickMap(page, 0.4, 0.4);
  const draft = await page.inputValue("#patch-editor");
  assert.match(draft, /^rpl \{\n  add into Z: mission visit1 = visit point \([^)]*\);\n\}\n$/);
  assert.notEqual((await checkDraft(page)).state, "refused");
  // A composite added into Z groups what is drawn next.
  await page.click("#tool-composite");
  assert.equal(await page.inputValue("#draw-into"), "c1");
  await clickMap(page, 0.5, 0.4);  // the visit point tool is still chosen
  const grouped = await page.inputValue("#patch-editor");
  assert.match(grouped, /\n  add into Z: mission c1 \{\}\n  add into c1: mission visit2 = visit point \([^)]*\);\n\}\n$/);
  assert.equal(cslcToText(grouped), grouped);
  assert.notEqual((await checkDraft(page)).state, "refused", "inside Z for the server too");
  await page.selectOption("#draw-into", "");
  await clickMap(page, 0.6, 0.4);
  await page.waitForSelector("#draw-status[data-state='refused']");
  assert.match(await page.textContent("#draw-status"), /added at the top level, outside your scope \(Z\)/);
  await page.click("#tool-delete");
  await page.click("#map circle.mission[data-mission-id='7']");
  assert.match(await page.textContent("#draw-status"), /mission '7' is outside your scope \(Z\)/);
  assert.equal(await page.inputValue("#patch-editor"), grouped, "nothing refused reached the draft");
  // Grouping: Z1 (inside Z) into a new composite inside Z; mission 7 (outside) refused.
  await page.click("#draft-new");
  assert.equal(await page.inputValue("#draw-into"), "Z", "the composites the draft added are gone with it");
  await page.click("#tool-group");
  await page.click("#map circle.mission[data-mission-id='Z1']");
  await page.click("#group-make");
  assert.equal(await page.inputValue("#patch-editor"),
               "rpl {\n  delete mission Z1;\n  add into Z: mission c1 {}\n  add into c1: mission Z1 = visit point (35.72, -120.77);\n}\n");
  assert.notEqual((await checkDraft(page)).state, "refused", "inside Z for the server too");
  await page.click("#draft-new");
  await page.click("#map circle.mission[data-mission-id='7']");
  await page.click("#group-make");
  assert.match(await page.textContent("#draw-status"), /Refused: mission '7' is outside your scope \(Z\)/);
  assert.equal(await page.inputValue("#patch-editor"), "rpl {}\n");
  await finish(run);
});

// The "Checked by" first, then a whole net drawn in the same page (one server).
test("as an admin: the visit point tool and a click in the middle of the map put an add mission command in the draft and Check shows no error; a mission typed into the text is drawn; " +
     "a visit line of three clicks, a transition and two arcs that start it after the visit point is done are what cslc to-text prints, Check does not warn, saved as .xml it is what cslc to-xml prints and loaded from it the same commands, Apply makes exactly those elements and the fleet flies them", { timeout: kTestTimeout }, async () => {
  const run = await open(fig5Fast, "ada");
  const { page } = run;
  await page.waitForSelector("#map [data-mission-id='1']", { state: "attached" });
  const before = idsOf(await controllerXml(page));
  await page.click("#tool-visit-point");
  await clickMap(page, 0.5, 0.5);
  const point = await page.inputValue("#patch-editor");
  assert.match(point, /^rpl \{\n  add mission visit1 = visit point \(-?\d+(\.\d+)?, -?\d+(\.\d+)?\);\n\}\n$/);
  const pointCheck = await checkDraft(page);
  assert.notEqual(pointCheck.state, "refused", pointCheck.text);
  assert.deepEqual(pointCheck.errors, []);
  assert.match(pointCheck.text, /added MISSION visit1/);
  // The drawing follows the text: a mission typed into the draft is drawn, and the next
  // proposed id skips it.
  await typePatch(page, point.replace("}\n", "  add mission visit2 = visit point (35.71, -120.77);\n}\n"));
  await page.waitForSelector("#map circle.draft-handle[data-draft-mission-id='visit2']");
  assert.equal(await page.getAttribute("#draw-id", "placeholder"), "visit3");
  // Undone back to the visit point alone, the drawing goes on from there.
  await page.click("#draft-undo");
  assert.equal(await page.inputValue("#patch-editor"), point);
  await page.click("#tool-visit-line");
  await clickMap(page, 0.6, 0.2);
  await clickMap(page, 0.7, 0.3);
  await clickMap(page, 0.8, 0.2, { double: true });
  await page.click("#tool-transition");
  await page.waitForSelector("#net [data-transition-id='t1']");
  // The input arc: the draft's visit point on the map, then the transition in the net.
  await page.selectOption("#arc-when", "done");
  await page.click("#tool-iarc");
  await page.click("#map circle.draft-handle[data-draft-mission-id='visit1']");
  await clickNet(page, "[data-transition-id='t1']");
  await page.click("#tool-oarc");
  await clickNet(page, "[data-transition-id='t1']");
  await page.locator("#map path.draft-mission[data-draft-mission-id='line1']").dispatchEvent("click");
  await page.click("#tool-token");
  await clickNet(page, "[data-mission-id='visit1']");
  const draft = await page.inputValue("#patch-editor");
  const lines = draft.split("\n");
  assert.match(lines[1], /^  add mission visit1 = visit point \([^)]*\);$/);
  assert.match(lines[2], /^  add mission line1 = visit line \([^)]*\) \([^)]*\) \([^)]*\);$/, "three points");
  assert.deepEqual(lines.slice(3), ["  add transition t1;", "  add iarc a1: visit1 -> t1 when done scope task remove one;",
                                    "  add oarc o1: t1 -> line1;", "  add token k1 in visit1;", "}", ""]);
  assert.equal(cslcToText(draft), draft, "the draft is in the canonical text syntax");
  const checked = await checkDraft(page);
  assert.equal(checked.state, "checked", checked.text);
  // Undo takes the token out, redo puts it back.
  await page.click("#draft-undo");
  assert.doesNotMatch(await page.inputValue("#patch-editor"), /token/);
  await page.click("#draft-redo");
  assert.equal(await page.inputValue("#patch-editor"), draft);
  // Saved as a new controller (the draft only adds): cslc reads it back unchanged.
  const [download] = await Promise.all([page.waitForEvent("download"), page.click("#draft-save-mcl")]);
  const saved = readFileSync(await download.path(), "utf8");
  assert.match(saved, /^mcl \{\n  transition t1;\n/);
  assert.equal(cslcToText(saved), saved);
  // Saved as .xml: the project's XML, what cslc to-xml prints for the same controller.
  await page.selectOption("#draft-format", "xml");
  const [xmlDownload] = await Promise.all([page.waitForEvent("download"), page.click("#draft-save-mcl")]);
  assert.equal(xmlDownload.suggestedFilename(), "controller.xml");
  assert.equal(readFileSync(await xmlDownload.path(), "utf8"), cslcToXml(saved));
  await page.selectOption("#draft-format", "csl");
  await page.click("#patch-apply");
  await page.waitForSelector("#patch-result.result-applied");
  // Tokens move as the run goes (fast: k1 itself is taken by t1 once visit1's task is
  // done, which may be before the controller is read): the other elements are compared,
  // k1 by the task it made and by the visit line that t1 starts (below).
  const elements = (ids) => ids.filter((id) => !id.startsWith("TOKEN:"));
  const after = elements(idsOf(await controllerXml(page)));
  assert.deepEqual(after, [...elements(before), "IARC:a1", "MISSION:line1", "MISSION:visit1", "OARC:o1", "TRANSITION:t1"].sort());
  // The engine made the token's task (given to a vehicle by the CCS when one is free).
  await page.waitForSelector("#tasks [data-task-id='k1']");
  // Loaded from the file, the controller comes back as one add per element; from the
  // .xml file, the same commands.
  await page.setInputFiles("#draft-load", await download.path());
  await page.waitForFunction(() => document.querySelector("#patch-editor").value.startsWith("rpl {\n  add transition t1;\n  add iarc a1: visit1 -> t1"));
  const loaded = await page.inputValue("#patch-editor");
  await page.click("#draft-new");
  await page.setInputFiles("#draft-load", { name: "controller.xml", mimeType: "application/xml", buffer: readFileSync(await xmlDownload.path()) });
  await page.waitForFunction((text) => document.querySelector("#patch-editor").value === text, loaded);
  // The fleet flies the drawn net: k1 at the visit point, then the task t1 puts on the
  // visit line (bounded: 60 s of wall time at --speed 100 is 100 min of the run).
  const flown = () => page.evaluate(async () => (await (await fetch("/api/v1/state")).json()).tasks
    .filter((t) => t.mission === "visit1" || t.mission === "line1").map((t) => `${t.mission}:${t.status}`).sort().join());
  const deadline = Date.now() + 60000;
  let status = await flown();
  while (status !== "line1:done,visit1:done" && Date.now() < deadline) {
    await page.waitForTimeout(250);
    status = await flown();
  }
  assert.equal(status, "line1:done,visit1:done", "the fleet flew the visit point, then the visit line");
  await finish(run);
});

test("the token tool on a token deletes it, also when the drawing shows the token before the tools' document does; the group tool puts a live mission and a transition into a new composite as deletes and adds with their arcs, " +
     "the controller's drawing marks what the draft deletes and moves, Check shows the cancelled tasks and Apply makes the composite", { timeout: kTestTimeout }, async () => {
  const run = await open(fig5Slow, "ann", { slowControllerMs: 800 });
  const { page } = run;
  // Mission 1 holds the tokens of tasks 1 and 2 until T1 fires (after about 90 s here).
  // The click comes before the tools' first controller document arrives.
  await page.waitForSelector("#net [data-token-id='2'][data-token-mission='1']");
  await page.click("#tool-token");
  await clickNet(page, "[data-token-id='2']");
  assert.equal(await page.inputValue("#patch-editor"), "rpl {\n  delete token 2;\n}\n");
  await page.waitForSelector("#net text.draft-deleted[data-token-id='2']");
  assert.equal(await page.locator("#net text.draft-deleted[data-token-id='1']").count(), 0, "token 1 stays");
  assert.equal((await checkDraft(page)).state, "checked");
  // A token the draft adds is taken out of the draft by the delete tool.
  await clickNet(page, "[data-mission-id='2']");
  assert.equal(await page.inputValue("#patch-editor"), "rpl {\n  delete token 2;\n  add token k1 in 2;\n}\n");
  await page.click("#tool-delete");
  await clickNet(page, "[data-draft-mark='token:k1']");
  assert.equal(await page.inputValue("#patch-editor"), "rpl {\n  delete token 2;\n}\n");
  // Grouping mission 1 (on the map) and T1 (in the controller).
  await page.click("#draft-new");
  await page.click("#tool-group");
  await page.locator("#map path.mission[data-mission-id='1']").dispatchEvent("click");
  await clickNet(page, "[data-transition-id='T1']");
  await page.waitForSelector("#net g.grouping[data-transition-id='T1']");
  await page.click("#group-make");
  const grouped = await page.inputValue("#patch-editor");
  assert.equal(grouped, "rpl {\n  delete mission 1;\n  delete transition T1;\n  add mission c1 {}\n" +
    "  add into c1: mission 1 \"Border\" = visit line (35.7, -120.79) (35.7, -120.75);\n  add into c1: transition T1;\n" +
    "  add into c1: iarc A1: 1 -> T1 when done scope mission remove all;\n  add oarc A2: T1 -> 2;\n  add oarc A3: T1 -> 3;\n}\n");
  assert.equal(cslcToText(grouped), grouped);
  // The drawing: mission 1 and T1 deleted and added again, the live arcs deleted.
  await page.waitForSelector("#net g.draft-moved[data-mission-id='1']");
  await page.waitForSelector("#net g.draft-moved[data-transition-id='T1']");
  await page.waitForSelector("#net g.edge.draft-deleted[data-edge='iarc'][data-from='1'][data-to='T1']:not([data-draft-edge])");
  await page.waitForSelector("#net g.edge[data-draft-edge='A1']:not(.draft-deleted)");
  await page.waitForSelector("#net [data-composite][data-mission-id='c1']");
  assert.equal(await page.locator("#net-legend .legend-deleted").count(), 1);
  const checked = await checkDraft(page);
  assert.equal(checked.state, "warned", checked.text);
  assert.match(checked.text, /cancelled tasks: 1, 2/);
  page.on("dialog", (d) => d.accept());
  await page.click("#patch-apply");
  await page.waitForSelector("#patch-result.result-applied");
  const xml = await controllerXml(page);
  assert.match(xml, /<MISSION mid="c1">\s*<TRANSITION id="T1"\/>\s*<IARC id="A1"[\s\S]*<MISSION mid="1" name="Border">/);
  await finish(run);
});

test("dragging a point of a running mission puts one update in the draft, and Apply keeps its tasks and their vehicles; deleting a mission that feeds an arc shows the cascade and the cancelled tasks at Check, and deleting the arc's edge deletes the arc", { timeout: kTestTimeout }, async () => {
  const run = await open(fig5, "ann");
  const { page } = run;
  // Mission 1, Figure 5's border (a visit line): tasks 1 and 2, flown from the start.
  await page.waitForSelector("#tasks [data-task-id='2'][data-status='assigned']");
  const tasks = () => page.evaluate(async () => (await (await fetch("/api/v1/state")).json()).tasks
    .filter((t) => t.mission === "1").map((t) => `${t.id}:${t.agent}`).sort());
  const before = await tasks();
  assert.equal(before.length, 2);
  // Selected, its points get handles; the first one dragged twice: still one update,
  // with the last place.
  await page.locator("#map path.mission[data-mission-id='1']").dispatchEvent("click");
  const handle = "#map circle.draft-handle[data-handle='1:0']";
  const drag = async (dx, dy) => {
    const box = await page.locator(handle).boundingBox();
    const x = box.x + box.width / 2, y = box.y + box.height / 2;
    await page.mouse.move(x, y);
    await page.mouse.down();
    await page.mouse.move(x + dx / 2, y + dy / 2, { steps: 3 });
    await page.mouse.move(x + dx, y + dy, { steps: 3 });
    await page.mouse.up();
  };
  await drag(40, -30);
  const first = await page.inputValue("#patch-editor");
  await drag(20, -10);
  const draft = await page.inputValue("#patch-editor");
  assert.notEqual(draft, first);
  assert.match(draft, /^rpl \{\n  update mission 1 "Border" = visit line \(-?[\d.]+, -?[\d.]+\) \(35\.7, -120\.75\);\n\}\n$/);
  assert.equal(cslcToText(draft), draft);
  const [, lat, lon] = /\(([-\d.]+), ([-\d.]+)\)/.exec(draft).map(Number);
  assert.ok(lat > 35.7 && lon > -120.79, `moved north-east: ${lat}, ${lon}`);
  page.on("dialog", (d) => d.accept());
  await page.click("#patch-apply");
  await page.waitForSelector("#patch-result.result-applied");
  const moved = await page.evaluate(async () => (await (await fetch("/api/v1/state")).json()).controller.missions.find((m) => m.id === "1"));
  assert.deepEqual(moved.points[0].slice(0, 2), [lat, lon]);
  assert.deepEqual(await tasks(), before, "the tasks are kept, each with its vehicle");
  // Deleting mission 1 (it feeds T1's input arc): the report shows the cascade and the
  // tasks it cancels before anything is applied.
  await page.click("#draft-new");
  await page.click("#tool-delete");
  await page.locator("#map path.mission[data-mission-id='1']").dispatchEvent("click");
  assert.equal(await page.inputValue("#patch-editor"), "rpl {\n  delete mission 1;\n}\n");
  const checked = await checkDraft(page);
  assert.equal(checked.state, "warned", checked.text);
  assert.match(checked.text, /IARC A1 \(cascade\)/);
  assert.match(checked.text, /cancelled tasks: 1, 2/);
  // The delete tool on a live arc's edge in the controller: `delete iarc A1`.
  await page.click("#draft-new");
  await clickNet(page, "g.edge[data-edge='iarc'][data-from='1'][data-to='T1']");
  assert.equal(await page.inputValue("#patch-editor"), "rpl {\n  delete iarc A1;\n}\n");
  await finish(run);
});
});
