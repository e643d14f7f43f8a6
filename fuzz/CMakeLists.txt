# libFuzzer targets, one per input parser (docs/fuzzing.md). Configured only
# with SEAPROP_FUZZ=ON and clang; scripts/fuzz.sh builds them in build-fuzz
# and runs each on a copy of its corpus (fuzz/corpus/<target>/).
#
# seaprop_fuzzer(NAME LINKS target ...) makes NAME_fuzzer from
# NAME_fuzzer.cc (plus EXTRA sources), linked with libFuzzer's main.
set(SEAPROP_FUZZERS)
function(seaprop_fuzzer name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "LINKS;EXTRA")
  set(target ${name}_fuzzer)
  add_executable(${target} ${name}_fuzzer.cc ${arg_EXTRA})
  target_link_libraries(${target} PRIVATE ${arg_LINKS})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  # The seeds and examples a fuzzer reads at start-up (never the corpus,
  # which libFuzzer itself reads).
  target_compile_definitions(${target} PRIVATE SEAPROP_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  set(SEAPROP_FUZZERS ${SEAPROP_FUZZERS} ${target} PARENT_SCOPE)
endfunction()

seaprop_fuzzer(case_loader LINKS seaprop_case)
seaprop_fuzzer(case_overrides LINKS seaprop_case)
seaprop_fuzzer(stl_reader LINKS seaprop_hull ZLIB::ZLIB)
seaprop_fuzzer(offsets_table LINKS seaprop_hull)
seaprop_fuzzer(series_csv LINKS seaprop_io)
if(SEAPROP_BUILD_SERVICE)
  foreach(service case run worker)
    seaprop_fuzzer(${service}_service LINKS seaprop_server_lib EXTRA service_fuzz_fixture.cc)
  endforeach()
endif()

# `cmake --build build-fuzz --target fuzzers` builds them all and nothing else.
add_custom_target(fuzzers DEPENDS ${SEAPROP_FUZZERS})
