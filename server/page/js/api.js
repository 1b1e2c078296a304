// The server's API (docs/SERVER.md) as the page uses it. Requests carry the session
// cookie set by /?token= (same origin); nothing here polls.

export async function getJson(path) {
  const res = await fetch(path, { credentials: "same-origin", cache: "no-store" });
  const body = await res.json().catch(() => ({ error: `HTTP ${res.status}` }));
  if (!res.ok) throw Object.assign(new Error(body.error || `HTTP ${res.status}`), { status: res.status, body });
  return body;
}

export async function getText(path) {
  const res = await fetch(path, { credentials: "same-origin", cache: "no-store" });
  if (!res.ok) throw Object.assign(new Error(`HTTP ${res.status}`), { status: res.status });
  return res.text();
}

// POST /api/v1/patches: {status, body} whatever the status (the page shows refusals).
export async function postPatch(text, { dryRun }) {
  const res = await fetch(`/api/v1/patches${dryRun ? "?dry_run=1" : ""}`, {
    method: "POST",
    credentials: "same-origin",
    headers: { "Content-Type": "text/plain" },
    body: text,
  });
  const body = await res.json().catch(() => ({ error: `HTTP ${res.status}`, diagnostics: [] }));
  return { status: res.status, body };
}

// POST /api/v1/convert?to=xml|text: a controller or patch written by the server's own
// writers (what `cslc to-xml` / `cslc to-text` print). {ok, text} or {ok: false, body}.
export async function convert(text, to) {
  const xml = /^\s*(\uFEFF)?\s*</.test(text);
  const res = await fetch(`/api/v1/convert?to=${to}`, {
    method: "POST",
    credentials: "same-origin",
    headers: { "Content-Type": xml ? "application/xml" : "text/plain" },
    body: text,
  });
  if (res.ok) return { ok: true, text: await res.text() };
  const body = await res.json().catch(() => ({ error: `HTTP ${res.status}`, diagnostics: [] }));
  return { ok: false, status: res.status, body };
}

export const api = {
  me: () => getJson("/api/v1/me"),
  state: () => getJson("/api/v1/state"),
  tracks: () => getJson("/api/v1/tracks"),
  patches: () => getJson("/api/v1/patches"),
  history: (from, to) => getJson(`/api/v1/history?from=${from}&to=${to}`),
  controllerDot: () => getText("/api/v1/controller.dot"),
  postPatch,
  convert,
};
