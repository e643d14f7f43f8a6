cmake_minimum_required(VERSION 3.25)
# The default build (RelWithDebInfo) keeps line tables only (-g1): backtraces,
# perf and sanitizer reports name file:line, and the build is ~30 % faster
# than with full -g (measured on a 2-core machine: 10.6 s -> 7.6 s for a
# typical engine file; the headers' debug info dominated). For full debug
# info configure with -DCMAKE_BUILD_TYPE=Debug.
# (A cache entry set before project() is kept; CMake's GNU defaults would
# append "-O2 -g -DNDEBUG" to an _INIT value, and the later -g would win.)
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g1 -DNDEBUG" CACHE STRING "Flags of the RelWithDebInfo build")
project(seaprop VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(SEAPROP_WERROR "Treat warnings as errors" ON)
# Sanitizers (scripts/sanitize.sh, docs/sanitizers.md): "address" is ASan +
# UBSan, "thread" is TSan; clang or g++. A UBSan finding aborts, so that a
# test (or libFuzzer) sees it as a crash rather than a line in a log.
set(SEAPROP_SANITIZER "" CACHE STRING "Sanitizer build: address (ASan + UBSan), thread (TSan) or empty")
set_property(CACHE SEAPROP_SANITIZER PROPERTY STRINGS "" address thread)
option(SEAPROP_BUILD_SERVICE "Build the gRPC server, worker and client" ON)
option(SEAPROP_BUILD_BENCH "Build the benchmarks in bench/ (the sanitizer builds leave them out)" ON)
option(SEAPROP_BUILD_OPENFOAM "Build the OpenFOAM plugin (openfoam/) when OpenFOAM and its headers are installed" ON)
# libFuzzer targets of the input parsers (fuzz/, docs/fuzzing.md); clang only,
# in the ASan build (scripts/sanitize.sh and scripts/fuzz.sh share build-asan).
option(SEAPROP_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang and SEAPROP_SANITIZER=address)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
if(SEAPROP_WERROR)
  add_compile_options(-Werror)
endif()
if(SEAPROP_SANITIZER STREQUAL "address")
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
elseif(SEAPROP_SANITIZER STREQUAL "thread")
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
elseif(NOT SEAPROP_SANITIZER STREQUAL "")
  message(FATAL_ERROR "SEAPROP_SANITIZER is '${SEAPROP_SANITIZER}': it must be address, thread or empty")
endif()
if(SEAPROP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang" OR NOT SEAPROP_SANITIZER STREQUAL "address")
    message(FATAL_ERROR "SEAPROP_FUZZ needs clang (CXX=clang++) and SEAPROP_SANITIZER=address: libFuzzer is part of clang's runtime")
  endif()
  # Every library carries libFuzzer's coverage hooks, the fuzzers add
  # -fsanitize=fuzzer (its main) at link time. The hooks are inert in the
  # other programs and tests of the build (the sanitizer runtime defines them).
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Protobuf REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(GTest REQUIRED)

# The hull geometry and B-series tables the tests and benchmarks read (data/,
# inside the source tree; data/README.md gives each file's source).
set(SEAPROP_DATA_DIR "${CMAKE_SOURCE_DIR}/data")

include_directories(${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})

add_subdirectory(proto)
add_subdirectory(engine)
if(SEAPROP_BUILD_SERVICE)
  add_subdirectory(server)
  if(EXISTS ${CMAKE_SOURCE_DIR}/worker/CMakeLists.txt)
    add_subdirectory(worker)
  endif()
  if(EXISTS ${CMAKE_SOURCE_DIR}/client/CMakeLists.txt)
    add_subdirectory(client)
  endif()
endif()
# After client/: the CLI links seaprop_client when it exists.
add_subdirectory(cli)
if(SEAPROP_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(SEAPROP_FUZZ)
  add_subdirectory(fuzz)
endif()

# The three programs scripts/demo.sh runs, as one target so that a parallel
# build interleaves them (`--target a b c` builds the three one after another).
if(SEAPROP_BUILD_SERVICE)
  add_custom_target(demo_programs)
  add_dependencies(demo_programs seaprop seaprop-server seaprop-worker)
  # The Debian package of the three (cpack -G DEB; docs/deployment.md).
  include(cmake/packaging.cmake)
endif()

# The thesis's actuator disk as an OpenFOAM v1912 fvOption; skipped with a
# message when OpenFOAM or its headers (deploy/install-openfoam.sh) are absent.
if(SEAPROP_BUILD_OPENFOAM)
  add_subdirectory(openfoam)
  # The openfoam backend loads the plugin this build makes when it exists
  # (engine/openfoam/openfoam_runner.cc: default_openfoam_plugin_path()).
  target_compile_definitions(seaprop_openfoam PRIVATE
    SEAPROP_BUILT_OPENFOAM_PLUGIN="${SEAPROP_OPENFOAM_BINARY_DIR}/lib/libseapropActuatorDiskPropeller.so")
endif()

enable_testing()
add_subdirectory(tests)
