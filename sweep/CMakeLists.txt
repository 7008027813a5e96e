# Sweeps (docs/sweeps.md): sweep files, the run layout of a sweep's directory, the local and
# SLURM runners (each run a `medea run` process), status, collect and plot.
add_library(medea_sweep STATIC
  child_process.cpp
  collect_sqlite.cpp
  csv_table.cpp
  sweep_collect.cpp
  plot_final_positions.cpp
  plot_kinds.cpp
  plot_palette.cpp
  plot_script.cpp
  plot_selection.cpp
  plot_stats.cpp
  plot_track.cpp
  sweep_file.cpp
  sweep_layout.cpp
  sweep_plot.cpp
  sweep_runner.cpp
  sweep_slurm.cpp
  sweep_status.cpp
  summary_consensus.cpp
  sweep_columns.cpp
)
medea_target_defaults(medea_sweep)
target_link_libraries(medea_sweep
  PUBLIC medea_runs medea_export medea_genealogy medea_analysis medea_replay medea_log medea_engine tomlplusplus::tomlplusplus fmt::fmt)
