// Drives `cslc lsp` over stdio with a real LSP client (vscode-jsonrpc and the protocol
// types of vscode-languageserver-protocol), as an editor does (docs/EDITOR.md).
//   CSLC=build/tools/cslc/cslc node --test tests/lsp/
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { spawn, spawnSync } from 'node:child_process';
import { mkdtempSync, writeFileSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import * as rpc from 'vscode-jsonrpc/node.js';
import {
  InitializeRequest, InitializedNotification, DidOpenTextDocumentNotification,
  DidChangeTextDocumentNotification, PublishDiagnosticsNotification, DefinitionRequest,
  ReferencesRequest, RenameRequest, HoverRequest, DocumentFormattingRequest,
  DocumentSymbolRequest, ShutdownRequest, ExitNotification, CompletionRequest,
  SemanticTokensRequest,
} from 'vscode-languageserver-protocol';

const cslc = process.env.CSLC;
assert.ok(cslc, 'set CSLC to the cslc binary');

const controller = [
  'mcl {',
  '  transition 4;',
  '  iarc 5: 7 -> 4 when done scope task remove one;',
  '  oarc 6: 4 -> 99;',
  '  mission 7 = loiter point (35.7, -120.7) radius 50;',
  '  mission 8 = visit point (35.71, -120.71);',
  '  token 352 in 7;',
  '}',
  '',
].join('\n');

let dir, server, connection;
const diagnostics = new Map();  // uri -> list of diagnostics messages
const waiters = [];

function waitForDiagnostics(uri, predicate) {
  return new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error('no matching diagnostics for ' + uri)), 5000);
    const check = () => {
      const got = diagnostics.get(uri);
      if (got && predicate(got)) { clearTimeout(timer); resolve(got); return true; }
      return false;
    };
    if (!check()) waiters.push(check);
  });
}

before(async () => {
  dir = mkdtempSync(join(tmpdir(), 'csl-lsp-'));
  server = spawn(cslc, ['lsp', '--debounce-ms', '20'], { stdio: ['pipe', 'pipe', 'inherit'] });
  connection = rpc.createMessageConnection(
    new rpc.StreamMessageReader(server.stdout), new rpc.StreamMessageWriter(server.stdin));
  connection.onNotification(PublishDiagnosticsNotification.type, (p) => {
    diagnostics.set(p.uri, p.diagnostics);
    for (let i = waiters.length - 1; i >= 0; --i) if (waiters[i]()) waiters.splice(i, 1);
  });
  connection.listen();
  const init = await connection.sendRequest(InitializeRequest.type, {
    processId: process.pid, rootUri: pathToFileURL(dir).href, capabilities: {},
  });
  assert.ok(init.capabilities.renameProvider);
  connection.sendNotification(InitializedNotification.type, {});
});

after(async () => {
  try {
    await connection.sendRequest(ShutdownRequest.type);
    await connection.sendNotification(ExitNotification.type);
    // The server exits 0 after shutdown + exit; give it a second, then stop it anyway.
    const code = await new Promise((resolve) => {
      const timer = setTimeout(() => resolve('timeout'), 1000);
      server.once('exit', (c) => { clearTimeout(timer); resolve(c); });
    });
    assert.equal(code, 0);
  } finally {
    connection.dispose();
    if (server.exitCode === null) server.kill();
    rmSync(dir, { recursive: true, force: true });
  }
});

function open(name, text) {
  const path = join(dir, name);
  writeFileSync(path, text);
  const uri = pathToFileURL(path).href;
  connection.sendNotification(DidOpenTextDocumentNotification.type, {
    textDocument: { uri, languageId: 'csl', version: 1, text },
  });
  return uri;
}

