# The web monitor (server/http/, docs/web-monitor.md): cpp-httplib from
# Debian's libcpp-httplib-dev (0.11.4 in bookworm: a header and a shared
# library built with OpenSSL), the pages' CSS and scripts embedded.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CPP_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

file(GLOB web_asset_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/assets/*)
set(embedded_web_assets ${CMAKE_CURRENT_BINARY_DIR}/embedded_web_assets.cc)
add_custom_command(
  OUTPUT ${embedded_web_assets}
  COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/assets -DOUT=${embedded_web_assets}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_web_assets.cmake
  DEPENDS ${web_asset_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_web_assets.cmake
  COMMENT "embed server/http/assets/")

add_library(seaprop_http STATIC
  chart_feed.cc
  web_api.cc
  web_common.cc
  web_monitor.cc
  web_pages.cc
  web_sessions.cc
  web_stream.cc
  ${embedded_web_assets})
target_link_libraries(seaprop_http PUBLIC seaprop_server_lib PkgConfig::CPP_HTTPLIB)
