#!/usr/bin/env bash
# Builds the libFuzzer targets with clang and runs each for a while, from the seed corpora in
# fuzz/corpus/ (golden logs and shipped scenarios).
#   tools/fuzz.sh [BUILD_DIR] [SECONDS_PER_TARGET]     (defaults: build-fuzz, 30)
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${1:-build-fuzz}
seconds=${2:-30}
CC=clang CXX=clang++ cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DMEDEA_BUILD_FUZZ=ON -DMEDEA_BUILD_TESTS=OFF -DMEDEA_BUILD_BENCH=OFF > "$dir.configure.log" 2>&1 ||
  { cat "$dir.configure.log"; exit 1; }
rm -f "$dir.configure.log"
cmake --build "$dir" -j "$(nproc)" --target fuzz_log_reader fuzz_scenario_parser

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/logs" "$work/scenarios"
cp golden/*.mlog "$work/logs/"
for log in golden/format-*/*.mlog; do cp "$log" "$work/logs/$(basename "$(dirname "$log")")-$(basename "$log")"; done
cp scenarios/*.toml scenarios/golden/*.toml scenarios/maps/*.toml "$work/scenarios/"
# Small inputs keep each execution fast; the golden logs are a few hundred KB at most.
"$dir/fuzz/fuzz_log_reader" -max_total_time="$seconds" -max_len=65536 -rss_limit_mb=2048 \
  "$work/logs" 2>&1 | tail -3
"$dir/fuzz/fuzz_scenario_parser" -max_total_time="$seconds" -max_len=8192 -rss_limit_mb=2048 \
  "$work/scenarios" 2>&1 | tail -3
echo "fuzz: both targets ran ${seconds} s each without a crash"
