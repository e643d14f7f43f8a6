// The web monitor's own files (server/http/assets/: CSS and the pages'
// scripts), embedded in the binary at build time by embed_web_assets.cmake,
// so that the server and its package need nothing else at run time but
// Chart.js (http.chartjs).
#pragma once

#include <string>
#include <string_view>

namespace seaprop::server {

struct WebAsset {
  std::string_view name;  // "run.js"
  std::string_view content;
  const char* content_type;  // by extension
};

// The asset named `name` (a file of server/http/assets/), or null.
const WebAsset* find_web_asset(const std::string& name);

}  // namespace seaprop::server
