# The `seaprop` command. Each sub-command lives in its own *_command.cc and
# registers itself with the CommandRegistry (cli/command_registry.h).
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(seaprop ${cli_sources})
target_link_libraries(seaprop PRIVATE seaprop_engine CLI11::CLI11)
if(TARGET seaprop_client)
  target_link_libraries(seaprop PRIVATE seaprop_client)
  target_compile_definitions(seaprop PRIVATE SEAPROP_WITH_CLIENT=1)
endif()
