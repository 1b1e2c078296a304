// The round trip engine -> vehicle -> engine over DDS (docs/PERFORMANCE.md): this process
// writes the Task_State (rt/csl/task_state, its QoS) with the four tasks of Figure 5; a
// forked process (another participant, as a vehicle) answers each with a task report
// (rt/csl/ccs/task_report, its QoS, liveliness and all). Counters: median and p99 of the
// round trips, microseconds. The one-machine configuration (loopback), domain 231.
#include <benchmark/benchmark.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <thread>
#include <vector>

#include "dds/codec.h"
#include "dds/config.h"
#include "dds/topics.h"
#include "ir/vocabulary.h"

namespace csl::dds {
namespace {

constexpr int kDomain = 231;

ir::TaskState fig5_like(double time) {
  ir::TaskState s{"publisher", time, {}};
  for (int i = 1; i <= 4; ++i) {
    ir::TaskRecord r;
    r.id = std::to_string(i);
    r.mission = "m" + r.id;
    ast::Primitive p;
    p.dimension = 1;
    for (int k = 0; k < 4; ++k) {
      ast::Point q;
      q.lat = 35.7 + 0.001 * k;
      q.lon = -120.7 - 0.001 * i;
      p.points.push_back(q);
    }
    r.definition = p;
    s.tasks.push_back(r);
  }
  return s;
}

bool wait_readable(dds_entity_t reader, double seconds) {
  const dds_entity_t ws = dds_create_waitset(DDS_CYCLONEDDS_HANDLE);
  const dds_entity_t cond = dds_create_readcondition(reader, DDS_ANY_STATE);
  dds_waitset_attach(ws, cond, 0);
  dds_attach_t fired = 0;
  const dds_return_t n = dds_waitset_wait(ws, &fired, 1, static_cast<dds_duration_t>(seconds * 1e9));
  dds_delete(cond);
  dds_delete(ws);
  return n > 0;
}

// The vehicle's side: every Task_State answered by a report carrying its send_time.
[[noreturn]] void echo() {
  std::string error;
  auto p = Participant::open(kDomain, localhost_config(), error);
  if (!p) _exit(1);
  auto in = Reader<TaskStateMsg>::open(*p, kTaskStateType, kTaskStateTopic, task_state_qos(), error);
  auto out = Writer<TaskReportMsg>::open(*p, kTaskReportType, kTaskReportTopic,
                                         task_report_qos(kDefaultLeaseSeconds), error);
  if (!in || !out) _exit(1);
  for (;;) {
    if (!wait_readable(in->get(), 10)) _exit(0);
    in->take([&](const TaskStateMsg& m, const dds_sample_info_t& info) {
      if (!info.valid_data) return;
      TaskReport r;
      r.vehicle = "uav1";
      r.send_time = m.send_time;
      r.plan = {PlanStep{"1", 0, 100}};
      OwnedSample<TaskReportMsg> s(kTaskReportType);
      encode(r, *s);
      out->write(s.value());
    });
  }
}

void BM_TaskStateRoundTrip(benchmark::State& state) {
  const pid_t child = fork();
  if (child == 0) echo();
  std::string error;
  auto p = Participant::open(kDomain, localhost_config(), error);
  auto out = Writer<TaskStateMsg>::open(*p, kTaskStateType, kTaskStateTopic, task_state_qos(), error);
  auto in = Reader<TaskReportMsg>::open(*p, kTaskReportType, kTaskReportTopic,
                                        task_report_qos(kDefaultLeaseSeconds), error);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (out->matched() == 0 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  std::vector<double> us;
  double sequence = 0;
  const auto round_trip = [&]() -> bool {
    sequence += 1;
    OwnedSample<TaskStateMsg> s(kTaskStateType);
    encode(fig5_like(sequence), *s);
    out->write(s.value());
    for (bool answered = false; !answered;) {
      if (!wait_readable(in->get(), 5)) return false;
      in->take([&](const TaskReportMsg& m, const dds_sample_info_t& info) {
        answered = answered || (info.valid_data && m.send_time == sequence);
      });
    }
    return true;
  };
  for (int i = 0; i < 50; ++i) round_trip();  // discovery settles, caches warm
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    if (!round_trip()) {
      state.SkipWithError("no answer in 5 s");
      break;
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    state.SetIterationTime(s);
    us.push_back(s * 1e6);
  }
  ::kill(child, SIGKILL);
  waitpid(child, nullptr, 0);
  if (us.empty()) return;
  std::sort(us.begin(), us.end());
  state.counters["median_us"] = us[us.size() / 2];
  state.counters["p99_us"] = us[std::min(us.size() - 1, us.size() * 99 / 100)];
}
BENCHMARK(BM_TaskStateRoundTrip)->UseManualTime()->Iterations(2000)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace csl::dds

BENCHMARK_MAIN();
