#pragma once
// An improved allocator: the multi-step greedy (greedy.h; optionally the partition
// construction of construction.h or the giant route of giant_route.h,
// LocalSearchOptions::construction) followed by a local search on
// the same objective (plan.h: minimise the makespan, then the total cost; or, with
// LocalSearchOptions::tie_break, the makespan, then the longest plans), costed by the
// same CostModel, so with DubinsCostModel it improves what the vehicles actually fly.
//
// Neighbourhoods, scanned in a fixed order (so the result is deterministic):
//   segment move  a run of 1..3 consecutive steps of one plan, moved (and possibly
//                 reversed) to any position of any plan: relocate and or-opt;
//   swap          two steps exchanged, within a plan or between two;
//   2-opt         a run of steps of one plan reversed;
//   tail exchange the tails of two plans after any two cut points exchanged (2-opt*).
// A move is taken as soon as it is strictly better (first improvement); passes repeat
// until one finds nothing or max_passes / max_evaluations is reached. Above
// candidate_list_above tasks, each pass starts with the moves of the longest plan (its
// segments, runs, swaps and tails), repeated while they shorten it: with many vehicles
// only those lower the makespan, and they cost a fraction of a full pass. Candidates are
// bounded before they are costed (the model's lower_bound for the first changed step,
// straight lines between visit points after it), so most cost no Dubins evaluation; when
// every task is a visit point, tail exchanges, insertions into another plan, swaps between
// plans and reversals are bounded in O(1) from each plan's sums of straight legs before the
// candidate is even built, and with candidate lists the positions next to a segment's
// near tasks are gathered from a task -> position index instead of tested one by one
// (both only skip work: the same candidates are costed, in the same order).
// A pass after the first scans only the moves that touch a plan changed since the pass
// before, or the longest plan (only_changed_plans), and a candidate is costed step by step
// only while it can still be better (early_exit: the same decisions, fewer evaluations).
// A pass also skips whole plans with no near task in a scanned plan, and pairs of plans
// whose tail exchanges all fail their O(1) bounds (both only skip work: the same
// candidates are costed).
// Then, `kicks` times, the best allocation is perturbed (1 to 3 runs of steps moved,
// the first from the longest plan, by a generator with a fixed seed, so the result is
// deterministic; or, with Kick::RuinRecreate, the default where tasks are spread out,
// strings of near tasks removed and put back where they cost least) and searched again
// from the kicked plans; the best is kept.
//
// Budgets: max_evaluations (deterministic: the same inputs give the same result on every
// machine) and, optionally, time_budget_seconds of wall clock (anytime: the search stops
// at the first check past it and returns the best allocation found so far, so the result
// then depends on the machine's speed and load). Either one ends the descents and kicks.
//
// Pinned steps (the first pinned[a] steps of agent a, e.g. the task it is flying) never
// move and nothing is put before them. A track task (never ends) may only be last in its
// plan. The result is never worse than the start by the search's ranking (tie_break below: its
// makespan is never longer), and it is the start if nothing improves.
#include <cstdint>
#include <vector>

#include "sim/ccs/cost_model.h"
#include "sim/ccs/plan.h"
#include "sim/ccs/problem.h"

