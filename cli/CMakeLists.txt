# The `seaprop` command. Each sub-command lives in its own <name>_command.cc
# and registers itself with the CommandRegistry (cli/command_registry.h) at
# static-initialisation time. seaprop_cli is an OBJECT library so that every
# command's object is linked (a static library would let the linker drop the
# unreferenced registrations); tests link it for its helpers.
add_library(seaprop_cli OBJECT
  analyze_command.cc
  bash_completion.cc
  cancel_command.cc
  logs_command.cc
  metric_table_view.cc
  case_command.cc
  case_input.cc
  command_help.cc
  command_registry.cc
  completion_command.cc
  compare_command.cc
  hydrostatics_command.cc
  plot_command.cc
  plot_svg.cc
  rao_command.cc
  remote_common.cc
  report_command.cc
  report_files.cc
  run_command.cc
  run_openfoam.cc
  run_request_options.cc
  run_tables.cc
  runs_command.cc
  series_command.cc
  series_request.cc
  show_command.cc
  study_command.cc
  submit_command.cc
  summary_table.cc
  text_grid.cc
  value_format.cc
  watch_command.cc
  watch_follow.cc
  watch_view.cc)
target_link_libraries(seaprop_cli PUBLIC seaprop_engine seaprop_openfoam seaprop_report CLI11::CLI11)
if(TARGET seaprop_client)
  target_link_libraries(seaprop_cli PUBLIC seaprop_client)
  target_compile_definitions(seaprop_cli PUBLIC SEAPROP_WITH_CLIENT=1)
endif()

add_executable(seaprop main.cc)
target_link_libraries(seaprop PRIVATE seaprop_cli)

# The bash completion script, printed by the built binary from its registered
# commands (cli/bash_completion.h); the Debian package installs it
# (cmake/packaging.cmake).
set(SEAPROP_BASH_COMPLETION ${CMAKE_CURRENT_BINARY_DIR}/seaprop.bash CACHE INTERNAL "the generated bash completion")
add_custom_command(OUTPUT ${SEAPROP_BASH_COMPLETION}
  COMMAND sh -c "\"$1\" completion bash > \"$2.tmp\" && mv \"$2.tmp\" \"$2\"" sh $<TARGET_FILE:seaprop> ${SEAPROP_BASH_COMPLETION}
  DEPENDS seaprop
  COMMENT "seaprop completion bash > cli/seaprop.bash"
  VERBATIM)
add_custom_target(seaprop_bash_completion ALL DEPENDS ${SEAPROP_BASH_COMPLETION})
