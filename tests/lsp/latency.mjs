// The latency an editor sees: from sending a change of a generated 10,000-mission
// controller to receiving its diagnostics (the check's; the analysis warnings follow),
// through `cslc lsp` over stdio with a real client. Reproducible figure for
// docs/PERFORMANCE.md:
//   node tests/lsp/latency.mjs build/tools/cslc/cslc [missions] [changes]
import { spawn } from 'node:child_process';
import * as rpc from 'vscode-jsonrpc/node.js';
import {
  InitializeRequest, DidOpenTextDocumentNotification, DidChangeTextDocumentNotification,
  PublishDiagnosticsNotification, ShutdownRequest, ExitNotification,
} from 'vscode-languageserver-protocol';

const [cslc, missionsArg = '10000', changesArg = '20'] = process.argv.slice(2);
const missions = Number(missionsArg), changes = Number(changesArg);
const lines = ['mcl {'];
for (let i = 0; i < missions; ++i) {
  lines.push(`  mission m${i} = visit point (${(35 + (i % 1000) * 1e-3).toFixed(4)}, ${(-120 - Math.floor(i / 1000) * 1e-3).toFixed(4)});`);
  if (i + 1 < missions) {
    lines.push(`  transition t${i};`, `  iarc i${i}: m${i} -> t${i} when done scope task remove one;`, `  oarc o${i}: t${i} -> m${i + 1};`);
  }
  lines.push(`  token k${i} in m${i};`);
}
lines.push('}', '');
const text = lines.join('\n');

const server = spawn(cslc, ['lsp', ...(process.env.CSL_LSP_ARGS ? process.env.CSL_LSP_ARGS.split(' ') : [])], { stdio: ['pipe', 'pipe', 'inherit'] });
const connection = rpc.createMessageConnection(new rpc.StreamMessageReader(server.stdout), new rpc.StreamMessageWriter(server.stdin));
const waiting = new Map();  // version -> resolve
connection.onNotification(PublishDiagnosticsNotification.type, (p) => {
  const resolve = waiting.get(p.version);
  if (resolve) { waiting.delete(p.version); resolve(p.diagnostics); }
});
connection.listen();
await connection.sendRequest(InitializeRequest.type, { processId: process.pid, rootUri: null, capabilities: {} });
const uri = 'file:///tmp/csl-latency-generated.csl';
const published = (version) => new Promise((resolve) => waiting.set(version, resolve));
let first = published(1);
connection.sendNotification(DidOpenTextDocumentNotification.type, { textDocument: { uri, languageId: 'csl', version: 1, text } });
await first;
const times = [];
const arcLine = lines.indexOf('  oarc o5: t5 -> m6;');
for (let v = 2; v < 2 + changes; ++v) {
  // An unknown mission in one output arc, then fixed again: every other change has an
  // error. Sent as an editor sends a keystroke: the edited range only.
  const range = { start: { line: arcLine, character: 17 }, end: { line: arcLine, character: v % 2 === 0 ? 19 : 23 } };
  const change = { range, text: v % 2 === 0 ? 'm99999' : 'm6' };
  const got = published(v);
  const start = process.hrtime.bigint();
  connection.sendNotification(DidChangeTextDocumentNotification.type, { textDocument: { uri, version: v }, contentChanges: [change] });
  const diagnostics = await got;
  times.push(Number(process.hrtime.bigint() - start) / 1e6);
  if (v % 2 === 0 && !diagnostics.some((d) => d.message.includes('m99999'))) throw new Error('the unknown mission was not reported');
  await new Promise((r) => setTimeout(r, 100));  // let the analysis of this version finish
}
times.sort((a, b) => a - b);
const median = times[Math.floor(times.length / 2)];
console.log(`${missions} missions, ${text.length} bytes, ${changes} changes: change -> diagnostics ` +
            `median ${median.toFixed(1)} ms, min ${times[0].toFixed(1)} ms, max ${times[times.length - 1].toFixed(1)} ms ` +
            `(debounce included)`);
await connection.sendRequest(ShutdownRequest.type);
await connection.sendNotification(ExitNotification.type);
connection.dispose();
setTimeout(() => { if (server.exitCode === null) server.kill(); }, 1000).unref();
