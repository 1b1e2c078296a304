#!/usr/bin/env node
// A load run against a live `cslrun --serve` (docs/SERVER.md, docs/PERFORMANCE.md): N SSE
// clients stay connected and P polling clients each GET /api/v1/state once a second,
// while patches are submitted at R per second, for S seconds (R = 0: the clients alone,
// held for the S seconds); then it reports how many clients got events, every patch's
// outcome and order, the run time from submission to application (p50/p99, in the
// engine's cycle times), the polls answered, the server's RSS and threads, and the
// engine's own cycle times (GET /api/v1/metrics): over the whole run, and over the load's
// window alone (engine_window). Not a test: figures go into docs/PERFORMANCE.md.
//   node bench/server/sse_load.js BASE_URL TOKEN PID [CLIENTS=200] [RATE=20] [SECONDS=60] [POLLERS=0]
// With RPL_DIR=DIR in the environment the patches are not POSTed: each is written into
// that (fresh) RPL folder as N.xml, N = 1, 2, ... (N.xml.tmp renamed, as docs/ENGINE.md
// asks of writers), the same patch in XML, so that a run without clients submits the same
// load the server would; its submit-to-applied times are not known (null).
'use strict';
const http = require('http');
const fs = require('fs');
const path = require('path');
const rplDir = process.env.RPL_DIR || '';
const [base, token, pid] = process.argv.slice(2, 5);
const clients = Number(process.argv[5] || 200);
const rate = Number(process.argv[6] || 20);
const seconds = Number(process.argv[7] || 60);
const pollers = Number(process.argv[8] || 0);
const url = new URL(base);
const auth = { Authorization: `Bearer ${token}` };
const agent = new http.Agent({ keepAlive: true, maxSockets: pollers + 16 });

function request(method, path, body, type) {
  return new Promise((resolve, reject) => {
    const headers = { ...auth };
    if (body !== undefined) headers['Content-Type'] = type;
    const req = http.request({ host: url.hostname, port: url.port, method, path, headers, agent }, (res) => {
      let data = '';
      res.on('data', (c) => (data += c));
      res.on('end', () => resolve({ status: res.statusCode, body: data }));
    });
    req.on('error', reject);
    if (body !== undefined) req.write(body);
    req.end();
  });
}

// The XML the server writes for the text patch above (frontend::write_xml).
function folderPatch(i) {
  return `<?xml version="1.0" encoding="UTF-8"?>\n<RPL>\n  <ADD_ACTION>\n    <MISSION mid="L${i}">\n` +
    `      <TRAVEL DIMENSION="0" REFERENCE="INERTIAL">\n        <POINT LAT="35.7" LON="-120.7"/>\n` +
    `      </TRAVEL>\n    </MISSION>\n  </ADD_ACTION>\n</RPL>\n`;
}

const received = new Array(clients).fill(0);
const streams = [];
for (let i = 0; i < clients; ++i) {
  const req = http.get({ host: url.hostname, port: url.port, path: '/api/v1/events', headers: auth }, (res) => {
    res.on('data', (chunk) => (received[i] += (chunk.toString().match(/^id: /gm) || []).length));
  });
  req.on('error', () => {});
  streams.push(req);
}

function status() {
  const text = fs.readFileSync(`/proc/${pid}/status`, 'utf8');
  const get = (k) => (text.match(new RegExp(`^${k}:\\s*(\\d+)`, 'm')) || [])[1];
  return { rss_kib: Number(get('VmRSS')), threads: Number(get('Threads')) };
}

// Each polling client reads the state once a second, the clients spread over the second.
let polls = 0, pollsFailed = 0, polling = true;
async function poll(i) {
  await new Promise((r) => setTimeout(r, (1000 * i) / Math.max(1, pollers)));
  while (polling) {
    const due = Date.now() + 1000;
    try {
      const r = await request('GET', '/api/v1/state');
      if (r.status === 200) ++polls; else ++pollsFailed;
    } catch (e) {
      ++pollsFailed;
    }
    const wait = due - Date.now();
    if (wait > 0) await new Promise((r) => setTimeout(r, wait));
  }
}

