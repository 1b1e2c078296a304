#pragma once
// cslfleet signal NAME [--clear] [--lat LAT --lon LON] [--source S] [--domain N]
//                 [--dds-config FILE] [--wait S]
// Publishes one change of an external signal on rt/csl/signal (docs/DDS.md, "Signals"),
// as a vehicle's detector would: waits until a reader (an engine under cslrun --dds) has
// matched, writes the sample, waits until every reader has acknowledged it, and exits 0.
// Exit 1 when no reader matched or acknowledged within --wait seconds (nothing was
// delivered, or not surely), 2 for a bad command line or a signal the engine would refuse.
#include <iosfwd>
#include <memory>

namespace CLI {
class App;
}

namespace csl::driver {

class SignalCommand {
 public:
  SignalCommand();
  ~SignalCommand();
  SignalCommand(const SignalCommand&) = delete;
  SignalCommand& operator=(const SignalCommand&) = delete;
  // Adds the `signal` subcommand to `app`.
  void add_to(CLI::App& app);
  // Whether the subcommand was given.
  [[nodiscard]] bool chosen() const;
  int run(std::ostream& out, std::ostream& err);

 private:
  struct Options;
  std::unique_ptr<Options> o_;
  CLI::App* command_ = nullptr;
};

}  // namespace csl::driver
