#pragma once
// A signal file in XML (docs/ENGINE.md, "Signals"): the signals folder's NAME.xml,
//   <SIGNAL value="true" lat="35.7" lon="-120.7"/>
// value is true or false (required); lat and lon (degrees) come together or not at all.
// Read with the same safe libxml2 step as CSL documents (no network, no entities).
#include <optional>

#include "support/diagnostics.h"
#include "support/source.h"

namespace csl::frontend {

struct SignalDocument {
  bool value = false;
  std::optional<double> lat;
  std::optional<double> lon;
};

// nullopt when any error was reported. Ranges are the engine's check, not the reader's.
std::optional<SignalDocument> read_signal_xml(const SourceManager& sources, SourceId file,
                                              Diagnostics& diagnostics);

}  // namespace csl::frontend
