# Integration tests: real seaprop-server, seaprop-worker and seaprop CLI
# processes on loopback with a temporary SQLite file (label "integration").
# Each *_test.cc is its own executable; they share service_harness.cc.
find_package(nlohmann_json REQUIRED)
find_package(OpenSSL REQUIRED)
add_library(seaprop_service_harness STATIC service_harness.cc soak.cc headless_browser.cc)
target_link_libraries(seaprop_service_harness PUBLIC seaprop_client nlohmann_json::nlohmann_json OpenSSL::Crypto)
target_compile_definitions(seaprop_service_harness PUBLIC
  SEAPROP_DATA_DIR="${SEAPROP_DATA_DIR}"
  SEAPROP_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  SEAPROP_BINARY_DIR="${CMAKE_BINARY_DIR}")

file(GLOB integration_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
foreach(src ${integration_tests})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE seaprop_service_harness GTest::gtest_main GTest::gmock)
  # The binaries under test must be current when the test runs.
  add_dependencies(${name} seaprop seaprop-server seaprop-worker)
  # browser_*_test: the web monitor in headless chromium (label browser;
  # each skips, saying why, where chromium is absent).
  set(label integration)
  if(name MATCHES "^browser_")
    set(label browser)
  endif()
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 30
    PROPERTIES LABELS ${label} TIMEOUT 300)
endforeach()
# tls_test reads the web monitor over HTTPS with cpp-httplib's client.
target_link_libraries(tls_test PRIVATE seaprop_http)
