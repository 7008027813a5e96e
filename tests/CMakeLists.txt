# One test program per layer, so that each links only what it tests and builds on its own.
include(Catch)

function(medea_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  medea_target_defaults(${name})
  target_compile_definitions(${name} PRIVATE MEDEA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(${name} PRIVATE ${T_LIBS} Catch2::Catch2WithMain)
  # The tests' own code gains nothing from link-time optimisation, and GCC 12 reports false
  # string-overflow warnings on Catch2 message building when it is inlined at link time.
  set_property(TARGET ${name} PROPERTY INTERPROCEDURAL_OPTIMIZATION OFF)
  # Nor from -O3: at -O1 they compile in half the time, and the libraries they test keep the
  # build's level (results never depend on it: README.md, "Determinism contract").
  target_compile_options(${name} PRIVATE $<$<CONFIG:Release,RelWithDebInfo,MinSizeRel>:-O1>)
  catch_discover_tests(${name})
endfunction()

medea_test(numeric_tests
  SOURCES numeric_math_test.cpp numeric_random_test.cpp
  LIBS medea_numeric)

medea_test(geometry_tests
  SOURCES geometry_ray_cast_test.cpp
  LIBS medea_geometry)

medea_test(scenario_tests
  SOURCES scenario_parse_test.cpp scenario_keys_doc_test.cpp
  LIBS medea_scenario)

medea_test(engine_tests
  SOURCES
    event_queue_test.cpp
    coverage_map_test.cpp
    cell_set_test.cpp
    genome_list_test.cpp
    broadcast_filter_test.cpp
    genome_sharing_test.cpp
    robot_stream_test.cpp
    controller_test.cpp
    motion_property_test.cpp
    sensors_test.cpp
    engine_determinism_test.cpp
    storage_order_test.cpp
    snapshot_test.cpp
    behaviour_test.cpp
    energy_test.cpp
    energy_rules_test.cpp
    one_plus_one_test.cpp
    reality_gap_test.cpp
    final_pose_test.cpp
    sparse_arena_test.cpp
  LIBS medea_engine medea_scenario medea_replay)
# sensors_test checks which kernels are offered, which this option restricts.
if(MEDEA_SENSING_4_LANES_ONLY)
  target_compile_definitions(engine_tests PRIVATE MEDEA_SENSING_4_LANES_ONLY)
endif()

# zstd: the damage tests craft frames of their own, the frame-step tests decompress.
medea_test(log_tests
  SOURCES
    log_roundtrip_test.cpp log_damage_test.cpp log_frame_reading_test.cpp log_io_fault_test.cpp
    event_text_test.cpp
  LIBS medea_log medea_replay zstd::libzstd_shared)

# The replayer: dump, verify, diff (and a run killed mid-way), in-process.
medea_test(replay_tests
  SOURCES replay_verify_test.cpp replay_verify_stretches_test.cpp replay_diff_test.cpp
    replay_dump_test.cpp replay_kill_test.cpp
  LIBS medea_replayer medea_runs)

# The frozen log of each released format version keeps loading.
medea_test(log_frozen_tests
  SOURCES log_frozen_test.cpp
  LIBS medea_log)

# Post-mortem genealogy (tables, MRCA, exports, relatedness) and the battle experiment.
medea_test(genealogy_tests
  SOURCES genealogy_test.cpp genealogy_command_test.cpp battle_test.cpp
  LIBS medea_genealogy medea_commands)

# Sweeps: sweep files, points, run layout, the SLURM script, collect (tests/sweep/ and
# tests/slurm/ hold the end-to-end checks).
medea_test(sweep_tests
  SOURCES sweep_test.cpp plot_test.cpp
  LIBS medea_sweep)

# Every numeric scenario key at its documented bounds, and seeded random scenarios within them
# (MEDEA_SOAK_SCENARIOS: how many), each run briefly: no value the parser accepts may crash.
medea_test(scenario_extremes_tests
  SOURCES scenario_extremes_test.cpp
  LIBS medea_runs medea_engine medea_replay)

# A scenario run into a directory (runs/), without a process.
medea_test(runs_tests
  SOURCES runs_test.cpp resume_test.cpp branch_test.cpp
  LIBS medea_runs medea_replayer)

# The replay page's data and medea frame's stills (replay/view*.h).
medea_test(view_tests
  SOURCES view_test.cpp
  LIBS medea_view medea_log ZLIB::ZLIB)

# medea export: the data dictionary, missing values, the CSV writer, failures (tests/cli holds
# the checks with pandas and sqlite3).
medea_test(export_tests
  SOURCES export_test.cpp
  LIBS medea_export medea_runs)

# The layering (tests/layering/check_layering.sh states it): which folder may include which, and
# that the event vocabulary's target links nothing of the engine. The second test shows that the
# check fails on forbidden includes.
add_test(NAME layering
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layering.sh ${PROJECT_SOURCE_DIR}
          "$<JOIN:$<TARGET_PROPERTY:medea_event_vocabulary,LINK_LIBRARIES>,$<COMMA>>")
add_test(NAME layering_check_refuses_forbidden_includes
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layering_test.sh)

# Analyses of a re-run's poses and genomes: consensus classes, genome space, tracks.
medea_test(analysis_tests
  SOURCES consensus_test.cpp genome_space_test.cpp track_test.cpp
  LIBS medea_analysis medea_log)

# The engine's prefetches reach the program (tests/build_checks/prefetch_instructions.sh says why).
add_test(NAME prefetch_instructions
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/build_checks/prefetch_instructions.sh $<TARGET_FILE:medea>)

# The benchmark programs' flags and bench_scale's rounds (tests/bench/bench_programs_test.sh).
if(TARGET bench_scale)
  add_test(NAME bench_programs
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_programs_test.sh
            $<TARGET_FILE_DIR:bench_scale>)
endif()
