#pragma once
// The hook through which a CCS implementation plugs into cslrun: each plugin adds its
// options to the command line and, when they were given, builds the CcsPort the engine
// runs against. cslrun has the TestCcs plugin (--test-ccs SCRIPT); the simulated fleet
// adds its own (--sim --fleet FILE) from the sim library, and main.cpp lists it.
// With no plugin selected the engine runs with a port that reports nothing.
#include <memory>
#include <string>

#include "runtime/engine/ccs_port.h"

namespace CLI {
class App;
}

namespace csl::tools {

// What a plugin may need to build its port.
struct CcsContext {
  double period = 0;
  std::string out_dir;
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
};

// A port that publishes to nobody and reports nothing: tasks stay todo.
class NullCcs final : public runtime::CcsPort {
 public:
  void publish(const ir::TaskState& /*changed*/) override {}
  runtime::CcsReport collect() override { return {}; }
};

}  // namespace csl::tools
