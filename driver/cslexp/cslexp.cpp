#include "driver/cslexp/cslexp.h"

#include <CLI/CLI.hpp>

#include <chrono>
#include <limits>
#include <ostream>

#include "dds/config.h"
#include "driver/child_process.h"
#include "driver/command_line.h"
#include "driver/cslexp/dds_fleet.h"
#include "experiment/experiment.h"

namespace csl::driver {

using experiment::ExperimentOptions;
using experiment::ExperimentResult;
using experiment::RunKind;
using experiment::run_experiment;
namespace {

void add_common(CLI::App& command, ExperimentOptions& o) {
  command.add_option("--seed", o.workload.seed, "Random seed of the workload")
      ->default_val(1)
      ->check(whole_number_in(0, std::numeric_limits<std::uint64_t>::max()));
  command.add_option("--batches", o.workload.batches, "Number of batches")
      ->default_val(32)
      ->check(CLI::Range(1, 1000));
  command.add_option("--headings", o.headings, "Headings of the exact Dubins solver's grid")
      ->default_val(16)
      ->check(CLI::Range(1, 64));
  command.add_option("--out", o.out_dir, "Output folder (report, CSV, SVG)")->required();
}

}  // namespace

int run_cslexp(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  CLI::App app{"cslexp: the CSL paper's experiment (section V, Table II, Figures 13-14)"};
  app.require_subcommand(1);
  ExperimentOptions o;
  bool quiet = false;
  std::vector<std::string> runs;
  int example = 0;
  CLI::App* table = app.add_subcommand("table2", "Run the experiment through the engine");
  add_common(*table, o);
  table->add_option("--allocator", runs,
                    "The CCS runs, side by side: distributed (plan consensus, sim/ccs/protocol_agent.h), "
                    "greedy, improved (central); default all three")
      ->delimiter(',')
      ->check(CLI::IsMember({"distributed", "greedy", "improved"}));
  table->add_option("--loss", o.distributed.network.loss,
                    "distributed: probability that a message is lost")
      ->default_val(0.0)
      ->check(number_in(0, 0.95));
  table->add_option("--latency", o.distributed.network.latency_rounds,
                    "distributed: message delay in rounds (one round per 0.25 s cycle)")
      ->default_val(1)
      ->check(CLI::Range(1, 100));
  table->add_option("--work-dir", o.work_dir,
                    "Keep the engine runs' RPL folders and journals here (default: a scratch folder "
                    "in /dev/shm, removed at the end)");
  table->add_option("--example-batch", example,
                    "The batch drawn in figure 13 (1-based; default: the largest)")
      ->check(CLI::PositiveNumber);
  table->add_flag("--quiet,-q", quiet, "No progress lines");
  std::string transport = "inprocess";
  DdsFleetOptions dds;
  dds.cslfleet = sibling_program("cslfleet");
  table->add_option("--transport", transport,
                    "inprocess (the simulated fleet in this process) or dds (one cslvehicle "
                    "process per vehicle, started by cslfleet; docs/DDS.md)")
      ->check(CLI::IsMember({"inprocess", "dds"}))
      ->default_val("inprocess");
  table->add_option("--speed", dds.speed,
                    "dds: simulated seconds per wall second (the vehicles' and the engine's)")
      ->default_val(20)
      ->check(number_in(0.1, 100));
  table->add_option("--domain", dds.domain, "dds: DDS domain id")
      ->default_val(0)
      ->check(CLI::Range(0, dds::kMaxDomainId));
  table->add_option("--dds-config", dds.config,
                    "dds: CycloneDDS XML configuration (default: CYCLONEDDS_URI if set, else "
                    "the one-machine configuration)")
      ->check(CLI::ExistingFile);
  table->add_option("--cslfleet", dds.cslfleet,
                    "dds: the cslfleet program to start (default: the one beside cslexp, or "
                    "in the build tree, else on PATH)");
  CLI::App* quality = app.add_subcommand("quality", "Only the allocation-quality study");
  add_common(*quality, o);
  quality->add_option("--seeds", o.seeds, "Pool this many consecutive seeds")
      ->default_val(1)
      ->check(CLI::Range(1, 1000));
  quality->add_option("--loss", o.distributed.network.loss,
                      "The distributed protocol's network: probability that a message is lost")
      ->default_val(0.0)
      ->check(number_in(0, 0.95));
  quality->add_option("--latency", o.distributed.network.latency_rounds,
                      "The distributed protocol's network: message delay in rounds")
      ->default_val(1)
      ->check(CLI::Range(1, 100));
  quality->add_flag("--quiet,-q", quiet, "No progress lines");
  if (auto code = parse_command_line(app, argc, argv, out, err)) return *code;
  o.engine = table->parsed();
  if (!runs.empty()) {
    o.runs.clear();
    for (const std::string& r : runs) {
      o.runs.push_back(r == "distributed" ? RunKind::Distributed
                       : r == "greedy"    ? RunKind::Greedy
                                          : RunKind::Improved);
    }
  }
  o.distributed.network.seed = o.workload.seed;
  if (transport == "dds") {
    // The vehicles run the distributed protocol themselves, over a real network.
    for (const std::string& r : runs) {
      if (r != "distributed") {
        err << "cslexp: --transport dds: the vehicles run the distributed CCS; --allocator "
            << r << " is an in-process run\n";
        return kExitUsage;
      }
    }
    if (table->count("--latency") > 0) {
      err << "cslexp: --transport dds: --latency is the simulated network's (DDS has its own)\n";
      return kExitUsage;
    }
    dds.drop = o.distributed.network.loss;  // --loss: each vehicle's --drop
    o.external = dds_fleet(dds);
    o.external_name = "distributed-dds";
  } else {
    for (const char* option : {"--speed", "--domain", "--dds-config", "--cslfleet"}) {
      if (table->count(option) > 0) {
        err << "cslexp: " << option << " needs --transport dds\n";
        return kExitUsage;
      }
    }
  }
  if (example > 0) o.example_batch = example;
  const auto started = std::chrono::steady_clock::now();
  if (!quiet) {
    o.progress = [&err, started](const std::string& line) {
      const double s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      err << "cslexp: [" << static_cast<int>(s * 10) / 10.0 << " s] " << line << '\n';
    };
  }
  std::string error;
  const std::optional<ExperimentResult> result = run_experiment(o, error);
  if (!result) {
    err << "cslexp: " << error << '\n';
    return kExitErrors;
  }
  out << result->report;
  for (const std::string& f : result->files) out << "wrote " << f << '\n';
  return kExitOk;
}

}  // namespace csl::driver
