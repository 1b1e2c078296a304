// The page's event handling under load (docs/PERFORMANCE.md), a benchmark, not a timed
// test: 20 simulated vehicles and 1,000 tasks (100 visit-point missions with 10 tokens
// each), the page open in headless chromium for DURATION seconds, a patch every 5 s;
// every SSE event's handler time (performance.now() in the page: the model update and
// the synchronous redraw of the map, tables and vehicles) is collected and its p50, p95
// and max printed, and apart from them the reloads a patch asks for and the controller's
// layout.
//   CSLRUN=build/tools/cslrun/cslrun node tests/page/bench.mjs [DURATION=30]
import { launchBrowser, startServer, tempDir, writeFileSync, rmSync, join } from "./harness.mjs";

const cslrun = process.env.CSLRUN;
const duration = Number(process.argv[2] || 30);
const dir = tempDir();
const lines = ["mcl {"];
for (let m = 0; m < 100; ++m) {
  const lat = 35.70 + 0.004 * Math.floor(m / 10), lon = -120.79 + 0.004 * (m % 10);
  lines.push(`  mission m${m} = visit point (${lat.toFixed(4)}, ${lon.toFixed(4)});`);
  for (let k = 0; k < 10; ++k) lines.push(`  token t${m}_${k} in m${m};`);
}
lines.push("}");
const controller = join(dir, "thousand.csl");
writeFileSync(controller, lines.join("\n") + "\n");

const server = await startServer(cslrun, dir, ["--initial", controller, "--vehicles", "20", "--ccs", "centralised", "--speed", "5"]);
// Without --users cslrun prints the admin's URL with its token.
const token = /token=([0-9a-f]{64})/.exec(server.stdoutText());
const browser = await launchBrowser();
try {
  const page = await browser.context.newPage();
  await page.goto(`${server.base}/?token=${token ? token[1] : ""}`);
  await page.waitForFunction(() => document.querySelectorAll("[data-task-id]").length >= 1000, null, { timeout: 60000 });
  await page.waitForFunction(() => document.querySelectorAll("[data-vehicle-id]").length === 20);
  await page.evaluate(() => { window.cslPage.stats.durations.length = 0; window.cslPage.stats.types.length = 0; });
  // Every 5 s a patch adds a mission with a token: the page then reloads the state (1,000
  // tasks) and lays the controller out again ("reload" and "net", off the handlers).
  for (let waited = 0, n = 0; waited < duration; waited += 5, ++n) {
    const status = await page.evaluate(async (k) => (await window.cslPage.api.postPatch(
      `rpl {\n  add mission extra${k} = visit point (35.69, ${(-120.79 + 0.002 * k).toFixed(3)});\n  add token extra${k} in extra${k};\n}\n`,
      { dryRun: false })).status, n);
    if (status !== 202) throw new Error(`patch ${n}: HTTP ${status}`);
    await page.waitForTimeout(Math.min(5, duration - waited) * 1000);
  }
  const { durations, types } = await page.evaluate(() => ({ durations: [...window.cslPage.stats.durations], types: [...window.cslPage.stats.types] }));
  const summary = (list) => {
    const s = [...list].sort((a, b) => a - b);
    const q = (p) => s[Math.min(s.length - 1, Math.floor(p * s.length))];
    return s.length ? `n=${s.length} p50=${q(0.5).toFixed(2)} ms p95=${q(0.95).toFixed(2)} ms max=${s[s.length - 1].toFixed(2)} ms` : "n=0";
  };
  const handlers = durations.filter((_, i) => types[i] === "cycle" || types[i] === "vehicles" || types[i] === "hello" || types[i] === "resync");
  console.log(`event handlers:  ${summary(handlers)}`);
  for (const type of ["cycle", "vehicles", "reload", "net"]) {
    console.log(`${type.padEnd(16)} ${summary(durations.filter((_, i) => types[i] === type))}`);
  }
  const tasks = await page.$$eval("[data-task-id]", (r) => r.length);
  console.log(`tasks in the table: ${tasks}; vehicles: 20; ${duration} s at --speed 5`);
} finally {
  await browser.close();
  await server.stop();
  rmSync(dir, { recursive: true, force: true });
}
