#pragma once
// --test-ccs SCRIPT: the scripted CCS of runtime/engine/test_ccs.h.
#include <memory>

#include "tools/cslrun/ccs_plugin.h"

namespace csl::tools {

std::unique_ptr<CcsPlugin> make_test_ccs_plugin();

}  // namespace csl::tools