test('an unknown mission in an output arc is reported on its line, then no more after the fix', async () => {
  const uri = open('unknown.csl', controller);
  const first = await waitForDiagnostics(uri, (d) => d.length > 0);
  const unknown = first.find((d) => d.message.includes('99'));
  assert.ok(unknown, JSON.stringify(first));
  assert.equal(unknown.range.start.line, 3);
  assert.equal(unknown.severity, 1);
  connection.sendNotification(DidChangeTextDocumentNotification.type, {
    textDocument: { uri, version: 2 },
    // as an editor sends a keystroke: the edited range only (incremental sync)
    contentChanges: [{ range: { start: { line: 3, character: 15 }, end: { line: 3, character: 17 } }, text: '8' }],
  });
  const fixed = await waitForDiagnostics(uri, (d) => d.every((x) => !x.message.includes('99')));
  assert.equal(fixed.filter((d) => d.severity === 1).length, 0, JSON.stringify(fixed));
});

const fixed = controller.replace('4 -> 99', '4 -> 8');

test('definition of a mission used in an input arc lands on its declaration', async () => {
  const uri = open('definition.csl', fixed);
  const result = await connection.sendRequest(DefinitionRequest.type, {
    textDocument: { uri }, position: { line: 2, character: 10 },  // the 7 of `iarc 5: 7 -> 4`
  });
  assert.equal(result.uri, uri);
  assert.deepEqual(result.range.start, { line: 4, character: 10 });
});

test('references of a mission are its declaration, the arc and the token', async () => {
  const uri = open('references.csl', fixed);
  const result = await connection.sendRequest(ReferencesRequest.type, {
    textDocument: { uri }, position: { line: 4, character: 10 }, context: { includeDeclaration: true },
  });
  assert.deepEqual(result.map((l) => l.range.start.line).sort(), [2, 4, 6]);
});

test('rename gives an edit for each use, and is refused onto an existing id', async () => {
  const uri = open('rename.csl', fixed);
  const edit = await connection.sendRequest(RenameRequest.type, {
    textDocument: { uri }, position: { line: 4, character: 10 }, newName: 'survey',
  });
  const edits = edit.changes[uri];
  assert.equal(edits.length, 3);
  assert.ok(edits.every((e) => e.newText === 'survey'));
  await assert.rejects(
    connection.sendRequest(RenameRequest.type, {
      textDocument: { uri }, position: { line: 4, character: 10 }, newName: '8',
    }),
    /already exists/);
  await assert.rejects(
    connection.sendRequest(RenameRequest.type, {
      textDocument: { uri }, position: { line: 4, character: 10 }, newName: 'done',
    }),
    /not a valid id/);
});

test('hover on a loiter mission says loiter', async () => {
  const uri = open('hover.csl', fixed);
  const result = await connection.sendRequest(HoverRequest.type, {
    textDocument: { uri }, position: { line: 2, character: 10 },
  });
  assert.match(result.contents.value, /loiter/);
  assert.match(result.contents.value, /radius 50/);
});

test('document symbols list the mission tree', async () => {
  const uri = open('symbols.csl', 'mcl {\n  mission 20 {\n    transition 21;\n  }\n}\n');
  const result = await connection.sendRequest(DocumentSymbolRequest.type, { textDocument: { uri } });
  assert.equal(result.length, 1);
  assert.equal(result[0].name, 'mission 20');
  assert.equal(result[0].children[0].name, 'transition 21');
});

const bad = '// the controller\nmcl {\n      mission 7 = visit point (35.7, -120.7);   // seven\n  transition 4 ;\n}\n';

test('formatting a badly laid out file keeps its comment, as a few edits', async () => {
  const uri = open('format.csl', bad);
  const edits = await connection.sendRequest(DocumentFormattingRequest.type, {
    textDocument: { uri }, options: { tabSize: 2, insertSpaces: true },
  });
  assert.ok(edits.length >= 1);
  assert.ok(edits.every((e) => e.range.start.line >= 2), 'the unchanged first lines are not replaced');
  const lines = bad.split('\n');
  // apply the line edits from last to first
  for (const e of [...edits].sort((a, b) => b.range.start.line - a.range.start.line)) {
    const replacement = e.newText === '' ? [] : e.newText.replace(/\n$/, '').split('\n');
    lines.splice(e.range.start.line, e.range.end.line - e.range.start.line, ...replacement);
  }
  const text = lines.join('\n');
  assert.match(text, /\/\/ the controller/);
  assert.match(text, /mission 7 = visit point \(35\.7, -120\.7\); \/\/ seven/);
});

