// The live stream (GET /api/v1/events, Server-Sent Events). EventSource reconnects by
// itself with Last-Event-ID; the server answers `resync` when events were lost, and the
// page then reloads the state. Each handler's time (performance.now()) is recorded in
// `stats`, which the benchmark (tests/page/bench.mjs) reads.

export const stats = { handled: 0, durations: [], types: [] };
const kKeptDurations = 5000;

// Records the time `work` took under `type` (also for the reloads events ask for).
export function record(type, took) {
  stats.handled += 1;
  stats.durations.push(took);
  stats.types.push(type);
  if (stats.durations.length > kKeptDurations) { stats.durations.shift(); stats.types.shift(); }
}

function timed(type, handler) {
  return (message) => {
    const start = performance.now();
    try {
      handler(JSON.parse(message.data || "{}"));
    } catch (e) {
      console.error("event handler failed", e);
    }
    record(type, performance.now() - start);
  };
}

// handlers: {hello, cycle, vehicles, resync, open, error}
export function connectEvents(handlers) {
  const source = new EventSource("/api/v1/events");
  for (const type of ["hello", "cycle", "vehicles", "resync"]) {
    if (handlers[type]) source.addEventListener(type, timed(type, handlers[type]));
  }
  source.onopen = () => handlers.open && handlers.open();
  source.onerror = () => handlers.error && handlers.error(source.readyState);
  return source;
}
