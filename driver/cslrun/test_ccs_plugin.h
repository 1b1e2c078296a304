#pragma once
// --test-ccs SCRIPT: the scripted CCS of runtime/engine/test_ccs.h.
#include <memory>

#include "driver/cslrun/ccs_plugin.h"

namespace csl::driver {

std::unique_ptr<CcsPlugin> make_test_ccs_plugin();

}  // namespace csl::driver
