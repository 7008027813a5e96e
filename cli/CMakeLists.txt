# The `medea` program: thin subcommands over the libraries. The command implementations are a
# library so that tests can run them without a process.

add_library(medea_commands STATIC
  battle_command.cpp
  genealogy_command.cpp
  replay_commands.cpp
  run_command.cpp
  scenario_files.cpp
  view_command.cpp
)
medea_target_defaults(medea_commands)
target_link_libraries(medea_commands PUBLIC medea_view medea_engine medea_scenario medea_replay medea_replayer medea_genealogy medea_log fmt::fmt)

# Sweeps: sweep files, local and SLURM runners, collect and plot (docs/sweeps.md).
add_library(medea_sweep STATIC
  child_process.cpp
  sweep_collect.cpp
  sweep_command.cpp
  sweep_file.cpp
  sweep_layout.cpp
  sweep_plot.cpp
  sweep_runner.cpp
  sweep_slurm.cpp
  sweep_status.cpp
)
medea_target_defaults(medea_sweep)
target_link_libraries(medea_sweep PUBLIC medea_commands medea_genealogy medea_replay medea_log tomlplusplus::tomlplusplus fmt::fmt)

# CLI11 is slow to compile: it is included by main.cpp only.
add_executable(medea main.cpp)
medea_target_defaults(medea)
target_link_libraries(medea PRIVATE medea_commands medea_sweep CLI11::CLI11)
