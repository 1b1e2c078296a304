// The operator page's browser tests: Debian's chromium (/usr/bin/chromium) driven by
// playwright-core, against a cslrun --sim --serve of its own on an ephemeral 127.0.0.1
// port. Never a downloaded browser: without chromium or node_modules the tests fail and
// say how to install them.
import { spawn, spawnSync } from "node:child_process";
import { existsSync, mkdtempSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join, dirname } from "node:path";
import { fileURLToPath } from "node:url";

export const here = dirname(fileURLToPath(import.meta.url));
export const source = join(here, "..", "..");
export const chromiumPath = process.env.CSL_CHROMIUM || "/usr/bin/chromium";

// What is missing to run a browser here, with how to install it; null when nothing is.
export function missingBrowser() {
  if (!existsSync(chromiumPath)) {
    return `${chromiumPath} is missing: install Debian's chromium (scripts/setup.sh, or apt-get install chromium)`;
  }
  if (!existsSync(join(here, "node_modules", "playwright-core"))) {
    return "tests/page/node_modules is missing: run scripts/setup.sh (or `npm ci` in tests/page)";
  }
  return null;
}

// Chromium with a fresh temporary profile (playwright's own, removed at close); each
// context is a separate cookie jar, so tests logged in as different users can run at once.
export async function launchBrowser() {
  const missing = missingBrowser();
  if (missing) throw new Error(missing);
  const { chromium } = await import("playwright-core");
  const browser = await chromium.launch({
    executablePath: chromiumPath,
    headless: true,
    args: ["--no-sandbox", "--disable-gpu", "--disable-background-networking", "--disable-component-update",
           "--disable-sync", "--no-first-run"],
  });
  const newContext = () => browser.newContext({ viewport: { width: 1400, height: 1000 } });
  return {
    context: await newContext(),
    newContext,
    close: () => browser.close(),
  };
}

// Users made with `cslrun users add`: {name: token}.
export function makeUsers(cslrun, dir, specs) {
  const file = join(dir, "users.json");
  const tokens = {};
  for (const [name, ...role] of specs) {
    const r = spawnSync(cslrun, ["users", "add", name, "--role", ...role, "--file", file], { encoding: "utf8" });
    if (r.status !== 0) throw new Error(`users add ${name}: ${r.stderr}`);
    tokens[name] = r.stdout.trim();
  }
  return { file, tokens };
}

// Every cslrun started here is killed when this process ends, however it ends (a
// failed script, ctest's timeout), so none is left running.
const started = new Set();
process.on("exit", () => { for (const c of started) c.kill("SIGKILL"); });
for (const signal of ["SIGINT", "SIGTERM"]) {
  process.on(signal, () => { for (const c of started) c.kill("SIGKILL"); process.exit(1); });
}

// Starts `cslrun --sim ... --serve 127.0.0.1:0` and resolves once it printed its URL:
// {base, pid, stop()}. `args` are cslrun's run arguments (fleet, initial, ...).
export function startServer(cslrun, dir, args, { timeoutMs = 20000 } = {}) {
  const out = mkdtempSync(join(dir, "run-"));
  const child = spawn(cslrun, ["--sim", ...args, "--out", out, "--no-sync", "--serve", "127.0.0.1:0", "-q"],
                      { stdio: ["ignore", "pipe", "pipe"] });
  started.add(child);
  child.once("exit", () => started.delete(child));
  let stdout = "", stderr = "";
  child.stdout.on("data", (d) => { stdout += d; });
  child.stderr.on("data", (d) => { stderr += d; });
  return new Promise((resolve, reject) => {
    const timer = setTimeout(() => { child.kill("SIGKILL"); reject(new Error(`cslrun printed no URL: ${stdout} ${stderr}`)); }, timeoutMs);
    const look = () => {
      const m = /http:\/\/127\.0\.0\.1:\d+/.exec(stdout);
      if (m && !stdout.includes("\n")) return;  // the whole line first (it may carry a token)
      if (!m) return;
      clearTimeout(timer);
      child.stdout.off("data", look);
      resolve({
        base: m[0], pid: child.pid, out, stderr: () => stderr, stdoutText: () => stdout,
        stop: () => new Promise((done) => {
          if (child.exitCode !== null) return done();
          const kill = setTimeout(() => child.kill("SIGKILL"), 3000);
          child.once("exit", () => { clearTimeout(kill); done(); });
          child.kill("SIGTERM");
        }),
      });
    };
    child.stdout.on("data", look);
    child.once("exit", (code) => { clearTimeout(timer); reject(new Error(`cslrun exited ${code}: ${stderr}`)); });
  });
}

export function tempDir() {
  return mkdtempSync(join(tmpdir(), "csl-page-test-"));
}

export { writeFileSync, rmSync, join };
