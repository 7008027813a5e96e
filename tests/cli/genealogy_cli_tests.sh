#!/usr/bin/env bash
# End-to-end checks of `medea genealogy` and `medea battle` as a user runs them: exit codes,
# messages, the files they write, and that battles do not depend on --jobs.
#   tests/cli/genealogy_cli_tests.sh PATH/TO/medea
# Prints "N passed, M failed" and exits non-zero if anything failed.
set -uo pipefail
medea=$(realpath "$1")
cd "$(dirname "$0")/../.."
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
source tests/lib/checks.sh


# A small connected swarm: everyone hears everyone, so it never dies out.
"$medea" run scenarios/two_suns.toml --generations 12 --set robots.count=20 \
  --set medea.radio_radius=2000 --set medea.lifetime=50 --out "$tmp/run" --quiet > /dev/null
log="$tmp/run/run.mlog"

run genealogy "$log"
check "genealogy exits 0" code_is 0
check "genealogy prints the genome count" stdout_has "genomes: "
check "genealogy prints the MRCA of the final population" stdout_has "mrca of the final population: "
check "the final population is the swarm" stdout_has "final population: 20"

run genealogy "$log" --mrca --out "$tmp/mrca.csv"
check "--mrca exits 0" code_is 0
check "--mrca prints the median over the last 10 generations" \
  stdout_has "median generations to the MRCA over the last 10 generations"
check "--mrca writes a header and one row per boundary 0..12" test "$(wc -l < "$tmp/mrca.csv")" = 14
check "--mrca's header" grep -q '^generation,time,living,mrca,' "$tmp/mrca.csv"

run genealogy "$log" --mrca
check "--mrca without --out writes the CSV to stdout" stdout_has "generation,time,living,mrca"

run genealogy "$log" --alife "$tmp/alife.csv" --newick "$tmp/tree.nwk" --relatedness "$tmp/rel.csv"
check "exports exit 0" code_is 0
check "the ALife CSV has the standard columns" \
  grep -q '^id,ancestor_list,origin_time,destruction_time,robot,depth,sigma$' "$tmp/alife.csv"
check "the ALife CSV has one row per genome" \
  test "$(($(wc -l < "$tmp/alife.csv") - 1))" = "$(sed -n 's/^genomes: //p' "$tmp/stdout")"
check "ALife roots are [none]" grep -q '^0,\[none\],0,' "$tmp/alife.csv"
check "the Newick ends with ;" grep -q ';$' "$tmp/tree.nwk"
final=$(sed -n 's/^final population: //p' "$tmp/stdout")
check "Biopython reads the Newick with one leaf per extant genome" \
  /usr/bin/python3 tests/cli/newick_check.py "$tmp/tree.nwk" "$final"
run genealogy golden/two_suns_async_20x10.mlog --newick "$tmp/async.nwk"
check "Biopython: a living genome with living descendants is a leaf too (asynchronous run)" \
  /usr/bin/python3 tests/cli/newick_check.py "$tmp/async.nwk" \
  "$(sed -n 's/^final population: //p' "$tmp/stdout")" --needs-inner-leaf
check "relatedness has a row per generation" test "$(wc -l < "$tmp/rel.csv")" -ge 13

# Integers past their type's range are refused, not clamped (CLI11 would clamp them).
run genealogy "$log" --relatedness "$tmp/rel64.csv" --seed 18446744073709551616
check "genealogy --seed 2^64 exits 2" code_is 2
check "genealogy --seed 2^64 is named" stderr_has "--seed: expected an integer from 0 to 18446744073709551615"
check "genealogy --seed 2^64 writes nothing" test ! -e "$tmp/rel64.csv"
run genealogy "$log" --at 9223372036854775808
check "genealogy --at 2^63 exits 2" code_is 2
check "genealogy --at 2^63 is named" stderr_has "--at: expected an integer from -9223372036854775808 to 9223372036854775807"
run battle "$log" --seed 18446744073709551616
check "battle --seed 2^64 exits 2" code_is 2
run dump "$log" --from 9223372036854775808
check "dump --from 2^63 exits 2" code_is 2
check "dump --from 2^63 is named" stderr_has "--from: expected an integer from"

