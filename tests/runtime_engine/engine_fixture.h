#pragma once
// Helpers for the engine tests: a temporary directory, files written the way the RPL
// folder protocol asks (N.xml.tmp, then rename), RPL programs built from snippets, and
// an engine set up on those folders.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "runtime/engine/engine.h"
#include "runtime/engine/test_ccs.h"
#include "tests/common/temp_dir.h"

namespace csl::runtime::testing {

// The engine tests' temporary folder (tests/common/temp_dir.h).
using TempDir = csl::test::TempDir;

void write_file(const std::string& path, const std::string& text);
// Writes DIR/N.xml by the folder protocol: DIR/N.xml.tmp, then rename.
void publish_rpl(const std::string& dir, int number, const std::string& text);
std::string read_file(const std::string& path);
bool exists(const std::string& path);

// <RPL> around the given command elements.
std::string rpl(const std::vector<std::string>& commands);
// An ADD_ACTION of a visit-point mission `mid`.
std::string add_visit(const std::string& mid, double lat = 35.7, double lon = -120.7);
std::string add_token(const std::string& mid, const std::string& task);
std::string add_transition(const std::string& id);
// IARC mission -> transition with CONDITION onStatus (or timer when status is empty).
std::string add_iarc(const std::string& id, const std::string& mission,
                     const std::string& transition, const std::string& status,
                     double timer = 0);
std::string add_oarc(const std::string& id, const std::string& transition,
                     const std::string& mission);
std::string delete_element(const std::string& id, const std::string& kind = "");

// A TestCcs from script text.
std::unique_ptr<TestCcs> make_test_ccs(const std::string& script, double period = 0.25);

// An engine on tmp/rpl and tmp/out with a given port.
struct EngineSetup {
  std::string rpl_dir;
  std::string out_dir;
  bool sync = false;  // fsync costs ~5 ms a call here; kill -9 safety does not need it
  EngineConfig config() const;
};

// Status of the task with id `task` ("" if absent).
std::string task_status(const CslState& state, const std::string& task);

// Runs `sql` on the journal in `out_dir` and returns the rows, columns joined by '|'.
std::vector<std::string> journal_rows(const std::string& out_dir, const std::string& sql);

}  // namespace csl::runtime::testing

namespace csl::runtime::testing {

// A busy scenario of `count` RPL files: file i adds mission Mi with a token and a
// transition that, each time a task of Mi is done, takes its token and creates a new
// task in Mi; every 5th file is malformed (rejected) and every 7th also deletes mission
// M(i-3). With the rules of kBusyCcsScript tasks keep being assigned, done and replaced.
std::vector<std::string> busy_scenario(int count);
inline constexpr const char* kBusyCcsScript =
    "rule assign uav1 after 0.5\nrule done after 0.75\nat 3 todo t2\n";

}  // namespace csl::runtime::testing
