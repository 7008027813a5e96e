# The `medea` program: thin subcommands over the libraries. The command implementations are a
# library so that tests can run them without a process.

add_library(medea_commands STATIC
  battle_command.cpp
  collect_sqlite_command.cpp
  consensus_command.cpp
  export_command.cpp
  file_output.cpp
  genealogy_command.cpp
  genomes_command.cpp
  replay_commands.cpp
  run_command.cpp
  sweep_command.cpp
  track_command.cpp
  view_command.cpp
)
medea_target_defaults(medea_commands)
target_link_libraries(medea_commands
  PUBLIC medea_runs medea_sweep medea_view medea_engine medea_scenario medea_replay medea_replayer
         medea_genealogy medea_export medea_analysis medea_log fmt::fmt)

# The flags: one registration function per subcommand (cli/commands.h, main.cpp tells how to
# add one). CLI11 is slow to compile: only these three files include it.
add_executable(medea main.cpp commands_log.cpp commands_sweep.cpp)
medea_target_defaults(medea)
target_link_libraries(medea PRIVATE medea_commands CLI11::CLI11)
