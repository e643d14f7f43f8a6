# cmake -DMODULE=name -DMODULE_DIR=dir -DALLOWED="a;b" -DSTAMP=file -P check_module_includes.cmake
#
# Fails when a file of engine/MODULE includes a header of an engine module
# that MODULE does not declare in engine/CMakeLists.txt (seaprop_engine_module
# DEPENDS). Writes STAMP when every include is allowed.
cmake_minimum_required(VERSION 3.25)
file(GLOB files ${MODULE_DIR}/*.h ${MODULE_DIR}/*.cc)
set(violations "")
foreach(file ${files})
  file(STRINGS ${file} includes REGEX "^[ \t]*#[ \t]*include[ \t]+\"engine/[a-z_]+/")
  foreach(line ${includes})
    string(REGEX REPLACE "^[^\"]*\"engine/([a-z_]+)/([^\"]*)\".*$" "\\1" included_module "${line}")
    string(REGEX REPLACE "^[^\"]*\"(engine/[^\"]*)\".*$" "\\1" included_path "${line}")
    if(NOT included_module STREQUAL MODULE AND NOT included_module IN_LIST ALLOWED)
      file(RELATIVE_PATH shown ${MODULE_DIR}/../.. ${file})
      string(APPEND violations "\n  ${shown} includes ${included_path}")
    endif()
  endforeach()
endforeach()
if(violations)
  string(REPLACE ";" ", " allowed_text "${ALLOWED}")
  if(allowed_text STREQUAL "")
    set(allowed_text "none")
  endif()
  message(FATAL_ERROR "engine/${MODULE} may include only its own headers and those of the modules it depends on "
                      "(engine/CMakeLists.txt: ${allowed_text}):${violations}\n"
                      "Either remove the include, or declare the dependency, if that does not make a cycle.")
endif()
file(WRITE ${STAMP} "")
