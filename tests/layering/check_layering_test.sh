#!/usr/bin/env bash
# The layering check can fail: on a copy of the tree, each forbidden include below must make
# check_layering.sh exit 1 and name the file; the unchanged copy must pass.
#   tests/layering/check_layering_test.sh
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failed=0

fresh_copy() {
  rm -rf "$tmp/tree"
  mkdir -p "$tmp/tree"
  cp -r "$root/src" "$root/events" "$root/replay" "$tmp/tree/"
}

fresh_copy
if ! bash "$here/check_layering.sh" "$tmp/tree" > /dev/null 2>&1; then
  echo "FAILED: the unchanged tree breaks the layering" >&2
  bash "$here/check_layering.sh" "$tmp/tree"
  failed=1
fi

# FILE INCLUDE: adds `#include "INCLUDE"` to FILE and expects the check to refuse it.
expect_refused() {
  fresh_copy
  printf '#include "%s"\n' "$2" >> "$tmp/tree/$1"
  local out
  if out=$(bash "$here/check_layering.sh" "$tmp/tree" 2>&1); then
    echo "FAILED: $1 including $2 passed the layering check" >&2
    failed=1
  elif ! grep -q "$1:.*\"$2\"" <<< "$out"; then
    echo "FAILED: $1 including $2 was refused without naming it: $out" >&2
    failed=1
  fi
}

expect_refused events/event.h engine/world.h               # the vocabulary above the engine
expect_refused events/event_sink.h engine/ids.h
expect_refused src/engine/simulation.h events/log_writer.h  # the engine on the log, not the sink
expect_refused src/engine/world.cpp replay/dump.h
expect_refused src/engine/world.cpp cli/run_command.h
expect_refused src/numeric/det_math.h engine/world.h
expect_refused src/common/result.h numeric/det_math.h
expect_refused src/scenario/scenario_spec.h engine/world.h
expect_refused events/log_reader.cpp replay/dump.h
expect_refused events/log_writer.h engine/simulation.h
expect_refused replay/dump.cpp cli/run_command.h
expect_refused replay/verify.cpp sweep/sweep_file.h

# A new folder under src/ must be given a place.
fresh_copy
mkdir -p "$tmp/tree/src/newlayer" && touch "$tmp/tree/src/newlayer/a.h"
if bash "$here/check_layering.sh" "$tmp/tree" > /dev/null 2>&1; then
  echo "FAILED: a folder under src/ without a rule passed the layering check" >&2
  failed=1
fi

# The vocabulary's target may link medea_common only.
fresh_copy
if bash "$here/check_layering.sh" "$tmp/tree" medea_common,medea_engine > /dev/null 2>&1; then
  echo "FAILED: the vocabulary linking medea_engine passed the layering check" >&2
  failed=1
fi

if [ "$failed" -ne 0 ]; then exit 1; fi
echo "layering check: every forbidden include refused"
