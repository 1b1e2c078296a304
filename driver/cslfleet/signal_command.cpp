#include "driver/cslfleet/signal_command.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <optional>
#include <ostream>
#include <string>
#include <thread>

#include "dds/codec.h"
#include "dds/config.h"
#include "dds/endpoint.h"
#include "dds/signal_message.h"
#include "dds/topics.h"
#include "driver/command_line.h"

namespace csl::driver {

struct SignalCommand::Options {
  std::string name;
  bool clear = false;
  std::optional<double> lat, lon;
  std::string source;
  int domain = 0;
  std::optional<std::string> config;
  double wait = 10;
};

SignalCommand::SignalCommand() : o_(std::make_unique<Options>()) {}
SignalCommand::~SignalCommand() = default;

void SignalCommand::add_to(CLI::App& app) {
  command_ = app.add_subcommand(
      "signal", "Set or clear an external signal over DDS (rt/csl/signal), for an engine under "
                "cslrun --dds");
  command_->add_option("NAME", o_->name, "The signal's name ([A-Za-z_][A-Za-z0-9_]*)")->required();
  command_->add_flag("--clear", o_->clear, "Clear the signal (default: set it)");
  auto* lat = command_->add_option("--lat", o_->lat, "Where it was seen: latitude, degrees")
                  ->check(number_in(-90, 90));
  auto* lon = command_->add_option("--lon", o_->lon, "Where it was seen: longitude, degrees")
                  ->check(number_in(-180, 180));
  lat->needs(lon);
  lon->needs(lat);
  command_->add_option("--source", o_->source,
                       "Who raises it (journaled as dds:SOURCE): at most 64 letters, digits, "
                       "'_', '-' and '.'; default: none (dds)");
  command_->add_option("--domain", o_->domain, "DDS domain id (as the engine's)")
      ->default_val(0)
      ->check(CLI::Range(0, dds::kMaxDomainId));
  command_->add_option("--dds-config", o_->config, "CycloneDDS XML configuration")
      ->check(CLI::ExistingFile);
  command_->add_option("--wait", o_->wait,
                       "Seconds to wait for a reader to match and to acknowledge the signal")
      ->default_val(10)
      ->check(number_in(0.1, 3600));
}

bool SignalCommand::chosen() const { return command_ != nullptr && command_->parsed(); }

int SignalCommand::run(std::ostream& out, std::ostream& err) {
  dds::SignalWire signal;
  signal.name = o_->name;
  signal.value = !o_->clear;
  if (o_->lat && o_->lon) signal.point = runtime::GeoPoint{*o_->lat, *o_->lon};
  signal.source = o_->source;
  // The engine's checks, so that what it would refuse is not sent.
  if (auto bad = dds::signal_wire_error(signal)) {
    err << "cslfleet: " << *bad << '\n';
    return kExitUsage;
  }
  std::string error;
  auto config = dds::choose_config(o_->config, error);
  if (!config) {
    err << "cslfleet: " << error << '\n';
    return kExitErrors;
  }
  auto participant = dds::Participant::open(o_->domain, *config, error);
  if (!participant) {
    err << "cslfleet: " << error << '\n';
    return kExitErrors;
  }
  auto writer = dds::Writer<dds::SignalMsg>::open(*participant, dds::kSignalType,
                                                  dds::kSignalTopic, dds::signal_qos(), error);
  if (!writer) {
    err << "cslfleet: " << error << '\n';
    return kExitErrors;
  }
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::duration<double>(o_->wait);
  while (writer->matched() == 0 && Clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (writer->matched() == 0) {
    err << fmt::format("cslfleet: no engine reads {} in domain {} (waited {} s); nothing was sent\n",
                       dds::kSignalTopic, o_->domain, o_->wait);
    return kExitErrors;
  }
  dds::OwnedSample<dds::SignalMsg> sample(dds::kSignalType);
  signal.send_time = std::chrono::duration<double>(
                         std::chrono::system_clock::now().time_since_epoch())
                         .count();
  dds::encode(signal, *sample);
  if (!writer->write(sample.value())) {
    err << "cslfleet: DDS refused the sample\n";
    return kExitErrors;
  }
  const double left = std::chrono::duration<double>(deadline - Clock::now()).count();
  const dds_return_t acked = dds_wait_for_acks(
      writer->get(), static_cast<dds_duration_t>(std::llround(std::max(left, 0.1) * 1e9)));
  if (acked != DDS_RETCODE_OK) {
    err << fmt::format("cslfleet: the signal was not acknowledged within {} s ({})\n", o_->wait,
                       dds::error_text(acked));
    return kExitErrors;
  }
  const std::string where =
      signal.point ? fmt::format(" at {:.8g}, {:.8g}", signal.point->lat, signal.point->lon) : "";
  out << fmt::format("cslfleet: signal {} {}{} sent in domain {}, acknowledged by {} reader(s)\n",
                     signal.name, signal.value ? "set" : "cleared", where, o_->domain,
                     writer->matched())
      << std::flush;
  return kExitOk;
}

}  // namespace csl::driver
