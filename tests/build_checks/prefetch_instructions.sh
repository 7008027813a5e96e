#!/usr/bin/env bash
# The engine's prefetches must reach the machine code: GCC 12 with link-time optimisation drops
# __builtin_prefetch from the final program (engine/prefetch_line.h), which no result shows,
# only the speed of large swarms. On x86-64, the program must hold prefetch instructions of
# both kinds the engine asks for.
#   tests/build_checks/prefetch_instructions.sh PROGRAM
set -euo pipefail
[ -x "$1" ] || { echo "usage: prefetch_instructions.sh PROGRAM (an executable)" >&2; exit 2; }
program=$1
if [ "$(uname -m)" != "x86_64" ] || ! command -v objdump > /dev/null; then
  echo "skipped: not x86-64, or no objdump"
  exit 0
fi
# Both kinds: prefetcht0 (PrefetchLine) and prefetchnta (PrefetchLineUsedOnce, the weights).
code=$(objdump -d --no-show-raw-insn "$program")
for kind in prefetcht0 prefetchnta; do
  count=$(grep -c "$kind" <<< "$code" || true)
  echo "$program: $count $kind instructions"
  [ "$count" -gt 0 ] || { echo "FAIL: no $kind instruction in $program" >&2; exit 1; }
done