test('cslc fmt --check fails on that file and cslc fmt fixes it', () => {
  const path = join(dir, 'fmt.csl');
  writeFileSync(path, bad);
  const check = spawnSync(cslc, ['fmt', '--check', path], { encoding: 'utf8' });
  assert.equal(check.status, 1);
  assert.match(check.stdout, /fmt\.csl/);
  assert.equal(readFileSync(path, 'utf8'), bad, '--check changes nothing');
  assert.equal(spawnSync(cslc, ['fmt', path]).status, 0);
  const formatted = readFileSync(path, 'utf8');
  assert.match(formatted, /\/\/ seven/);
  assert.equal(spawnSync(cslc, ['fmt', '--check', path]).status, 0);
});

test('an RPL patch resolves its ids against the controller in its folder', async () => {
  writeFileSync(join(dir, 'a-controller.csl'), fixed);
  const uri = open('patch.csl', 'rpl {\n  delete 7;\n  delete 77;\n}\n');
  const got = await waitForDiagnostics(uri, (d) => d.length > 0);
  assert.ok(got.some((d) => d.message.includes('77') && d.range.start.line === 2), JSON.stringify(got));
  const result = await connection.sendRequest(DefinitionRequest.type, {
    textDocument: { uri }, position: { line: 1, character: 9 },
  });
  assert.match(result.uri, /a-controller\.csl$/);
});

test('the analysis warnings of cslc analyze come as warnings with their codes', async () => {
  const uri = open('dead.csl', 'mcl {\n  transition 4;\n  iarc 5: 7 -> 4 when done;\n  mission 7 = visit point (1, 2);\n}\n');
  const got = await waitForDiagnostics(uri, (d) => d.some((x) => x.severity === 2));
  const warning = got.find((x) => x.severity === 2);
  assert.equal(warning.source, 'cslc');
  assert.ok(typeof warning.code === 'string' && warning.code.length > 0, JSON.stringify(warning));
});

test('an XML file that is not a CSL document gets no diagnostics', async () => {
  const uri = open('other.xml', '<?xml version="1.0"?>\n<project><name>x</name></project>\n');
  const got = await waitForDiagnostics(uri, () => true);
  assert.deepEqual(got, []);
});

test('a CSL XML controller gets the same diagnostics as the text', async () => {
  const uri = open('unknown.xml',
    '<MCL>\n  <TRANSITION id="4"/>\n  <OARC id="6" transition="4" mission="99"/>\n</MCL>\n');
  const got = await waitForDiagnostics(uri, (d) => d.length > 0);
  assert.ok(got.some((d) => d.message.includes('99') && d.range.start.line === 2), JSON.stringify(got));
});

test('completion offers the keywords and the ids declared', async () => {
  const uri = open('completion.csl', fixed);
  const result = await connection.sendRequest(CompletionRequest.type, {
    textDocument: { uri }, position: { line: 7, character: 0 },
  });
  const labels = result.items.map((i) => i.label);
  for (const label of ['mission', 'loiter', 'when', '7', '8', '4', '352']) assert.ok(labels.includes(label), label);
});

test('semantic tokens type the ids by what they name', async () => {
  const uri = open('tokens.csl', '// c\nmcl {\n  transition 4;\n}\n');
  const result = await connection.sendRequest(SemanticTokensRequest.type, { textDocument: { uri } });
  // (line delta, start, length, type, modifiers) per token: the comment, mcl, transition, 4
  const tokens = [];
  for (let i = 0; i < result.data.length; i += 5) tokens.push(result.data.slice(i, i + 5));
  assert.equal(tokens.length, 4, JSON.stringify(result.data));
  assert.deepEqual(tokens[0], [0, 0, 4, 1, 0]);   // comment
  assert.deepEqual(tokens[3], [0, 11, 1, 6, 1]);  // the 4 of `transition 4` (11 after `transition`): an event, declared
});
