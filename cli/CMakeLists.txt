# The `medea` program: thin subcommands over the libraries. The command implementations are a
# library so that tests can run them without a process.

add_library(medea_commands STATIC
  battle_command.cpp
  genealogy_command.cpp
  replay_commands.cpp
  run_command.cpp
  sweep_command.cpp
)
medea_target_defaults(medea_commands)
target_link_libraries(medea_commands
  PUBLIC medea_runs medea_sweep medea_engine medea_scenario medea_replay medea_replayer medea_genealogy
         medea_log fmt::fmt)

# CLI11 is slow to compile: it is included by main.cpp only.
add_executable(medea main.cpp)
medea_target_defaults(medea)
target_link_libraries(medea PRIVATE medea_commands CLI11::CLI11)
