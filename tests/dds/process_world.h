#pragma once
// What the tests of CSL's processes over DDS share (dds_process_test.cpp,
// dds_duplicate_id_test.cpp): a World of cslvehicle and cslrun --dds processes on the
// test's own DDS domain (tests/dds/test_domain.h) and temporary folder, whose processes
// are killed when it ends (Child's destructor); bounded waits on conditions; the task
// history of the engine's journal.
#include <fmt/format.h>
#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "runtime/engine/sqlite_db.h"
#include "sim/runner/summary.h"
#include "tests/dds/test_domain.h"
#include "tests/runtime_engine/child_process.h"
#include "tests/runtime_engine/engine_fixture.h"

namespace csl::dds::process_test {

using runtime::testing::Child;
using runtime::testing::TempDir;
using sim_runner::HistoryEvent;
using Clock = std::chrono::steady_clock;

constexpr double kSpeed = 40;
constexpr double kWait = 90;  // seconds: the bound of every wait (a loaded 2-core machine)

inline std::string example(const std::string& name) {
  return std::string(CSL_SOURCE_DIR) + "/examples/" + name;
}

inline std::string read(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

inline bool wait_until(const std::function<bool()>& condition, double seconds = kWait) {
  const auto deadline = Clock::now() + std::chrono::duration<double>(seconds);
  while (Clock::now() < deadline) {
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return condition();
}

struct VehicleAt {
  std::string id;
  double lat, lon, yaw;
};
// The two UAVs of examples/fleets/two-uavs.xml.
inline const VehicleAt kUav1{"uav1", 35.6970, -120.7950, 90};
inline const VehicleAt kUav2{"uav2", 35.6920, -120.7950, 90};

class World {
 public:
  // `index`: the test's own number (tests/dds/test_domain.h): domains of different tests never meet.
  explicit World(int index) : domain_(testing::test_domain(index)) {}

  // `name`: of the process and its log (default: the vehicle's id; another for a second
  // process with the same id).
  Child& vehicle(const VehicleAt& v, std::vector<std::string> extra = {}, std::string name = "") {
    std::vector<std::string> args = {"--id", v.id, "--lat", fmt::format("{}", v.lat), "--lon",
                                     fmt::format("{}", v.lon), "--yaw", fmt::format("{}", v.yaw),
                                     "--domain", std::to_string(domain_), "--speed",
                                     fmt::format("{}", kSpeed)};
    args.insert(args.end(), extra.begin(), extra.end());
    if (name.empty()) name = v.id;
    auto& child = vehicles_[name];
    child = std::make_unique<Child>(CSLVEHICLE_PATH, args, log_of(name));
    return *child;
  }
  Child& vehicle_process(const std::string& id) { return *vehicles_.at(id); }

  Child& engine(const std::string& initial, const std::string& until = "done") {
    std::vector<std::string> args = {"--dds", "--domain", std::to_string(domain_), "--out",
                                     dir_ / "out", "--rpl-dir", dir_ / "rpl", "--until", until,
                                     "--speed", fmt::format("{}", kSpeed), "--no-sync", "-q"};
    if (!initial.empty()) {
      args.push_back("--initial");
      args.push_back(initial);
    }
    std::filesystem::create_directories(dir_.path() / "rpl");
    engine_ = std::make_unique<Child>(CSLRUN_PATH, args, log_of("engine"));
    return *engine_;
  }
  Child& engine_process() { return *engine_; }
  // The engine's exit code once it ends, within kWait.
  int engine_end() {
    std::optional<int> code;
    wait_until([&] { return (code = engine_->poll()).has_value(); });
    return code.value_or(-1);
  }

  [[nodiscard]] std::string log_of(const std::string& name) const { return dir_ / (name + ".log"); }
  [[nodiscard]] std::string log(const std::string& name) const { return read(log_of(name)); }
  [[nodiscard]] bool logged(const std::string& name, const std::string& text) const {
    return log(name).find(text) != std::string::npos;
  }
  // Which vehicle logged "flying TASK" first, within kWait; empty if none.
  std::string flier_of(const std::string& task) const {
    std::string who;
    wait_until([&] {
      for (const auto& [id, child] : vehicles_) {
        if (logged(id, fmt::format("{}: flying {}\n", id, task))) who = id;
      }
      return !who.empty();
    });
    return who;
  }
  // How many times any vehicle logged "done TASK".
  int flown(const std::string& task) const {
    int n = 0;
    for (const auto& [id, child] : vehicles_) {
      const std::string text = log(id), line = fmt::format("{}: done {}\n", id, task);
      for (auto at = text.find(line); at != std::string::npos; at = text.find(line, at + 1)) ++n;
    }
    return n;
  }

  std::vector<HistoryEvent> history() const {
    std::string error;
    auto db = runtime::sql::Database::open(dir_ / "out/journal.sqlite", error,
                                           runtime::sql::Database::Mode::Existing);
    if (!db) return {};
    return sim_runner::read_task_history(*db, error).value_or(std::vector<HistoryEvent>{});
  }
  // The rows of a query on the journal, every column as text; empty while it cannot be
  // read (not yet written, or locked by the engine for a moment).
  std::vector<std::vector<std::string>> journal(const std::string& query) const {
    std::string error;
    auto db = runtime::sql::Database::open(dir_ / "out/journal.sqlite", error,
                                           runtime::sql::Database::Mode::Existing);
    std::vector<std::vector<std::string>> rows;
    if (!db) return rows;
    auto stmt = runtime::sql::Statement::prepare(*db, query);
    if (!stmt) return rows;
    while (stmt->step() == runtime::sql::Statement::Step::Row) {
      std::vector<std::string> row;
      for (int i = 0; i < stmt->column_count(); ++i) row.push_back(stmt->column_text(i));
      rows.push_back(std::move(row));
    }
    return rows;
  }
  std::string dir(const std::string& name) const { return dir_ / name; }
  [[nodiscard]] int domain() const { return domain_; }

 private:
  int domain_;
  TempDir dir_;
  std::map<std::string, std::unique_ptr<Child>> vehicles_;
  std::unique_ptr<Child> engine_;
};

// The events of one task, and what they say.
struct TaskLog {
  std::vector<HistoryEvent> events;
  [[nodiscard]] int count(ir::TaskStatus s) const {
    int n = 0;
    for (const auto& e : events) n += e.to == s ? 1 : 0;
    return n;
  }
  [[nodiscard]] std::string agent_of(ir::TaskStatus s) const {
    for (const auto& e : events) {
      if (e.to == s) return e.agent;
    }
    return "";
  }
  // The agent of the last event (the one the task is assigned to now).
  [[nodiscard]] std::string last_agent() const { return events.empty() ? "" : events.back().agent; }
  [[nodiscard]] std::optional<double> when(ir::TaskStatus s) const {
    for (const auto& e : events) {
      if (e.to == s) return e.time;
    }
    return std::nullopt;
  }
};
inline TaskLog of(const std::vector<HistoryEvent>& history, const std::string& task) {
  TaskLog t;
  for (const auto& e : history) {
    if (e.task == task) t.events.push_back(e);
  }
  return t;
}

using ir::TaskStatus;

inline std::vector<pid_t> children_of(pid_t pid) {
  std::istringstream in(read(fmt::format("/proc/{}/task/{}/children", pid, pid)));
  std::vector<pid_t> out;
  for (pid_t p = 0; in >> p;) out.push_back(p);
  return out;
}

}  // namespace csl::dds::process_test