namespace csl::ccs {

struct LocalSearchOptions {
  int max_segment = 3;               // longest run a segment move takes
  int max_passes = 100;              // per descent
  std::int64_t max_evaluations = 2'000'000;  // CostModel::append calls, all descents
  int kicks = 30;                    // perturbations after the first descent (Kicks)
  std::uint32_t seed = 0x5eed;       // of the perturbations' generator
  // Above this many tasks (visit points), a segment is inserted, and a step swapped, only
  // next to one of its `neighbours` nearest tasks (straight line): candidate lists, so
  // a pass is O(T (k + A)) costed candidates instead of O(T (T + A)); and each pass
  // starts with the longest plan's moves (above).
  int candidate_list_above = 40;
  int neighbours = 10;
  // Wall-clock seconds for the whole improved_allocate (greedy included) or
  // improve_allocation call; 0 = none (the default, so that runs are reproducible). Checked
  // every kTimeCheckEvaluations cost evaluations and between moves.
  double time_budget_seconds = 0;
  // Count the budget in this thread's CPU time instead of the wall clock: for measuring
  // the search on a shared machine (the wall clock is what a cycle has).
  bool time_budget_cpu = false;
  // improved_allocate's start (docs/CCS.md, "A partition construction" and "A giant route
  // construction"), where a construction applies (every task a visit point, no prefixes;
  // else the greedy): Greedy, the multi-step greedy; Partition, construction.h's
  // cluster-first route-second; Better: above partition_above tasks, both, and the search
  // starts from the better of the two (at or below it, the greedy alone); GiantRoute,
  // giant_route.h's route-first cluster-second; Best: above partition_above tasks, the
  // best of the greedy, the partition and the giant route; Auto (the default): Better
  // where the tasks are spread out (tasks_spread_out below), else Greedy. Measured
  // (docs/CCS.md, "Idle vehicles"): from the better start, with the longest plans' tie-break,
  // the search at 1,000 x 100 in 1 s is ~5 % shorter where tasks are spread out and ~2 %
  // longer where they lie about a turn radius apart.
  enum class Construction { Greedy, Partition, Better, GiantRoute, Best, Auto };
  Construction construction = Construction::Auto;
  int partition_above = 40;
  // Of two allocations with the same makespan, which one the search prefers (docs/CCS.md,
  // "Idle vehicles"): TotalCost, the lower total cost (plan.h's objective); LongestPlans,
  // the lower sum of the plans' times to the 8th power, which the longest plans dominate
  // (a smooth leximax: shortening the second longest plan counts, and a vehicle left idle
  // takes work, where the total cost would keep it idle rather than pay the metres to
  // reach a task); Auto (the default), LongestPlans above longest_plans_above tasks where
  // they are spread out (tasks_spread_out), else TotalCost (on the paper's workload, a few
  // tasks a batch, the total cost's tie-break gave shorter missions in cslexp table2).
  // Descents, kicks and the final choice against the start rank by the same one, so the
  // makespan is never longer than the start's; with LongestPlans the total cost may be
  // higher at the same makespan.
  enum class TieBreak { TotalCost, LongestPlans, Auto };
  TieBreak tie_break = TieBreak::Auto;
  int longest_plans_above = 40;
  // The kick (docs/CCS.md, "Ruin and recreate where tasks are spread out"): Moves, the
  // random runs of steps above; RuinRecreate, strings of near tasks removed from a few
  // plans (about ruin_tasks tasks, strings of at most ruin_string steps, the first near a
  // task of the longest plan every other kick) and put back one by one where they cost
  // least (slack induction by string removals, SISR); Auto (the default), RuinRecreate
  // where the tasks are spread out (tasks_spread_out below), else Moves. Measured
  // (2026-12-17): at the paper's density 0.3-2.6 % shorter makespans from 30 to 1,000
  // tasks; where tasks lie nearer, better on some instances and worse on others (and 3 %
  // worse at 1,000 x 100 a turn radius apart).
  enum class Kick { Moves, RuinRecreate, Auto };
  Kick kick = Kick::Auto;
  int ruin_tasks = 30;
  int ruin_string = 10;
  // Two ways of saving work, both on by default (off: the search as it was before them,
  // for tests and measurements). only_changed_plans: a pass after the first (and the
  // descent after a kick) scans only the moves that involve a plan changed since the pass
  // before, or the longest plan; a move between two other plans was rejected and would be
  // again, so this changes which local optimum is reached, not what a move must gain.
  // early_exit: a candidate is costed step by step only while what it has cost plus
  // straight lines for the rest could still be better (the same decisions as costing it
  // in full, fewer evaluations).
  bool only_changed_plans = true;
  bool early_exit = true;
};

// Whether the problem's tasks are spread out against the fleet's turns: every task a visit
// point, and the median distance from a task to its nearest other task (over at most
// kSpreadSample tasks taken evenly, so O(T)) at least kSpreadTurnRadii times the fleet's
// largest turn radius under `model` (CostModel::turn_radius: a point mass has none, so its
// visit points are always spread out). Where tasks lie nearer, much of a route is turns,
// and moving work between vehicles costs turns. Past 2 R a leg is flown as a turn then a
// straight (the lower bound's arrivals rule, lower_bound.h, draws that line); the 4 is
// measured (docs/CCS.md, "Idle vehicles"): at 1 R (1,000 x 100 in the 10 km square) the
// longest plans' tie-break and the better start made the search ~2 % worse, at 3.3 R
// (100 x 10 there) no better, at 6 R (the paper's density) 1-5 % better; without turns
// (PointMassCostModel) 5 % better at 1,000 x 100 in the 10 km square and the same at 100 x 10.
inline constexpr int kSpreadSample = 256;
inline constexpr double kSpreadTurnRadii = 4;
[[nodiscard]] bool tasks_spread_out(const Problem& problem, const CostModel& model);

// How often (in CostModel::append calls) the local search reads the clock.
inline constexpr std::int64_t kTimeCheckEvaluations = 256;

struct LocalSearchStats {
  int passes = 0;
  int moves = 0;                // improving moves taken
  int kicks_improved = 0;       // perturbations that led to a better allocation
  std::int64_t evaluations = 0; // CostModel::append calls
  bool out_of_time = false;     // stopped by time_budget_seconds
};

// Improves `start` (whose plans hold indices into problem.tasks); pinned[a] steps of
// agent a stay where they are (missing entries: 0).
[[nodiscard]] Allocation improve_allocation(const Problem& problem, const CostModel& model,
                                            const Allocation& start,
                                            const std::vector<int>& pinned = {},
                                            const LocalSearchOptions& options = {},
                                            LocalSearchStats* stats = nullptr);

// greedy_allocate(problem, model, prefixes) (or the partition construction, per
// options.construction), then improve_allocation with the prefixes pinned. The drop-in
// replacement for greedy_allocate.
[[nodiscard]] Allocation improved_allocate(const Problem& problem, const CostModel& model,
                                           const TaskOrders& prefixes = {},
                                           const LocalSearchOptions& options = {},
                                           LocalSearchStats* stats = nullptr);

// "Exact where it fits" (docs/CCS.md): after the local search, a batch of at most
// max_tasks open tasks (outside the prefixes) is searched exactly by fleet_optimum
// (fleet_optimum.h), from the local search's makespan, within max_evaluations cost
// evaluations; a better allocation it finds replaces the local search's (proven or not:
// every allocation it returns is valid). The defaults keep the worst case within a few
// ms of a 4 Hz cycle (measured in docs/CCS.md).
struct ExactFitOptions {
  int max_tasks = 10;
  std::int64_t max_evaluations = 100'000;
};

// improved_allocate, then the exact search where it fits.
[[nodiscard]] Allocation best_allocate(const Problem& problem, const CostModel& model,
                                       const TaskOrders& prefixes = {},
                                       const ExactFitOptions& exact = {},
                                       const LocalSearchOptions& options = {});

// Which allocator a caller (the Ccs facade, the protocol, the experiment) uses: Greedy
// (the paper's multi-step greedy) or Improved (best_allocate).
enum class AllocatorKind { Greedy, Improved };
[[nodiscard]] Allocation allocate(AllocatorKind kind, const Problem& problem,
                                  const CostModel& model, const TaskOrders& prefixes = {});

}  // namespace csl::ccs
