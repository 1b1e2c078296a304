// The page's model of the live run (server/page/js/model.js) fed a state answer and the
// event stream in the orders a busy server can deliver them (they travel on separate
// connections). No browser, no server: the events and answers are written here.
//   node --test tests/page/model.test.mjs
import { test } from "node:test";
import assert from "node:assert/strict";
import { Model } from "../../server/page/js/model.js";

// GET /api/v1/state at `cycle` with these tasks ([id, status, agent]).
function state(cycle, tasks) {
  return {
    cycle, time: cycle * 0.25,
    tasks: tasks.map(([id, status, agent]) => ({ id, mission: "P", status, agent: agent ?? null, step: 0, created: 0, status_time: 0 })),
    resources: [], tokens: [], controller: { missions: [], transitions: [] },
  };
}
// event: cycle, each change [task, from, to, agent].
function cycle(n, changes, extra = {}) {
  return { cycle: n, time: n * 0.25, firings: [], ...extra,
           tasks: changes.map(([task, from, to, agent]) => ({ task, mission: "P", from, to, agent: agent ?? "", cause: "" })) };
}
const statusOf = (model, id) => model.live.tasks.get(id)?.status;

test("a state answer that the event stream overtook leaves the events' task changes and asks to be fetched again", () => {
  const model = new Model();
  model.restartStream();  // event: hello
  assert.equal(model.loadState(state(100, [["1", "assigned", "uav1"]])), true);
  // The patch's cycle makes task p1 (todo): the page asks for the state.
  assert.equal(model.applyCycle(cycle(113, [["p1", null, "todo"]], { patch: { number: 1, status: "applied" } })).refetchState, true);
  // Two cycles later the CCS assigns it; that event arrives before the answer.
  model.applyCycle(cycle(115, [["p1", "todo", "assigned", "uav1"]]));
  assert.equal(statusOf(model, "p1"), "assigned");
  // The answer, of cycle 113, is older than the event: refused, nothing changes.
  assert.equal(model.loadState(state(113, [["1", "assigned", "uav1"], ["p1", "todo"]])), false);
  assert.equal(statusOf(model, "p1"), "assigned", "the task is not shown todo again");
  assert.equal(model.live.tasks.get("p1").agent, "uav1");
  // Fetched again (the server's state is at least as new as the events it sent).
  assert.equal(model.loadState(state(116, [["1", "assigned", "uav1"], ["p1", "assigned", "uav1"]])), true);
  assert.equal(statusOf(model, "p1"), "assigned");
});

test("an event of a cycle the loaded state already holds does not change its tasks", () => {
  const model = new Model();
  model.restartStream();
  assert.equal(model.loadState(state(120, [["p1", "done", "uav1"]])), true);
  // A late event of cycle 118 (p1 assigned then) is in the state already.
  const again = model.applyCycle(cycle(118, [["p1", "todo", "assigned", "uav1"], ["p2", null, "todo"]]));
  assert.equal(statusOf(model, "p1"), "done");
  assert.equal(model.live.tasks.has("p2"), false);
  assert.equal(again.refetchState, false);
  // A newer event applies.
  model.applyCycle(cycle(121, [["p2", null, "todo"]]));
  assert.equal(statusOf(model, "p2"), "todo");
});

test("after a new stream (hello or resync) a state of an earlier cycle is loaded: a restarted engine may number its cycles below the ones seen", () => {
  const model = new Model();
  model.restartStream();
  model.loadState(state(500, [["p1", "assigned", "uav1"]]));
  model.applyCycle(cycle(510, [["p1", "assigned", "done", "uav1"]]));
  assert.equal(model.loadState(state(400, [["p1", "assigned", "uav1"]])), false);
  model.restartStream();
  assert.equal(model.loadState(state(400, [["p1", "assigned", "uav1"]])), true);
  assert.equal(statusOf(model, "p1"), "assigned");
  model.applyCycle(cycle(401, [["p1", "assigned", "done", "uav1"]]));
  assert.equal(statusOf(model, "p1"), "done");
});

test("a submission whose outcome the event stream told before the POST's answer was handled stays applied", () => {
  const model = new Model();
  model.restartStream();
  model.loadState(state(10, []));
  // The engine applies patch 4 in cycle 11; its event arrives first...
  model.applyCycle(cycle(11, [], { patch: { number: 4, status: "applied", author: "root" } }));
  // ... then the page handles the 202 of its POST.
  model.submitted(4, "root", 2.5);
  assert.equal(model.patches.get(4).status, "applied", "not shown pending again");
  assert.equal(model.patches.get(4).submitted, 2.5);
  // A submission whose outcome is not known yet is pending.
  model.submitted(5, "root", 2.75);
  assert.equal(model.patches.get(5).status, "pending");
  model.applyCycle(cycle(12, [], { patch: { number: 5, status: "rejected", author: "root" } }));
  assert.equal(model.patches.get(5).status, "rejected");
});
