# The `seaprop` command. Each sub-command lives in its own <name>_command.cc
# and registers itself with the CommandRegistry (cli/command_registry.h) at
# static-initialisation time. seaprop_cli is an OBJECT library so that every
# command's object is linked (a static library would let the linker drop the
# unreferenced registrations); tests link it for its helpers.
add_library(seaprop_cli OBJECT
  analyze_command.cc
  cancel_command.cc
  logs_command.cc
  case_command.cc
  case_input.cc
  command_registry.cc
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
