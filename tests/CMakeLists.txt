include(GoogleTest)

# One executable per *_test.cc so that a module's tests build and fail on
# their own. LABEL is unit, validation or integration (ctest -L).
function(seaprop_add_tests dir label)
  file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cc)
  foreach(src ${test_sources})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main GTest::gmock)
    target_compile_definitions(${name} PRIVATE
      SEAPROP_DATA_DIR="${SEAPROP_DATA_DIR}"
      SEAPROP_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
      SEAPROP_BINARY_DIR="${CMAKE_BINARY_DIR}")
    if(name IN_LIST SEAPROP_ONE_PROCESS_TESTS)
      add_test(NAME ${name} COMMAND ${name})
      set_tests_properties(${name} PROPERTIES LABELS ${label} TIMEOUT 600)
    else()
      gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 30
        PROPERTIES LABELS ${label} TIMEOUT 600)
    endif()
  endforeach()
endfunction()

# Test binaries that ctest runs as one process, not one per test: their
# fixture does the expensive part once per process (validation_report_test
# generates the whole report in SetUpTestSuite; one process per test made it
# four times, ~50 s each).
set(SEAPROP_ONE_PROCESS_TESTS validation_report_test)

# The folders mirror the source tree: tests/engine/<module>/ tests engine/<module>/.
foreach(module analysis case common hull io propeller resistance seakeeping simulation waves)
  seaprop_add_tests(engine/${module} unit seaprop_engine)
endforeach()
seaprop_add_tests(engine/openfoam unit seaprop_engine seaprop_openfoam)
seaprop_add_tests(engine/report unit seaprop_engine seaprop_report)
seaprop_add_tests(validation validation seaprop_engine)
# The report test writes the report's files as `seaprop report` does.
target_link_libraries(validation_report_test PRIVATE seaprop_cli)
# Tests of the CLI's helpers, and tests that run build/cli/seaprop
# (tests/support/cli_process.h): those need it current, a stale binary could
# pass them.
seaprop_add_tests(cli unit seaprop_cli)
add_dependencies(run_command_test seaprop)
add_dependencies(hydrostatics_command_test seaprop)
add_dependencies(completion_command_test seaprop)
add_dependencies(command_help_test seaprop)
if(SEAPROP_BUILD_SERVICE)
  foreach(folder auth fanout metrics queue series service storage)
    seaprop_add_tests(server/${folder} unit seaprop_server_lib)
  endforeach()
  seaprop_add_tests(server/http unit seaprop_http)
  # The worker's JobRunner against the in-process services.
  target_link_libraries(services_test PRIVATE seaprop_worker_lib)
  seaprop_add_tests(worker unit seaprop_worker_lib)
  seaprop_add_tests(client unit seaprop_client)
endif()
if(SEAPROP_BUILD_SERVICE AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/integration/CMakeLists.txt)
  add_subdirectory(integration)
endif()

# The repository stands on its own: no path outside the checkout, every cited
# document and docs/engine.md section exists (tests/repo/self_contained_test.sh).
add_test(NAME repo_self_contained COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/repo/self_contained_test.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(repo_self_contained PROPERTIES LABELS unit TIMEOUT 60)

# Files <= 500 lines, functions <= 80 lines, with listed exceptions
# (tests/repo/size_limits_test.sh; needs universal-ctags, skipped without it).
add_test(NAME repo_size_limits COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/repo/size_limits_test.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(repo_size_limits PROPERTIES LABELS unit TIMEOUT 60 SKIP_RETURN_CODE 77)
# The engine's layering check refuses an undeclared module's include
# (tests/repo/layering_check_test.sh).
add_test(NAME repo_layering_check COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/repo/layering_check_test.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(repo_layering_check PROPERTIES LABELS unit TIMEOUT 60)

# The OpenFOAM plugin's tests (openfoam/CMakeLists.txt): the plugin's curves
# against the engine's (label unit), the disk on a moving mesh and twin disks
# (label openfoam; skipped where OpenFOAM or the plugin is absent).
if(COMMAND seaprop_openfoam_add_tests)
  seaprop_openfoam_add_tests()
endif()

# The openfoam backend as a user runs it (`seaprop run --backend openfoam`,
# tests/openfoam/): the open-water verification (~5 min on 2 cores), the 2-D
# wave tank (~4 min), the disk below waves (~10 min) and the errors of bad
# input and failing runs. Label openfoam; skipped (77) where
# OpenFOAM or the plugin is absent, except the checks that need neither.
set(SEAPROP_OPENFOAM_PLUGIN_FILE "${SEAPROP_OPENFOAM_BINARY_DIR}/lib/libseapropActuatorDiskPropeller.so")
add_test(NAME openfoam_open_water_backend
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/openfoam/open_water_backend_test.sh $<TARGET_FILE:seaprop>
          ${SEAPROP_OPENFOAM_PLUGIN_FILE} ${CMAKE_BINARY_DIR}/openfoam_backend_runs/open_water --ranks 2)
add_test(NAME openfoam_wave_tank_backend
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/openfoam/wave_tank_backend_test.sh $<TARGET_FILE:seaprop>
          ${SEAPROP_OPENFOAM_PLUGIN_FILE} ${CMAKE_BINARY_DIR}/openfoam_backend_runs/wave_tank --ranks 2)
add_test(NAME openfoam_below_waves_backend
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/openfoam/below_waves_backend_test.sh $<TARGET_FILE:seaprop>
          ${SEAPROP_OPENFOAM_PLUGIN_FILE} ${CMAKE_BINARY_DIR}/openfoam_backend_runs/below_waves --ranks 2)
add_test(NAME openfoam_plugin_symbols
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/openfoam/plugin_symbols_test.sh ${SEAPROP_OPENFOAM_PLUGIN_FILE})
add_test(NAME openfoam_backend_errors
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/openfoam/backend_errors_test.sh $<TARGET_FILE:seaprop>
          ${SEAPROP_OPENFOAM_PLUGIN_FILE} ${CMAKE_BINARY_DIR}/openfoam_backend_runs/errors)
# The openfoam backend through the service: server, worker and CLI as
# processes (~2 min; tests/openfoam/service_backend_test.sh).
if(SEAPROP_BUILD_SERVICE)
  add_test(NAME openfoam_service_backend
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/openfoam/service_backend_test.sh ${CMAKE_BINARY_DIR}
            ${SEAPROP_OPENFOAM_PLUGIN_FILE} ${CMAKE_BINARY_DIR}/openfoam_backend_runs/service)
  set_tests_properties(openfoam_service_backend PROPERTIES
    LABELS openfoam SKIP_RETURN_CODE 77 TIMEOUT 900 RUN_SERIAL ON)
endif()
set_tests_properties(openfoam_open_water_backend openfoam_wave_tank_backend openfoam_below_waves_backend
                     openfoam_plugin_symbols openfoam_backend_errors PROPERTIES
  LABELS openfoam SKIP_RETURN_CODE 77 TIMEOUT 1500 RUN_SERIAL ON)
