#include "server/page_assets.h"

namespace csl::server {

const PageAsset* find_page_asset(std::string_view path) {
  for (const PageAsset& asset : page_assets()) {
    if (asset.path == path) return &asset;
  }
  return nullptr;
}

}  // namespace csl::server
