#!/usr/bin/env bash
# The engine's prefetches must reach the machine code: GCC 12 with link-time optimisation drops
# __builtin_prefetch from the final program (engine/prefetch_line.h), which no result shows,
# only the speed of large swarms. On x86-64, the program must hold prefetch instructions.
#   tests/build_checks/prefetch_instructions.sh PROGRAM
set -euo pipefail
[ -x "$1" ] || { echo "usage: prefetch_instructions.sh PROGRAM (an executable)" >&2; exit 2; }
program=$1
if [ "$(uname -m)" != "x86_64" ] || ! command -v objdump > /dev/null; then
  echo "skipped: not x86-64, or no objdump"
  exit 0
fi
count=$(objdump -d --no-show-raw-insn "$program" | grep -c 'prefetcht0' || true)
echo "$program: $count prefetch instructions"
[ "$count" -gt 0 ] || { echo "FAIL: no prefetch instruction in $program" >&2; exit 1; }
