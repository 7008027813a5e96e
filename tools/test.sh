#!/usr/bin/env bash
# The README's second command: the whole test suite.
#  1. a normal build (Release, gcc) and every Catch2 test through ctest;
#  2. the same under AddressSanitizer and UndefinedBehaviorSanitizer;
#  3. the CLI checks in tests/cli (bad input gives clear errors, run writes its outputs;
#     genealogy and battle; runs killed and resumed to the same bytes; export, read by sqlite3
#     and pandas; docs/tutorial.md, run; consensus and genomes --pca) and the
#     golden files through the CLI (tests/golden/run_golden.sh, golden/README.md), on both builds,
#     and through every sensing kernel the machine runs (tests/golden/every_kernel.sh);
#     the replay page: medea view and frame (tests/cli/view_cli_tests.sh), the page's unit tests
#     (node --test viewer/tests) and the page in headless Chromium (tests/viewer/browser_test.mjs);
#  4. sweeps end to end (tests/sweep: kill and resume, a failing point, plots) on both builds,
#     and a sweep through a real single-node SLURM on localhost (tests/slurm);
#  5. determinism across builds: gcc -O0 (the sanitizer build, forced to the 4-lane sensing
#     kernel) and clang -O3 -march=native (the AVX-512 or AVX2 kernel where the CPU has one)
#     write identical logs and identical consensus and genomes --pca outputs
#     (cross_build_check.sh), and every Catch2 test runs again on that clang build, so that both
#     compilers' builds are tested;
#  6. a short libFuzzer session on every reader of outside bytes (tools/fuzz.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install_deps.sh

jobs=$(nproc)
# Each stage's heading, after the time the stage before it took (CI must stay under 30 minutes).
suite_start=$(date +%s)
stage_start=""
stage() {
  local now
  now=$(date +%s)
  if [ -n "$stage_start" ]; then
    echo "   (that took $((now - stage_start)) s; $((now - suite_start)) s so far)"
  fi
  stage_start=$now
  echo "== $1"
}
# Runs two groups of commands (each a shell text, stopping at its first failure) at once, then
# shows each group's output whole; fails if either failed.
side_by_side() {
  local out_a out_b pid_a pid_b code_a=0 code_b=0
  out_a=$(mktemp)
  out_b=$(mktemp)
  bash -c "set -e; $1" > "$out_a" 2>&1 &
  pid_a=$!
  bash -c "set -e; $2" > "$out_b" 2>&1 &
  pid_b=$!
  wait "$pid_a" || code_a=$?
  wait "$pid_b" || code_b=$?
  cat "$out_a" "$out_b"
  rm -f "$out_a" "$out_b"
  [ "$code_a" -eq 0 ] && [ "$code_b" -eq 0 ]
}

stage "build (gcc, Release)"
tools/build.sh build
stage "tests"
ctest --test-dir build --output-on-failure -j "$jobs"
# Two groups side by side on the two cores; each script uses its own temporary directory, and
# the kill moments of the resume tests scale with a run timed under the same load.
stage "CLI checks, the replay page, sweeps; beside them: runs killed and resumed, golden files"
side_by_side \
  "tests/cli/resume_tests.sh build/cli/medea; tests/golden/run_golden.sh build/cli/medea;
   tests/golden/every_kernel.sh build/cli/medea" \
  "tests/cli/run_cli_tests.sh build/cli/medea; tests/cli/genealogy_cli_tests.sh build/cli/medea;
   tests/cli/export_cli_tests.sh build/cli/medea; tests/cli/tutorial_tests.sh build/cli/medea;
   tests/cli/analysis_cli_tests.sh build/cli/medea; tests/cli/view_cli_tests.sh build/cli/medea;
   (cd viewer && node --test tests/); node tests/viewer/browser_test.mjs build/cli/medea;
   tests/sweep/run_sweep_tests.sh build/cli/medea; tests/sweep/collect_sqlite_tests.sh build/cli/medea"
stage "sweep through SLURM (single node on localhost)"
tests/slurm/run_slurm_test.sh build/cli/medea

stage "build (gcc, AddressSanitizer + UndefinedBehaviorSanitizer)"
tools/build.sh build-asan -DCMAKE_BUILD_TYPE=Debug -DMEDEA_SANITIZE=address,undefined -DMEDEA_BUILD_BENCH=OFF
stage "tests under sanitizers"
# The [behaviour] tests check a model's outcome over many generations (a swarm survives, most
# robots stay active): they run on the two other builds; under the sanitizers they would only
# repeat, far slower, code that the other tests already run there.
# (Catch2 2's --list-* exits with the number of tests listed, hence the "|| true".)
behaviour=$(for t in build-asan/tests/*_tests; do "$t" --list-test-names-only "[behaviour]" || true
  done | { grep -v '^$' || true; } | sed 's/[][\.*^$()+?{}|]/\\&/g' | paste -sd '|')
ctest --test-dir build-asan --output-on-failure -j "$jobs" ${behaviour:+-E "^($behaviour)\$"}
# The scripts each run one medea at a time and use their own temporary directories, so two
# groups run side by side on the two cores.
side_by_side \
  "tests/cli/run_cli_tests.sh build-asan/cli/medea; tests/cli/genealogy_cli_tests.sh build-asan/cli/medea;
   tests/cli/export_cli_tests.sh build-asan/cli/medea; tests/golden/run_golden.sh build-asan/cli/medea" \
  "tests/cli/analysis_cli_tests.sh build-asan/cli/medea; tests/cli/view_cli_tests.sh build-asan/cli/medea;
   tests/sweep/run_sweep_tests.sh build-asan/cli/medea; tests/sweep/collect_sqlite_tests.sh build-asan/cli/medea"

stage "determinism across builds (gcc -O0, clang -O3 -march=native)"
tools/cross_build_check.sh build-cross build-asan/cli/medea
stage "tests on the clang -O3 -march=native build (built by the cross-build check)"
ctest --test-dir build-cross/clang-O3-native --output-on-failure -j "$jobs"
stage "fuzzing the log reader and the scenario parser (clang, libFuzzer)"
tools/fuzz.sh build-fuzz 10
stage "all tests passed"
