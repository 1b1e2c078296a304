#pragma once
// The operator page (docs/PAGE.md): its HTML, CSS, JavaScript modules and the vendored
// libraries (d3, @viz-js/viz from server/page/node_modules), embedded into the binary at
// build time (server/embed_page.cmake), so nothing is served from the file system.
#include <span>
#include <string_view>

namespace csl::server {

struct PageAsset {
  std::string_view path;          // "/", "/page/js/map.js", ...
  std::string_view content_type;  // with charset for text
  std::string_view body;
};

// Every embedded file (generated).
std::span<const PageAsset> page_assets();
// The asset served at exactly `path`; null when none (a 404).
const PageAsset* find_page_asset(std::string_view path);

}  // namespace csl::server