// The engine's cycle times over the load's window alone: two readings of the timers'
// buckets (GET /api/v1/metrics?buckets=1) subtracted, and their quantiles as the engine
// computes them (runtime/engine/cycle_timer.h: a bucket's largest duration, at most 1/128
// above the true quantile), so the start-up and the clients' connecting are not counted.
async function readTimers() {
  return JSON.parse((await request('GET', '/api/v1/metrics?buckets=1')).body);
}
function windowOf(before, after) {
  const counts = new Map();
  for (const [ns, n] of after.buckets_ns) counts.set(ns, n);
  for (const [ns, n] of before.buckets_ns) counts.set(ns, (counts.get(ns) || 0) - n);
  const buckets = [...counts].filter(([, n]) => n > 0).sort((a, b) => a[0] - b[0]);
  const count = buckets.reduce((sum, [, n]) => sum + n, 0);
  const capped = (ns) => Math.min(ns * 1e-9, after.max);
  const quantile = (q) => {
    const rank = Math.max(1, Math.ceil(q * count));
    let below = 0;
    for (const [ns, n] of buckets) {
      below += n;
      if (below >= rank) return capped(ns);
    }
    return null;
  };
  return {
    count, p50: quantile(0.5), p90: quantile(0.9), p99: quantile(0.99), p999: quantile(0.999),
    max: count === 0 ? null : capped(buckets[buckets.length - 1][0]),
    mean: count === 0 ? null : (after.total - before.total) / count,
  };
}

(async () => {
  await new Promise((r) => setTimeout(r, 1000));
  const timersBefore = await readTimers();
  const pollersDone = Array.from({ length: pollers }, (_, i) => poll(i));
  const accepted = [];
  let refused = 0;
  const total = Math.round(rate * seconds);
  const start = Date.now();
  // Without patches the clients are held for the whole time.
  if (total === 0) await new Promise((r) => setTimeout(r, seconds * 1000));
  for (let i = 0; i < total; ++i) {
    const due = start + (i * 1000) / rate;
    const wait = due - Date.now();
    if (wait > 0) await new Promise((r) => setTimeout(r, wait));
    if (rplDir) {
      const number = i + 1;
      const file = path.join(rplDir, `${number}.xml`);
      fs.writeFileSync(`${file}.tmp`, folderPatch(i));
      fs.renameSync(`${file}.tmp`, file);
      accepted.push(number);
      continue;
    }
    const patch = `rpl {\n  add mission L${i} = visit point (35.7, -120.7);\n}\n`;
    const r = await request('POST', '/api/v1/patches', patch, 'text/plain');
    if (r.status === 202) accepted.push(JSON.parse(r.body).number);
    else ++refused;
  }
  const during = status();
  polling = false;
  await Promise.all(pollersDone);
  // The engine reads one patch a cycle: wait (at most 120 s) until the queue has drained.
  let list = [];
  for (let waited = 0; waited < 120000; waited += 500) {
    list = JSON.parse((await request('GET', '/api/v1/patches')).body).patches;
    // A file written into the folder is listed only once the engine has taken it.
    const taken = new Set(list.filter((p) => p.status !== 'pending').map((p) => p.number));
    if (!list.some((p) => p.status === 'pending') && accepted.every((n) => taken.has(n))) break;
    await new Promise((r) => setTimeout(r, 500));
  }
  const timersAfter = await readTimers();
  const byNumber = new Map(list.map((p) => [p.number, p]));
  const latencies = [];
  let applied = 0, lastCycle = -1, ordered = true;
  for (const n of accepted) {
    const p = byNumber.get(n);
    if (!p || p.status !== 'applied') continue;
    ++applied;
    if (p.cycle < lastCycle) ordered = false;
    lastCycle = p.cycle;
    if (!rplDir) latencies.push(p.time - p.submitted);
  }
  latencies.sort((a, b) => a - b);
  const q = (f) => latencies.length === 0 ? null : latencies[Math.min(latencies.length - 1, Math.floor(f * latencies.length))];
  const history = JSON.parse((await request('GET', '/api/v1/history')).body);
  const journaled = new Map();
  for (const p of history.patches) journaled.set(p.number, (journaled.get(p.number) || 0) + 1);
  const once = accepted.every((n) => journaled.get(n) === 1);
  const silent = received.filter((n) => n === 0).length;
  const metrics = JSON.parse((await request('GET', '/api/v1/metrics')).body);
  console.log(JSON.stringify({
    clients, rate, seconds, submitted: total, accepted: accepted.length, refused, applied,
    applied_in_submission_order: ordered, journaled_exactly_once: once,
    submit_to_applied_run_seconds: { p50: q(0.5), p99: q(0.99), max: q(1) },
    clients_without_events: silent, pollers, polls_answered: polls, polls_failed: pollsFailed,
    server_during_load: during,
    engine_cycle_seconds: metrics.cycle_seconds,
    engine_cycle_cpu_seconds: metrics.cycle_cpu_seconds,
    // From the first submission (or the start of the hold) to the drained queue.
    engine_window: {
      from_cycle: timersBefore.cycle, to_cycle: timersAfter.cycle,
      wall_seconds: windowOf(timersBefore.cycle_seconds, timersAfter.cycle_seconds),
      cpu_seconds: windowOf(timersBefore.cycle_cpu_seconds, timersAfter.cycle_cpu_seconds),
    },
  }, null, 2));
  for (const s of streams) s.destroy();
  agent.destroy();
  process.exit(0);
})();
