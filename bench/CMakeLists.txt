# Benchmarks: executables that print their figures; not part of ctest.
# Run them with bench/run (builds in Release and prints each figure with its command).
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cc)
# Server benchmarks (server_*_bench.cc) need the service; see the end.
list(FILTER bench_sources EXCLUDE REGEX "/server_[^/]*_bench\\.cc$")
# Worker end-to-end benchmarks (worker_*_bench.cc) need the service too.
list(FILTER bench_sources EXCLUDE REGEX "/worker_[^/]*_bench\\.cc$")
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE seaprop_engine)
  target_compile_definitions(${name} PRIVATE
    SEAPROP_DATA_DIR="${SEAPROP_DATA_DIR}" SEAPROP_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endforeach()

if(SEAPROP_BUILD_SERVICE)
  file(GLOB server_bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/server_*_bench.cc)
  foreach(src ${server_bench_sources})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE seaprop_server_lib)
  endforeach()
  # They drive real server/worker processes through the integration harness.
  file(GLOB worker_bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/worker_*_bench.cc)
  foreach(src ${worker_bench_sources})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    # seaprop_server_lib: the in-process storage reference of the ingest figure.
    target_link_libraries(${name} PRIVATE seaprop_service_harness seaprop_server_lib)
  endforeach()
endif()
