# The propulsion engine: plain C++20 + Eigen + protobuf (for CaseSpec only).
# No gRPC, no SQLite here (ARCHITECTURE.md: layers point one way).
file(GLOB_RECURSE engine_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(seaprop_engine STATIC ${engine_sources})
target_link_libraries(seaprop_engine
  PUBLIC seaprop_case_proto Eigen3::Eigen protobuf::libprotobuf
  PRIVATE yaml-cpp ZLIB::ZLIB)
target_compile_definitions(seaprop_engine PUBLIC SEAPROP_VERSION="${PROJECT_VERSION}")
set_target_properties(seaprop_engine PROPERTIES POSITION_INDEPENDENT_CODE ON)
