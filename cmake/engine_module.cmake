# seaprop_engine_module(NAME SOURCES a.cc ... [DEPENDS module ...]
#                       [LINKS target ...] [PRIVATE_LINKS target ...])
#
# Defines the static library seaprop_<NAME> from engine/<NAME>/ and its
# layering rule: files in engine/<NAME>/ may include headers of engine/<NAME>/
# and of the DEPENDS modules only (direct dependencies, not transitive ones).
# The rule is checked by cmake/check_module_includes.cmake before the module
# compiles, and the modules' check targets depend on each other as the
# modules do, so a dependency cycle is a configure error (CMake allows cycles
# between static libraries, but not between other targets).
function(seaprop_engine_module name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;DEPENDS;LINKS;PRIVATE_LINKS")
  set(dir ${CMAKE_CURRENT_SOURCE_DIR}/${name})
  list(TRANSFORM arg_SOURCES PREPEND ${dir}/)
  set(target seaprop_${name})
  add_library(${target} STATIC ${arg_SOURCES})
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  set(dep_targets ${arg_DEPENDS})
  list(TRANSFORM dep_targets PREPEND seaprop_)
  target_link_libraries(${target} PUBLIC ${dep_targets} ${arg_LINKS} PRIVATE ${arg_PRIVATE_LINKS})

  set(stamp ${CMAKE_CURRENT_BINARY_DIR}/layering/${name}.checked)
  file(GLOB module_files CONFIGURE_DEPENDS ${dir}/*.h ${dir}/*.cc)
  add_custom_command(
    OUTPUT ${stamp}
    COMMAND ${CMAKE_COMMAND} -DMODULE=${name} -DMODULE_DIR=${dir} "-DALLOWED=${arg_DEPENDS}"
            -DSTAMP=${stamp} -P ${CMAKE_SOURCE_DIR}/cmake/check_module_includes.cmake
    DEPENDS ${module_files} ${CMAKE_SOURCE_DIR}/cmake/check_module_includes.cmake
    COMMENT "engine/${name}: includes only its declared dependencies"
    VERBATIM)
  add_custom_target(${target}_layering DEPENDS ${stamp})
  foreach(dep ${arg_DEPENDS})
    add_dependencies(${target}_layering seaprop_${dep}_layering)
  endforeach()
  add_dependencies(${target} ${target}_layering)
endfunction()