run genealogy "$log" --alife "$tmp/extant.csv" --extant
check "--extant keeps fewer rows" test "$(wc -l < "$tmp/extant.csv")" -lt "$(wc -l < "$tmp/alife.csv")"

run genealogy "$log" --lineage 5
check "--lineage lists the ancestors" stdout_has "genome,parent,depth,robot,birth_time"
check "--lineage on stdout is the CSV alone" test "$(head -1 "$tmp/stdout")" = "genome,parent,depth,robot,birth_time,generation,end_time,children,sigma"
run genealogy "$log" --lineage 5 --out "$tmp/lineage.csv"
check "--lineage --out writes the CSV into the file" \
  test "$(head -1 "$tmp/lineage.csv")" = "genome,parent,depth,robot,birth_time,generation,end_time,children,sigma"
check "and prints the summary" stdout_has "genomes: "

run genealogy "$log" --lineage 999999
check "an unknown genome id exits 2" code_is 2
check "an unknown genome id is named" stderr_has "no genome with id 999999"

run genealogy "$log" --at 99999999999
check "a time out of range exits 2" code_is 2
check "a time out of range says the range" stderr_has "is out of range: the log runs from time 0 to"

run genealogy "$log" --at 300000
check "--at prints the MRCA at that time" stdout_has "time 300000 (generation 6.00): 20 living genomes"
check "--at prints no summary" test "$(head -c 5 "$tmp/stdout")" = "time "
run genealogy "$log" --at-generation 6
check "--at-generation G is time G x lifetime" stdout_has "time 300000 (generation 6.00): 20 living genomes"
run genealogy "$log" --at-generation 6 --at 300000
check "--at-generation with --at exits 2" code_is 2

run genealogy "$tmp/missing.mlog"
check "a missing log exits 2" code_is 2
printf 'not a log' > "$tmp/bad.mlog"
run genealogy "$tmp/bad.mlog"
check "a file that is not a log exits 2" code_is 2

run battle "$log" --generations 0,6,12 --battles 4 --length 2 --seed 3 --jobs 1 --out "$tmp/b1.csv"
check "battle exits 0" code_is 0
check "battle writes a row per source" test "$(wc -l < "$tmp/b1.csv")" = 4
check "battle's header" grep -q '^source,generation,copies,battles,mean,sd,min,max$' "$tmp/b1.csv"
run battle "$log" --generations 0,6,12 --battles 4 --length 2 --seed 3 --jobs 2 --out "$tmp/b2.csv"
check "battle results do not depend on --jobs" cmp -s "$tmp/b1.csv" "$tmp/b2.csv"
run battle "$log" --generations 0,6,12 --battles 4 --length 2 --seed 3
check "battle prints the CSV without --out" stdout_has "source,generation,copies"

# An option of one output without that output would be ignored: refused.
run genealogy "$log" --extant
check "--extant without --alife exits 2" code_is 2
check "--extant without --alife says so" stderr_has "--extant requires --alife"
run genealogy "$log" --pairs 5
check "--pairs without --relatedness exits 2" code_is 2
check "--pairs without --relatedness says so" stderr_has "--pairs requires --relatedness"
run genealogy "$log" --seed 5
check "--seed without --relatedness exits 2" code_is 2
check "--seed without --relatedness says so" stderr_has "--seed requires --relatedness"

for list in "" "0,,6" ",6" "6,"; do
  run battle "$log" --generations "$list" --battles 1 --length 1
  check "battle --generations '$list' exits 2" code_is 2
  check "battle --generations '$list' says what it expects" \
    stderr_has "--generations: expected integers from 0 to 4294967295, comma-separated, got $list"
done

run battle "$log" --generations 50
check "a generation without births exits 2" code_is 2
check "a generation without births is named" stderr_has "generation 50 has no births"

# A table that cannot be written exits 1, as its help says.
run battle "$log" --generations 0,6 --battles 2 --length 2 --out "$tmp/nodir/b.csv"
check "battle --out into a missing folder exits 1" code_is 1
run battle "$log" --generations 0,6 --battles 2 --length 2 --detail "$tmp/nodir/d.csv"
check "battle --detail into a missing folder exits 1" code_is 1
run battle --help
check "battle --help says a file that cannot be written exits 1" \
  stdout_has "1 if --out or --detail"

report "genealogy cli"
