# seaprop_client: the C++ client of the server (CLI, integration tests).
find_package(gRPC CONFIG REQUIRED)
add_library(seaprop_client STATIC
  client_config.cc
  grpc_channel.cc
  seaprop_client.cc)
target_link_libraries(seaprop_client PUBLIC seaprop_api_proto seaprop_engine gRPC::grpc++ PRIVATE yaml-cpp)

