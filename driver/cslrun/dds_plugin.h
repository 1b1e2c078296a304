#pragma once
// The DDS transport's cslrun plugin (ccs_plugin.h): `--dds [--domain N] [--dds-config FILE]
// [--lease S] [--todo-warning S]`. The engine's CCS port is dds::EnginePort
// (dds/engine_port.h): one process per vehicle (cslvehicle, cslfleet), found by DDS
// discovery in domain N. The run is paced by the wall clock (--speed X: X simulated
// seconds per wall second, as the vehicles' --speed); it can end with --until done, and a
// restart on the same --out resumes (the vehicles keep flying). After the run:
// summary.txt in --out. External signals on rt/csl/signal (the port's SignalReader) are
// one more signal source of the run. docs/DDS.md.
#include <memory>
#include <optional>
#include <string>

#include "driver/cslrun/ccs_plugin.h"

namespace csl::dds {
class EnginePort;
}

namespace csl::driver {

class DdsPlugin final : public CcsPlugin {
 public:
  DdsPlugin();
  ~DdsPlugin() override;
  void add_options(CLI::App& app) override;
  [[nodiscard]] bool selected() const override;
  [[nodiscard]] std::string name() const override { return "--dds"; }
  std::unique_ptr<runtime::CcsPort> make(const CcsContext& context, std::string& error) override;
  [[nodiscard]] std::optional<runtime::ClockKind> clock_kind() const override {
    return runtime::ClockKind::Wall;
  }
  [[nodiscard]] bool can_end_run() const override { return true; }
  bool done(const runtime::Engine& engine) override;
  void configure(runtime::EngineConfig& config) const override;
  bool after_run(runtime::Engine& engine, std::ostream& out, std::string& error) override;
  [[nodiscard]] const dds::EnginePort* port() const { return port_; }

 private:
  struct Options;
  std::unique_ptr<Options> o_;
  dds::EnginePort* port_ = nullptr;  // alive from make() until the caller drops the port
  std::string out_dir_, rpl_dir_;
  double period_ = 0;
};

std::unique_ptr<CcsPlugin> make_dds_plugin();

}  // namespace csl::driver
