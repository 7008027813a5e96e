#!/usr/bin/env bash
# Determinism across builds (README.md, "Determinism contract"): builds `medea` with gcc at -O0 and
# with clang at -O3 -march=native (both with -ffp-contract=off, from the top CMakeLists), runs the
# golden scenarios with each, and compares the logs byte for byte with each other and with golden/,
# then the outputs of the analyses that re-run a log (medea consensus, medea genomes --pca: Eigen,
# docs/genome_space.md) on a golden log, byte for byte between the two builds.
# The gcc build is limited to the 4-lane sensing kernel and the clang build picks the widest default
# the CPU has (AVX-512 on 256-bit registers, else AVX2), so the two kernels are compared end to end.
# The clang build has the tests too: tools/test.sh runs ctest on it after this check.
#   tools/cross_build_check.sh [BUILD_ROOT [GCC_O0_MEDEA]]     (default: build-cross)
# GCC_O0_MEDEA is a medea that gcc already built at -O0: tools/test.sh passes its sanitizer build
# (a Debug build), which saves a full build; sanitizers change no value a log records. The gcc
# side always runs with MEDEA_SENSING_KERNEL=4, so that it is the 4-lane kernel either way.
set -euo pipefail
cd "$(dirname "$0")/.."
root=${1:-build-cross}
gcc_medea=${2:-}
common=(-DMEDEA_BUILD_BENCH=OFF)

build() {  # build DIR CC CXX TARGET cmake-args...
  local dir=$1 cc=$2 cxx=$3 target=$4
  shift 4
  mkdir -p "$dir"
  CC=$cc CXX=$cxx cmake -S . -B "$dir" -G Ninja "${common[@]}" "$@" > "$dir.configure.log" 2>&1 ||
    { cat "$dir.configure.log"; exit 1; }
  rm -f "$dir.configure.log"
  cmake --build "$dir" -j "$(nproc)" --target "$target"
}

if [ -n "$gcc_medea" ]; then
  echo "== cross-build check: gcc -O0 is $gcc_medea (4-lane sensing)"
  [ -x "$gcc_medea" ] || { echo "cross-build: no medea at $gcc_medea" >&2; exit 2; }
else
  echo "== cross-build check: gcc -O0 (4-lane sensing)"
  build "$root/gcc-O0" gcc g++ medea -DCMAKE_BUILD_TYPE=Debug -DMEDEA_BUILD_TESTS=OFF \
    -DMEDEA_SENSING_4_LANES_ONLY=ON
  gcc_medea=$root/gcc-O0/cli/medea
fi
gcc_side() { MEDEA_SENSING_KERNEL=4 "$@"; }
gcc_side "$gcc_medea" --version | grep -q "sensing kernel: 4 lanes" ||
  { echo "FAILED: cross-build: $gcc_medea does not run the 4-lane kernel" >&2; exit 1; }
echo "== cross-build check: clang -O3 -march=native"
# Without LTO: with it, each of the test programs would generate the libraries' code again at
# link time; the gcc Release build, checked against the same golden files, covers LTO.
build "$root/clang-O3-native" clang clang++ all -DCMAKE_BUILD_TYPE=Release -DMEDEA_BUILD_TESTS=ON \
  -DCMAKE_CXX_FLAGS=-march=native -DMEDEA_LTO=OFF

status=0
# Each build against golden/ (logs, dumps, digests, verify, frozen logs) ...
gcc_side tests/golden/run_golden.sh "$gcc_medea" --keep "$root/out-gcc-O0" || status=1
tests/golden/run_golden.sh "$root/clang-O3-native/cli/medea" --keep "$root/out-clang-O3-native" || status=1
# ... and the two builds' logs against each other, so a golden file re-blessed on one build
# cannot hide a difference.
for log in "$root"/out-gcc-O0/*/run.mlog; do
  name=$(basename "$(dirname "$log")")
  other="$root/out-clang-O3-native/$name/run.mlog"
  if cmp "$log" "$other"; then
    echo "cross-build: $name: gcc -O0 and clang -O3 -march=native logs are byte-identical"
  else
    echo "FAILED: cross-build: $name: the logs of gcc -O0 and clang -O3 -march=native differ" >&2
    status=1
  fi
done

# The analyses of a re-run, on the golden two_suns log (a second each).
analyses() {  # analyses NAME MEDEA: writes into $root/analyses-NAME
  local medea=$2 out="$root/analyses-$1"
  rm -rf "$out" && mkdir -p "$out"
  "$medea" consensus golden/two_suns_20x10.mlog --generations 1,4,9 --out "$out/consensus.csv" \
    > "$out/consensus.txt"
  "$medea" genomes golden/two_suns_20x10.mlog --pca --out "$out/genomes" | sed "s|$out/||g" \
    > "$out/genomes.txt"
}
gcc_side analyses gcc-O0 "$gcc_medea" || status=1
analyses clang-O3-native "$root/clang-O3-native/cli/medea" || status=1
for file in consensus.csv consensus.txt genomes_pca.csv genomes_variance.csv genomes_centroid.csv \
            genomes_clusters.csv genomes.txt; do
  if cmp "$root/analyses-gcc-O0/$file" "$root/analyses-clang-O3-native/$file"; then
    echo "cross-build: $file: identical on gcc -O0 and clang -O3 -march=native"
  else
    echo "FAILED: cross-build: $file differs between gcc -O0 and clang -O3 -march=native" >&2
    status=1
  fi
done
exit $status
