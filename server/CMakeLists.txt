# seaprop-server: gRPC services over SQLite storage, the queue and fan-out.
find_package(gRPC CONFIG REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json REQUIRED)
# The metrics endpoint (server/metrics/): Debian's prometheus-cpp-dev.
find_package(prometheus-cpp CONFIG REQUIRED)

# Migrations are embedded in the binary (no source tree needed at run time).
file(GLOB migration_files CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/migrations/*.sql)
set(embedded_migrations ${CMAKE_CURRENT_BINARY_DIR}/embedded_migrations.cc)
add_custom_command(
  OUTPUT ${embedded_migrations}
  COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_SOURCE_DIR}/migrations -DOUT=${embedded_migrations}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/storage/embed_migrations.cmake
  DEPENDS ${migration_files} ${CMAKE_CURRENT_SOURCE_DIR}/storage/embed_migrations.cmake
  COMMENT "embed migrations/*.sql")

add_library(seaprop_server_lib STATIC
  auth/random_hex.cc
  auth/token_store.cc
  config/server_config.cc
  fanout/sample_fanout.cc
  metrics/metrics_endpoint.cc
  metrics/rpc_metrics.cc
  metrics/server_metrics.cc
  metrics/state_collector.cc
  queue/job_queue.cc
  queue/lease_reaper.cc
  queue/worker_roster.cc
  series/min_max_decimator.cc
  series/series_query.cc
  service/case_service_impl.cc
  service/proto_convert.cc
  service/commit_pool.cc
  service/push_samples_reactor.cc
  service/run_service_impl.cc
  service/run_streaming.cc
  service/run_submission.cc
  service/server_state.cc
  service/study_report.cc
  service/study_verification.cc
  service/worker_service_impl.cc
  storage/allocator_tuning.cc
  storage/backup.cc
  storage/case_store.cc
  storage/database.cc
  storage/log_store.cc
  storage/migrations.cc
  storage/run_store.cc
  storage/chunk_extremes.cc
  storage/group_commit.cc
  storage/sample_store.cc
  ${embedded_migrations})
target_link_libraries(seaprop_server_lib PUBLIC
  seaprop_engine seaprop_openfoam seaprop_api_proto SQLite::SQLite3 OpenSSL::Crypto spdlog::spdlog
  nlohmann_json::nlohmann_json gRPC::grpc++ gRPC::grpc++_reflection yaml-cpp CLI11::CLI11
  prometheus-cpp::core prometheus-cpp::pull)

add_subdirectory(http)

add_executable(seaprop-server main.cc)
target_link_libraries(seaprop-server PRIVATE seaprop_server_lib seaprop_http)
