#pragma once
// The server tests' engine: on a temporary folder, with a SnapshotStore as its observer
// and the store's author lookup as its patch_author.
#include <memory>
#include <string>
#include <string_view>

#include <gtest/gtest.h>

#include "runtime/engine/atomic_file.h"
#include "runtime/engine/ccs_port.h"
#include "runtime/engine/engine.h"
#include "server/snapshot_store.h"
#include "tests/runtime_engine/engine_fixture.h"

namespace csl::server::testing {

using runtime::testing::TempDir;

// An engine on a temporary folder with the store as its observer.
struct ObservedEngine {
  TempDir tmp;
  SnapshotStore store{StoreLimits{4, 10, 0.5}};
  runtime::NullCcs port;
  runtime::PosixFileWriter writer{runtime::SyncMode::None};
  std::unique_ptr<runtime::Engine> engine;
  ObservedEngine() {
    runtime::testing::EngineSetup setup{tmp / "rpl", tmp / "out"};
    runtime::EngineConfig config = setup.config();
    config.observer = &store;
    config.patch_author = [this](std::int64_t n, std::string_view text) {
      return store.author_of(n, text);
    };
    auto opened = runtime::Engine::open(config, port, writer);
    EXPECT_TRUE(opened.engine) << opened.error;
    engine = std::move(opened.engine);
  }
  void cycle() {
    std::string error;
    ASSERT_TRUE(engine->run_cycle(error)) << error;
  }
};

}  // namespace csl::server::testing
