#include "dds/config.h"

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "dds/localhost_config.h"  // generated from cyclonedds-localhost.xml

namespace csl::dds {

const std::string& localhost_config() {
  static const std::string text(kLocalhostConfigXml);
  return text;
}

std::optional<std::string> choose_config(const std::optional<std::string>& file,
                                         std::string& error) {
  if (file) {
    std::ifstream in(*file, std::ios::binary);
    std::ostringstream text;
    if (!in || !(text << in.rdbuf())) {
      error = "cannot read the DDS configuration " + *file;
      return std::nullopt;
    }
    return text.str();
  }
  const char* uri = std::getenv("CYCLONEDDS_URI");
  if (uri != nullptr && *uri != '\0') return std::string();
  return localhost_config();
}

}  // namespace csl::dds
