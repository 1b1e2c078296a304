// Highlighting of the CSL text syntax (docs/SYNTAX.md): keywords, element ids, numbers,
// strings and comments, as HTML for the editor's backdrop.

const kKeywords = new Set([
  "add", "all", "alt", "area", "assigned", "cancelled", "delete", "done", "iarc", "in", "into",
  "line", "loiter", "mcl", "mission", "oarc", "one", "patrol", "point", "radius", "reference",
  "remove", "rpl", "scope", "sweep", "task", "timer", "todo", "token", "transition", "update",
  "visit", "when", "width",
]);
// After these words comes an element id.
const kIdAfter = new Set(["mission", "transition", "iarc", "oarc", "token", "task", "in", "into", "delete", "update"]);

function escape(text) {
  return text.replace(/&/g, "&amp;").replace(/</g, "&lt;").replace(/>/g, "&gt;");
}

const kToken = /(\/\/[^\n]*|\/\*[\s\S]*?\*\/)|("(?:[^"\\\n]|\\.)*"?)|(-?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?)|([A-Za-z_][A-Za-z0-9_.-]*)|(->|[{}();:,=])/g;

// One HTML line per source line (the editor marks lines with diagnostics).
export function highlightLines(text) {
  let out = "";
  let last = 0;
  let previousWord = "";
  for (const m of text.matchAll(kToken)) {
    out += escape(text.slice(last, m.index));
    last = m.index + m[0].length;
    const [word, comment, string, number, ident, punct] = m;
    if (comment) out += `<span class="hl-comment">${escape(comment)}</span>`;
    else if (string) out += `<span class="hl-string">${escape(string)}</span>`;
    else if (number) out += `<span class="hl-number">${escape(number)}</span>`;
    else if (ident) {
      const lower = ident.toLowerCase();
      if (kKeywords.has(lower) && !kIdAfter.has(previousWord)) out += `<span class="hl-keyword">${escape(ident)}</span>`;
      else out += `<span class="hl-id">${escape(ident)}</span>`;
      previousWord = lower;
      continue;
    } else out += escape(punct || word);
    previousWord = "";
  }
  out += escape(text.slice(last));
  return out.split("\n");
}
