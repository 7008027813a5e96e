# Benchmark programs (not unit tests): each prints its own figures. See README "Benchmarks".

add_executable(bench_two_suns bench_two_suns.cpp)
medea_target_defaults(bench_two_suns)
target_compile_definitions(bench_two_suns PRIVATE MEDEA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bench_two_suns PRIVATE medea_engine medea_scenario)

add_executable(bench_lists bench_lists.cpp)
medea_target_defaults(bench_lists)
target_compile_definitions(bench_lists PRIVATE MEDEA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bench_lists PRIVATE medea_engine medea_scenario)

add_executable(bench_energy bench_energy.cpp)
medea_target_defaults(bench_energy)
target_compile_definitions(bench_energy PRIVATE MEDEA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bench_energy PRIVATE medea_engine medea_scenario medea_log)

add_executable(bench_log bench_log.cpp)
medea_target_defaults(bench_log)
target_link_libraries(bench_log PRIVATE medea_log)

add_executable(bench_sensing bench_sensing.cpp)
medea_target_defaults(bench_sensing)
target_compile_definitions(bench_sensing PRIVATE MEDEA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bench_sensing PRIVATE medea_engine medea_scenario)

add_executable(bench_snapshot bench_snapshot.cpp)
medea_target_defaults(bench_snapshot)
target_compile_definitions(bench_snapshot PRIVATE MEDEA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bench_snapshot PRIVATE medea_runs)

add_executable(bench_one_plus_one bench_one_plus_one.cpp)
medea_target_defaults(bench_one_plus_one)
target_compile_definitions(bench_one_plus_one PRIVATE MEDEA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bench_one_plus_one PRIVATE medea_engine medea_scenario)

add_executable(bench_scale bench_scale.cpp)
medea_target_defaults(bench_scale)
target_compile_definitions(bench_scale PRIVATE MEDEA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bench_scale PRIVATE medea_engine medea_scenario)

add_executable(bench_memory bench_memory.cpp)
medea_target_defaults(bench_memory)
target_compile_definitions(bench_memory PRIVATE MEDEA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bench_memory PRIVATE medea_engine medea_scenario)
