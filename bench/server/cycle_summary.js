#!/usr/bin/env node
// The figures of bench/server/cycle_load.sh's runs (each sse_load.js's JSON with its
// kind, name and load average added), and the verdict of the paired protocol
// (docs/PERFORMANCE.md, "The paired protocol"; the rule is in cycle_load.sh's header).
//   node bench/server/cycle_summary.js --run RUN.json
//   node bench/server/cycle_summary.js --pairs FIRST SECOND RUN.json...   (in run order)
'use strict';
const fs = require('fs');
const kLimit = 1.10;  // the goal: the p99 with the load within 10 % of without

const ms = (s) => (s === null || s === undefined ? '-' : (s * 1e3).toFixed(3));
const read = (file) => JSON.parse(fs.readFileSync(file, 'utf8'));
function median(values) {
  const v = [...values].sort((a, b) => a - b);
  const mid = Math.floor(v.length / 2);
  return v.length % 2 ? v[mid] : (v[mid - 1] + v[mid]) / 2;
}
// What makes a run's figures meaningless: a patch lost, refused, out of order or not
// journaled exactly once, or an SSE client that got nothing.
function faults(r) {
  const out = [];
  if (r.accepted !== r.submitted) out.push(`${r.submitted - r.accepted} refused`);
  if (r.applied !== r.accepted) out.push(`${r.accepted - r.applied} not applied`);
  if (!r.applied_in_submission_order) out.push('out of order');
  if (!r.journaled_exactly_once) out.push('not journaled exactly once');
  if (r.clients_without_events > 0) out.push(`${r.clients_without_events} clients without events`);
  return out;
}
function line(r) {
  const w = r.engine_window.wall_seconds, c = r.engine_window.cpu_seconds;
  const f = faults(r);
  return `${r.name}: ${r.kind}, load ${r.load_average[0]} -> ${r.load_average[1]}, ${w.count} cycles in the window: ` +
    `wall p50 ${ms(w.p50)} p99 ${ms(w.p99)} max ${ms(w.max)} mean ${ms(w.mean)} ms, ` +
    `CPU p50 ${ms(c.p50)} p99 ${ms(c.p99)} mean ${ms(c.mean)} ms; ${r.applied}/${r.submitted} applied, ` +
    `submit to applied p99 ${r.submit_to_applied_run_seconds.p99 === null ? '-' : r.submit_to_applied_run_seconds.p99.toFixed(3)} s, RSS ${r.server_during_load.rss_kib} KiB` +
    (f.length ? `; FAULTY: ${f.join(', ')}` : '');
}

const args = process.argv.slice(2);
if (args[0] === '--run') {
  console.log(line(read(args[1])));
  process.exit(0);
}
if (args[0] !== '--pairs' || args.length < 5) {
  console.error('usage: cycle_summary.js --run RUN.json | --pairs FIRST SECOND RUN.json...');
  process.exit(2);
}
const [first, second] = [args[1], args[2]];
const runs = args.slice(3).map(read);
console.log('\n| run | kind | load average | cycles | wall p50 | wall p99 | wall max | wall mean | CPU p50 | CPU p99 | applied | faults |');
console.log('|---|---|---|---|---|---|---|---|---|---|---|---|');
for (const r of runs) {
  const w = r.engine_window.wall_seconds, c = r.engine_window.cpu_seconds;
  console.log(`| ${r.name} | ${r.kind} | ${r.load_average.join(' -> ')} | ${w.count} | ${ms(w.p50)} | ${ms(w.p99)} | ` +
    `${ms(w.max)} | ${ms(w.mean)} | ${ms(c.p50)} | ${ms(c.p99)} | ${r.applied}/${r.submitted} | ${faults(r).join(', ') || 'none'} |`);
}
// Pairs: the runs named pairI-KIND.
const pairs = new Map();
for (const r of runs) {
  const i = Number(r.name.match(/^pair(\d+)-/)[1]);
  if (!pairs.has(i)) pairs.set(i, {});
  pairs.get(i)[r.kind] = r;
}
const p99 = (r) => r.engine_window.wall_seconds.p99;
console.log(`\n| pair | ${first} wall p99 (ms) | ${second} wall p99 (ms) | ratio ${second} / ${first} | within 10 % |`);
console.log('|---|---|---|---|---|');
const ratios = [];
for (const [i, pair] of [...pairs].sort((a, b) => a[0] - b[0])) {
  if (!pair[first] || !pair[second]) continue;
  const ratio = p99(pair[second]) / p99(pair[first]);
  ratios.push(ratio);
  console.log(`| ${i} | ${ms(p99(pair[first]))} | ${ms(p99(pair[second]))} | ${ratio.toFixed(3)} | ${ratio <= kLimit ? 'yes' : 'no'} |`);
}
const firsts = runs.filter((r) => r.kind === first).map(p99);
const seconds = runs.filter((r) => r.kind === second).map(p99);
const medianRatio = median(ratios);
console.log(`\nmedian wall p99: ${first} ${ms(median(firsts))} ms, ${second} ${ms(median(seconds))} ms; ` +
  `ratio of the medians ${(median(seconds) / median(firsts)).toFixed(3)}`);
console.log(`per-pair ratios ${second} / ${first}: median ${medianRatio.toFixed(3)}, ` +
  `${ratios.filter((r) => r <= kLimit).length} of ${ratios.length} pairs within 10 %`);
const faulty = runs.filter((r) => faults(r).length > 0).map((r) => r.name);
if (faulty.length > 0) {
  console.log(`VERDICT: INVALID (faulty runs: ${faulty.join(', ')})`);
} else {
  console.log(`VERDICT: ${medianRatio <= kLimit ? 'MET' : 'NOT MET'} (median of the per-pair ratios ` +
    `${medianRatio.toFixed(3)} ${medianRatio <= kLimit ? '<=' : '>'} ${kLimit.toFixed(2)})`);
}
