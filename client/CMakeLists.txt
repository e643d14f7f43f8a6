# seaprop_client: the C++ client of the server (CLI, integration tests).
find_package(gRPC CONFIG REQUIRED)
add_library(seaprop_client STATIC
  client_config.cc
  grpc_channel.cc
  seaprop_client.cc)
target_link_libraries(seaprop_client PUBLIC seaprop_api_proto seaprop_engine gRPC::grpc++ PRIVATE yaml-cpp)

# cli/ is configured before client/, so its `if(TARGET seaprop_client)` cannot
# see this target yet: link the `seaprop` command from here.
if(TARGET seaprop)
  target_link_libraries(seaprop PRIVATE seaprop_client)
  target_compile_definitions(seaprop PRIVATE SEAPROP_WITH_CLIENT=1)
endif()
