# seaprop-server: gRPC services over SQLite storage, the queue and fan-out.
find_package(gRPC CONFIG REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json REQUIRED)

# Migrations are embedded in the binary (no source tree needed at run time).
file(GLOB migration_files CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/migrations/*.sql)
set(embedded_migrations ${CMAKE_CURRENT_BINARY_DIR}/embedded_migrations.cc)
add_custom_command(
  OUTPUT ${embedded_migrations}
  COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_SOURCE_DIR}/migrations -DOUT=${embedded_migrations}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/storage/embed_migrations.cmake
  DEPENDS ${migration_files} ${CMAKE_CURRENT_SOURCE_DIR}/storage/embed_migrations.cmake
  COMMENT "embed migrations/*.sql")

file(GLOB_RECURSE server_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(REMOVE_ITEM server_sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cc)
add_library(seaprop_server_lib STATIC ${server_sources} ${embedded_migrations})
target_link_libraries(seaprop_server_lib PUBLIC
  seaprop_engine seaprop_api_proto SQLite::SQLite3 OpenSSL::Crypto spdlog::spdlog
  nlohmann_json::nlohmann_json gRPC::grpc++ gRPC::grpc++_reflection yaml-cpp CLI11::CLI11)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/main.cc)
  add_executable(seaprop-server main.cc)
  target_link_libraries(seaprop-server PRIVATE seaprop_server_lib)
endif()
