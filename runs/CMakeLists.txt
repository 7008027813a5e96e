# Runs: reading scenario files, and running one scenario into a directory (runs/run_directory.h),
# for `medea run` and so for every run of a sweep. Over the engine, the log and the indicators.
add_library(medea_runs STATIC
  branch_run.cpp
  resume_run.cpp
  run_directory.cpp
  run_session.cpp
  run_to_directory.cpp
  scenario_files.cpp
)
medea_target_defaults(medea_runs)
target_link_libraries(medea_runs
  PUBLIC medea_engine medea_scenario medea_replay medea_log fmt::fmt)
