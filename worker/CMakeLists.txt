# seaprop-worker: leases runs, drives an engine backend, streams samples.
add_library(seaprop_worker_lib STATIC
  backend_registration.cc
  builtin_backend.cc
  case_artifacts.cc
  engine_backend.cc
  engine_pump.cc
  job_runner.cc
  openfoam_backend.cc
  openfoam_backend_checkpoint.cc
  sample_uploader.cc
  synthetic_backend.cc
  worker.cc
  worker_config.cc)
find_package(spdlog REQUIRED)
find_package(OpenSSL REQUIRED)
target_link_libraries(seaprop_worker_lib PUBLIC seaprop_client seaprop_api_proto seaprop_engine seaprop_openfoam spdlog::spdlog
  PRIVATE yaml-cpp OpenSSL::Crypto)

add_executable(seaprop-worker main.cc)
target_link_libraries(seaprop-worker PRIVATE seaprop_worker_lib CLI11::CLI11)
