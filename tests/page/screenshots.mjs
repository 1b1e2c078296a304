// Takes the screenshots of the operator page in docs/ (README.md shows them): Figure 5
// on two simulated UAVs, a patch applied, a delete checked (its report warns), a patch
// drawn with the tools (a visit point, a visit line, a transition and its arcs), a point
// dragged (one update), a token and an arc deleted, a mission and a transition grouped
// into a new composite.
//   CSLRUN=build/driver/cslrun/cslrun node tests/page/screenshots.mjs [OUT_DIR]   (default docs)
import { launchBrowser, makeUsers, startServer, tempDir, source, join, rmSync } from "./harness.mjs";

const cslrun = process.env.CSLRUN;
const outDir = process.argv[2] || join(source, "docs");
const dir = tempDir();
const users = makeUsers(cslrun, dir, [["ann", "operator"]]);
const server = await startServer(cslrun, dir, [
  "--fleet", join(source, "examples/fleets/two-uavs.xml"),
  "--initial", join(source, "examples/fig5-constrained-concurrency.xml"),
  "--speed", "5", "--users", users.file]);
const browser = await launchBrowser();
try {
  const page = await browser.context.newPage();
  page.setDefaultTimeout(20000);
  await page.goto(`${server.base}/?token=${users.tokens.ann}`);
  await page.waitForSelector("#tasks [data-task-id='1'][data-status='assigned']");
  page.on("dialog", (d) => d.accept());
  await page.fill("#patch-editor", "rpl {\n  // a third point, visited by whichever UAV is free\n  add mission 4 \"Point C\" = visit point (35.712, -120.765);\n  add token 4 in 4;\n}\n");
  await page.click("#patch-apply");
  await page.waitForSelector("#tasks [data-task-id='4']");
  await page.waitForTimeout(6000);  // let the vehicles fly a little
  await page.locator("#map [data-mission-id='1']").dispatchEvent("click");
  await page.screenshot({ path: join(outDir, "page-live.png"), fullPage: true });
  await page.locator("#map [data-mission-id='1']").dispatchEvent("click");
  await page.fill("#patch-editor", "rpl {\n  delete mission 4;\n  add token 5 in NOPE;\n}\n");
  await page.click("#patch-check");
  await page.waitForSelector("#patch-result.result-refused");
  await page.locator("#editor-panel").screenshot({ path: join(outDir, "page-patch-error.png") });
  await page.fill("#patch-editor", "rpl {\n  delete mission 4;\n}\n");
  await page.click("#patch-check");
  await page.waitForSelector("#patch-result.result-warned, #patch-result.result-checked");
  await page.locator("#editor-panel").screenshot({ path: join(outDir, "page-patch-check.png") });
  // Drawing: the draft on the map and in the controller, dashed.
  await page.click("#draft-new");
  await page.click("#tool-visit-point");
  // Measured after the tool's button was clicked (clicking it may scroll the page).
  const box = await page.locator("#map").boundingBox();
  const at = (fx, fy) => [box.x + box.width * fx, box.y + box.height * fy];
  await page.mouse.click(...at(0.25, 0.55));
  await page.click("#tool-visit-line");
  await page.mouse.click(...at(0.45, 0.45));
  await page.mouse.click(...at(0.6, 0.55));
  await page.mouse.dblclick(...at(0.75, 0.45));
  await page.click("#tool-transition");
  await page.waitForSelector("#net [data-transition-id='t1']");
  await page.click("#tool-iarc");
  await page.click("#map circle.draft-handle[data-draft-mission-id='visit1']");
  const clickNet = async (selector) => {
    for (let i = 0; i < 5; ++i) {
      const before = await page.textContent("#draw-status");
      await page.locator(`#net ${selector}`).dispatchEvent("click");
      if (await page.waitForFunction((b) => document.querySelector("#draw-status").textContent !== b, before, { timeout: 2000 }).then(() => true, () => false)) return;
    }
  };
  await clickNet("[data-transition-id='t1']");
  await page.click("#tool-oarc");
  await clickNet("[data-transition-id='t1']");
  await page.locator("#map path.draft-mission[data-draft-mission-id='line1']").dispatchEvent("click");
  await page.click("#patch-check");
  await page.waitForSelector("#patch-result.result-warned, #patch-result.result-checked");
  await page.waitForTimeout(1200);  // the controller drawn with the whole draft
  await page.locator("#layout").screenshot({ path: join(outDir, "page-draw.png") });
  // A point dragged: one update of mission 4 in the draft.
  await page.click("#draft-new");
  await page.click("#tool-visit-point");
  await page.click("#tool-visit-point");  // no tool: a click selects, a drag moves
  const point = await page.locator("#map circle.mission[data-mission-id='4']").boundingBox();
  const [x, y] = [point.x + point.width / 2, point.y + point.height / 2];
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + 40, y + 30, { steps: 5 });
  await page.mouse.up();
  await page.click("#patch-check");
  await page.waitForSelector("#patch-result.result-warned, #patch-result.result-checked");
  await page.waitForTimeout(1200);
  await page.locator("#layout").screenshot({ path: join(outDir, "page-draw-drag.png") });
  // Deleting a token (the token tool on its row) and an output arc (the delete tool on
  // the edge): both marked, struck through, in the controller.
  await page.click("#draft-new");
  await page.click("#tool-token");
  await clickNet("[data-token-id='4']");
  await page.click("#tool-delete");
  await clickNet("g.edge[data-edge='oarc'][data-from='T1'][data-to='3']");
  await page.click("#patch-check");
  await page.waitForSelector("#patch-result.result-warned, #patch-result.result-checked");
  await page.waitForTimeout(1200);
  await page.locator("#layout").screenshot({ path: join(outDir, "page-draw-delete.png") });
  // Grouping mission 1 and T1 into a new composite: deletes and adds, the arcs again.
  await page.click("#draft-new");
  await page.click("#tool-group");
  await page.locator("#map path.mission[data-mission-id='1']").dispatchEvent("click");
  await clickNet("[data-transition-id='T1']");
  await page.click("#group-make");
  await page.click("#patch-check");
  await page.waitForSelector("#patch-result.result-warned, #patch-result.result-checked");
  await page.waitForTimeout(1200);
  await page.locator("#layout").screenshot({ path: join(outDir, "page-draw-group.png") });
  console.log(`screenshots in ${outDir}`);
} finally {
  await browser.close();
  await server.stop();
  rmSync(dir, { recursive: true, force: true });
}
