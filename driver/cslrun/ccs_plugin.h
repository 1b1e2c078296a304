#pragma once
// The hook through which a CCS implementation plugs into cslrun: each plugin adds its
// options to the command line and, when they were given, builds the CcsPort the engine
// runs against. There are three: the TestCcs (--test-ccs SCRIPT, test_ccs_plugin.h), the
// simulated fleet (--sim, sim_plugin.h) and vehicle processes over DDS (--dds,
// dds_plugin.h); tools/cslrun/main.cpp lists them. With no plugin selected the engine runs with a NullCcs.
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>

#include "runtime/engine/ccs_port.h"
#include "runtime/engine/clock.h"

namespace csl::runtime {
class Engine;
struct EngineConfig;
}

namespace CLI {
class App;
}

namespace csl::driver {

// The bounds of cslrun's numeric options (docs/ENGINE.md, "cslrun"): every time (--until,
// --patch T, ...) is at most kMaxSeconds (about 31 years), every period at least
// kMinPeriod, so that cycle numbers stay exact in an int64.
inline constexpr double kMaxSeconds = 1e9;
inline constexpr double kMinPeriod = 1e-3;
inline constexpr double kMaxPeriod = 3600;
inline constexpr int kMaxFiringsPerCycle = 1000000;

// What a plugin may need to build its port.
struct CcsContext {
  double period = 0;
  std::string out_dir;
  std::string rpl_dir;  // where timed patches are submitted, like a user's
  std::optional<std::string> initial_path;  // the initial controller, if one was given
};

class CcsPlugin {
 public:
  virtual ~CcsPlugin() = default;
  virtual void add_options(CLI::App& app) = 0;
  // Whether the user asked for this plugin (its options were given).
  [[nodiscard]] virtual bool selected() const = 0;
  // The name used in messages ("--test-ccs").
  [[nodiscard]] virtual std::string name() const = 0;
  // Builds the port; nullptr with `error` (ready to print) on failure, e.g. a bad script.
  virtual std::unique_ptr<runtime::CcsPort> make(const CcsContext& context,
                                                 std::string& error) = 0;

  // Run hooks, called only on the selected plugin; the defaults change nothing.
  // The clock the run uses when --clock is not given.
  [[nodiscard]] virtual std::optional<runtime::ClockKind> clock_kind() const {
    return std::nullopt;
  }
  // Whether done() can end a run: `--until done` is accepted, and a simulated clock
  // needs no --until.
  [[nodiscard]] virtual bool can_end_run() const { return false; }
  // After each cycle of a `--until done` run: true when nothing more can happen by
  // itself, which ends the run (finished normally).
  virtual bool done(const runtime::Engine& /*engine*/) { return false; }
  // After each cycle: true ends the run with exit code 1 (after_run reports why).
  [[nodiscard]] virtual bool failed() const { return false; }
  // After make(): what the plugin's run needs of the engine (timed patches, whether its
  // port can continue a journaled run).
  virtual void configure(runtime::EngineConfig& /*config*/) const {}
  // After the run (also after a failure): extra outputs, a summary on `out`. false with
  // `error` makes the exit code 1.
  virtual bool after_run(runtime::Engine& /*engine*/, std::ostream& /*out*/,
                         std::string& /*error*/) {
    return true;
  }
};

}  // namespace csl::driver
