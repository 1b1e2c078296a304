#include "driver/cslrun/test_ccs_plugin.h"

#include <CLI/CLI.hpp>


#include "frontend/load.h"
#include "runtime/engine/test_ccs.h"
#include "support/diagnostic_printer.h"

namespace csl::driver {
namespace {

class TestCcsPlugin final : public CcsPlugin {
 public:
  void add_options(CLI::App& app) override {
    app.add_option("--test-ccs", script_,
                   "A scripted CCS: lines 'at T assign TASK AGENT', 'at T done TASK', "
                   "'at T todo TASK', 'rule assign AGENT after D', 'rule done after E'");
  }
  [[nodiscard]] bool selected() const override { return !script_.empty(); }
  [[nodiscard]] std::string name() const override { return "--test-ccs"; }

  std::unique_ptr<runtime::CcsPort> make(const CcsContext& context,
                                         std::string& error) override {
    SourceManager sources;
    Diagnostics diags;
    auto id = frontend::read_source(sources, script_, diags);
    std::optional<runtime::TestCcsScript> script;
    if (id) script = runtime::parse_test_ccs_script(sources, *id, diags);
    if (!script) {
      error = diagnostics_text(sources, diags) + "cslrun: --test-ccs: the script is not valid";
      return nullptr;
    }
    return std::make_unique<runtime::TestCcs>(std::move(*script), context.period);
  }

 private:
  std::string script_;
};

}  // namespace

std::unique_ptr<CcsPlugin> make_test_ccs_plugin() { return std::make_unique<TestCcsPlugin>(); }

}  // namespace csl::driver
