// The draft patch: the text in #patch-editor IS the draft. A gesture adds or replaces a
// command in that text (in the canonical form, docs/SYNTAX.md); the drawings on the map
// and in the controller are derived from the text each time it changes (rpl-text.js
// reads it), so typing in the editor and drawing stay in step. Undo/redo step through
// the texts the draft had: one step per gesture, and one per run of typing.
import { readDocument, commandText, idsIn } from "./rpl-text.js";

const kUndoLimit = 200;  // texts kept for undo

export class Draft {
  constructor(editor, model) {
    this.editor = editor;  // EditorView: text(), setText()
    this.model = model;
    this.history = [editor.text()];
    this.at = 0;
    this.typing = false;   // the newest history entry is a run of typing
    this.parsed = null;
    editor.p.editor.addEventListener("input", () => {
      if (this.typing && this.at === this.history.length - 1) this.history[this.at] = editor.text();
      else this.push(editor.text());
      this.typing = true;
      this.changed();
    });
  }

  text() { return this.editor.text(); }

  // The draft read: {ok, kind, items, ...} or {ok: false, error, line} (cached per text).
  read() {
    const text = this.text();
    if (!this.parsed || this.parsed.text !== text) this.parsed = { text, doc: readDocument(text) };
    return this.parsed.doc;
  }

  commands() {
    const doc = this.read();
    return doc.ok && doc.kind === "rpl" ? doc.items : [];
  }

  // Why a gesture cannot change the text now; null when it can.
  unreadable() {
    const doc = this.read();
    if (!doc.ok) return `the draft does not read (line ${doc.line}: ${doc.error}): fix the text or undo`;
    if (doc.kind !== "rpl") return "the editor holds a controller (mcl), not a patch: load it as a draft or clear it";
    return null;
  }

  push(text) {
    this.history.splice(this.at + 1);
    this.history.push(text);
    if (this.history.length > kUndoLimit) this.history.shift();
    this.at = this.history.length - 1;
    this.typing = false;
  }

  set(text) {
    this.editor.setText(text);
    this.push(text);
    this.changed();
  }

  changed() { this.model.emit("draft"); }

  // Adds a command before the patch's closing brace; an empty body ("rpl {}", the blank
  // line of the page's starting text) is replaced, so a drawn draft reads as
  // `cslc to-text` writes it.
  append(command) {
    const doc = this.read();
    const text = this.text();
    let head = text.slice(0, doc.close);
    if (!doc.items.length) head = text.slice(0, doc.open);
    else if (!head.endsWith("\n")) head = head.replace(/[ \t]*$/, "\n");
    head = head.replace(/\n[ \t]*$/, "\n");
    if (!head.endsWith("\n")) head += "\n";
    this.set(`${head}  ${commandText(command)}\n${text.slice(doc.close)}${text.endsWith("\n") ? "" : "\n"}`);
  }

  // Replaces one command (an item of commands()) with another, or removes it (null).
  replace(item, command) {
    const text = this.text();
    if (command) { this.set(text.slice(0, item.start) + commandText(command) + text.slice(item.end)); return; }
    const lineStart = text.lastIndexOf("\n", item.start - 1) + 1;
    const lineEnd = text.indexOf("\n", item.end);
    const whole = text.slice(lineStart, item.start).trim() === "" && text.slice(item.end, lineEnd < 0 ? text.length : lineEnd).trim() === "";
    this.set(whole ? text.slice(0, lineStart) + text.slice(lineEnd < 0 ? text.length : lineEnd + 1)
                   : text.slice(0, item.start) + text.slice(item.end));
  }

  // One step: takes out `items` (of commands()) and adds `commands` at the end, as one
  // text change (one undo step), e.g. a regrouping's deletes and adds.
  edit(items, commands) {
    const before = this.text();
    let text = before;
    for (const item of [...items].sort((a, b) => b.start - a.start)) {
      const lineStart = text.lastIndexOf("\n", item.start - 1) + 1;
      let lineEnd = text.indexOf("\n", item.end);
      if (lineEnd < 0) lineEnd = text.length;
      const whole = text.slice(lineStart, item.start).trim() === "" && text.slice(item.end, lineEnd).trim() === "";
      text = whole ? text.slice(0, lineStart) + text.slice(Math.min(lineEnd + 1, text.length)) : text.slice(0, item.start) + text.slice(item.end);
    }
    // The commands appended as append() does, on the text without the taken items.
    this.editor.setText(text);
    this.parsed = null;
    const doc = this.read();
    if (!doc.ok) { this.editor.setText(before); this.parsed = null; return false; }
    let head = text.slice(0, doc.items.length ? doc.close : doc.open).replace(/[ \t]*$/, "");
    if (!head.endsWith("\n")) head += "\n";
    const body = commands.map((c) => `  ${commandText(c)}\n`).join("");
    this.set(`${head}${body}${text.slice(doc.close)}${text.endsWith("\n") ? "" : "\n"}`);
    return true;
  }

  canUndo() { return this.at > 0; }
  canRedo() { return this.at < this.history.length - 1; }
  undo() { if (this.canUndo()) this.step(-1); }
  redo() { if (this.canRedo()) this.step(1); }
  step(by) {
    this.at += by;
    this.typing = false;
    this.editor.setText(this.history[this.at]);
    this.changed();
  }

  // The first PREFIX1, PREFIX2, ... that no element of the live controller, no task and
  // nothing in the draft uses (any kind: one id is never two things on the page).
  proposeId(prefix, controller) {
    const used = idsIn(this.commands());
    for (const map of Object.values(controller)) for (const id of map.keys()) used.add(id);
    for (const id of this.model.live.tasks.keys()) used.add(id);
    for (let n = 1; ; ++n) if (!used.has(`${prefix}${n}`)) return `${prefix}${n}`;
  }
}
