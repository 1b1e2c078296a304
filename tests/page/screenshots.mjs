// Takes the screenshots of the operator page in docs/ (README.md shows them): Figure 5
// on two simulated UAVs, a patch applied, a delete checked (its report warns).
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
  console.log(`screenshots in ${outDir}`);
} finally {
  await browser.close();
  await server.stop();
  rmSync(dir, { recursive: true, force: true });
}
