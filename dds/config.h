#pragma once
// The CycloneDDS configuration the CSL programs use (docs/DDS.md).
#include <optional>
#include <string>

namespace csl::dds {

// dds/cyclonedds-localhost.xml, embedded at build time: one machine, loopback only.
const std::string& localhost_config();

// The configuration for a program: the text of `file` if given; else "" (CycloneDDS reads
// CYCLONEDDS_URI) when that variable is set; else localhost_config(). Null with `error`
// when the file cannot be read.
std::optional<std::string> choose_config(const std::optional<std::string>& file,
                                         std::string& error);

// The bounds of --domain: CycloneDDS maps domain ids 0..232 to UDP ports.
inline constexpr int kMaxDomainId = 232;

}  // namespace csl::dds
