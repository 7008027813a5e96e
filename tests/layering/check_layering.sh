#!/usr/bin/env bash
# States the project's layering and fails if an #include breaks it.
#   tests/layering/check_layering.sh [ROOT [VOCABULARY_LINKS]]
# ROOT is the source tree (default: this checkout). VOCABULARY_LINKS, from CMake, lists what the
# vocabulary's target links (comma-separated): it may be medea_common only.
#
# From the bottom up (a folder may include only the folders of its rule):
#
#   src/common          ids, time, Result, checks          nothing but itself
#   src/numeric         RNG, transcendental functions      common
#   src/geometry        exact ray casts                    common
#   src/scenario        TOML text <-> ScenarioSpec         common, numeric, geometry
#   events vocabulary   events/event.h, event_sink.h       common
#   src/engine          the simulation                     common, numeric, geometry, scenario,
#                                                          and of events/ the vocabulary only
#   events (the log)    writer, reader, codec              common, events
#   replay              consumers of events and logs       everything above, never cli/ or sweep/
#
# The top (cli/, sweep/, tests/, bench/, fuzz/) may include anything. Only quoted includes of the
# project's own headers ("folder/file.h") are checked. A folder under src/ with no rule here
# fails the check: a new layer must be placed.
# Prints one line per broken rule and exits 1, or prints "layering: N files checked" and exits 0.
set -uo pipefail
root=${1:-$(dirname "$0")/../..}
cd "$root" || exit 2

broken=0
if [ $# -ge 2 ]; then
  IFS=, read -ra links <<< "$2"
  for link in "${links[@]}"; do
    if [ "$link" != medea_common ]; then
      echo "layering: medea_event_vocabulary links $link, but may link only medea_common" >&2
      broken=$((broken + 1))
    fi
  done
fi
for dir in src/*/; do
  name=$(basename "$dir")
  case " common numeric geometry scenario engine " in
    *" $name "*) ;;
    *) echo "layering: src/$name/ has no rule in $0: place the new layer" >&2
       broken=$((broken + 1)) ;;
  esac
done

# One awk pass over every file: FILENAME's layer, each quoted include's layer, and the rule.
find src events replay -type f \( -name '*.h' -o -name '*.cpp' \) | sort |
  xargs awk -v broken="$broken" '
  BEGIN {
    vocabulary["events/event.h"] = vocabulary["events/event.cpp"] = 1
    vocabulary["events/event_sink.h"] = 1
    # The layers each layer may include (its own always).
    allowed["common"] = "common"
    allowed["numeric"] = "common numeric"
    allowed["geometry"] = "common geometry"
    allowed["scenario"] = "common numeric geometry scenario"
    allowed["vocabulary"] = "common vocabulary"
    allowed["engine"] = "common numeric geometry scenario vocabulary engine"
    allowed["events"] = "common vocabulary events"
    allowed["replay"] = "common numeric geometry scenario vocabulary engine events replay"
  }
  # The layer a source file belongs to: src/X/ is layer X (include paths of those folders are
  # relative to src/); events/ and replay/ are their own, but for the vocabulary.
  function file_layer(path,   parts) {
    if (path in vocabulary) return "vocabulary"
    split(path, parts, "/")
    return parts[1] == "src" ? parts[2] : parts[1]
  }
  # What an include names: the vocabulary, or the folder it starts with.
  function include_layer(path,   parts) {
    if (path in vocabulary) return "vocabulary"
    split(path, parts, "/")
    return parts[1]
  }
  FNR == 1 { layer = file_layer(FILENAME); checked++ }
  /^[ \t]*#[ \t]*include[ \t]*"/ {
    include = $0
    sub(/^[^"]*"/, "", include)
    sub(/".*/, "", include)
    if (include !~ /\//) next  # a bare name: a generated or system header
    if (index(" " allowed[layer] " ", " " include_layer(include) " ") == 0) {
      printf "layering: %s:%d includes \"%s\", but %s may include only: %s\n",
             FILENAME, FNR, include, layer, allowed[layer] > "/dev/stderr"
      broken++
    }
  }
  END {
    if (broken > 0) {
      printf "layering: %d broken rules\n", broken > "/dev/stderr"
      exit 1
    }
    printf "layering: %d files checked\n", checked
  }' || exit 1
