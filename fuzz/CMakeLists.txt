# libFuzzer targets for every reader of outside bytes (a file may be damaged or hostile). Needs
# clang:
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -DMEDEA_BUILD_FUZZ=ON && cmake --build build-fuzz
#   tools/fuzz.sh build-fuzz 60        # one minute per target

foreach(target fuzz_log_reader fuzz_scenario_parser)
  add_executable(${target} ${target}.cpp)
  medea_target_defaults(${target})
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
target_link_libraries(fuzz_log_reader PRIVATE medea_log)
target_link_libraries(fuzz_scenario_parser PRIVATE medea_scenario)
