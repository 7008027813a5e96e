#!/usr/bin/env bash
# End-to-end checks of `medea consensus`, `medea genomes --pca` and `medea track` (with the
# `medea plot` kinds that draw its tables) as a user runs them, on real short two_suns logs: exit
# codes, one-line errors on bad input, and the files they write, read back with pandas.
#   tests/cli/analysis_cli_tests.sh PATH/TO/medea
# Prints "N passed, M failed" and exits non-zero if anything failed.
set -uo pipefail
medea=$(realpath "$1")
cd "$(dirname "$0")/../.."
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
source tests/lib/checks.sh
# Debian's python3 and python3-pandas (tools/install_deps.sh), whatever python3 comes first on PATH.
python=/usr/bin/python3

# 6 generations, the sun moving every 2: moments at the end of generations 1, 3 and 5.
"$medea" run scenarios/two_suns.toml --generations 6 --set robots.count=30 \
  --set medea.lifetime=100 --set sun.switch_every_generations=2 --out "$tmp/run" --quiet > /dev/null
log="$tmp/run/run.mlog"

run consensus "$log" --out "$tmp/consensus.csv"
check "consensus exits 0" code_is 0
check "consensus prints one verdict line" test "$(wc -l < "$tmp/stdout")" = 1
check "the verdict names the log and the last generation" stdout_has "$log: "
check "the verdict lists every moment" grep -qE 'at 1, .* at 3, .* at 5$' "$tmp/stdout"
check "the CSV is read by pandas: a row per sun period and the run's end" "$python" - "$tmp/consensus.csv" <<'PY'
import sys, pandas as pd
t = pd.read_csv(sys.argv[1])
assert list(t.generation) == [1, 3, 5], t
assert set(t["class"]) <= {"toward", "away", "double", "misc", "extinction"}
assert list(t.columns[:4]) == ["generation", "step", "class", "active"]
live = t[t.active > 0]
assert ((live.share_toward + live.share_middle + live.share_away - 1).abs() < 1e-5).all()
assert (live.sun_distance_q1 <= live.sun_distance_median).all()
assert (live.sun_distance_median <= live.sun_distance_q3).all()
PY

run consensus "$log" --generations 0,2 --threshold near=0.5 --threshold majority=0.6
check "--generations and --threshold exit 0" code_is 0
check "--generations chooses the moments" grep -qE 'at 0, .* at 2$' "$tmp/stdout"

for list in "" "5,,3" ",5" "3,"; do
  run consensus "$log" --generations "$list"
  check "consensus --generations '$list' exits 2" code_is 2
  check "consensus --generations '$list' says what it expects" \
    stderr_has "--generations: expected integers from 0 to 4294967295, comma-separated, got $list"
done

run consensus "$log" --threshold nearby=0.3
check "an unknown threshold key exits 2" code_is 2
check "an unknown threshold key is named in one line" \
  test "$(cat "$tmp/stderr")" = "medea consensus: --threshold nearby=0.3: unknown threshold 'nearby' (expected one of: near, far, majority, group_link, group_share, stable)"
run consensus "$log" --threshold near=abc
check "a threshold that is not a number exits 2" code_is 2
check "a threshold that is not a number says so" stderr_has "expected a number >= 0, got 'abc'"
run consensus "$log" --generations 6
check "a generation past the end exits 2" code_is 2
check "a generation past the end says the last" stderr_has "past the run's last generation, 5"
run consensus "$log" --out "$tmp/no/such/dir/c.csv"
check "an unwritable CSV exits 1" code_is 1
check "an unwritable CSV leaves nothing" test ! -e "$tmp/no/such/dir/c.csv.partial"
run consensus --help
check "consensus --help says an unwritable CSV exits 1" \
  stdout_has "1 if the re-run diverges or --out cannot"

"$medea" run scenarios/commons.toml --generations 1 --set robots.count=10 --out "$tmp/commons" \
  --quiet > /dev/null
run consensus "$tmp/commons/run.mlog"
check "a scenario without a sun exits 2" code_is 2
check "a scenario without a sun says so" stderr_has "the scenario has no sun"

run genomes "$log" --pca --out "$tmp/g/genomes"
check "genomes --pca exits 0" code_is 0
check "genomes --pca prints the variance explained" stdout_has "variance explained: pc1 "
check "genomes --pca prints the clusters" stdout_has "generation 5: k = "
check "the figure is drawn" test -s "$tmp/g/genomes.png" -a -s "$tmp/g/genomes.svg"
check "the tables are read by pandas" "$python" - "$tmp/g/genomes" <<'PY'
import sys, pandas as pd
base = sys.argv[1]
pca = pd.read_csv(base + "_pca.csv")
assert list(pca.columns) == ["generation", "genome", "robot", "pc1", "pc2", "pc3"]
assert sorted(pca.generation.unique()) == list(range(6))
var = pd.read_csv(base + "_variance.csv")
assert abs(var.share.sum() - 1) < 1e-9 and (var.variance.diff().dropna() <= 0).all()
cen = pd.read_csv(base + "_centroid.csv")
assert list(cen.living) == list(pca.groupby("generation").size())
clu = pd.read_csv(base + "_clusters.csv")
assert (clu.generation == 5).all() and len(clu) == (pca.generation == 5).sum()
assert clu.sun_distance.notna().all()
PY

"$medea" run scenarios/two_suns.toml --generations 1 --set robots.count=1 --out "$tmp/one" \
  --quiet > /dev/null
run genomes "$tmp/one/run.mlog" --pca --out "$tmp/one/g"
check "--pca with fewer than 2 living genomes exits 2" code_is 2
check "--pca with fewer than 2 living genomes says so in one line" \
  test "$(cat "$tmp/stderr")" = "medea genomes: $tmp/one/run.mlog: --pca: 1 living genome over the whole run; principal components need at least 2 genomes"
check "--pca with fewer than 2 living genomes writes nothing" test ! -e "$tmp/one/g_pca.csv"
touch "$tmp/a_file"
run genomes "$log" --pca --out "$tmp/a_file/g"
check "genomes into a folder that is a file exits 1" code_is 1
run genomes --help
check "genomes --help says an output that cannot be written exits 1" \
  stdout_has "1 if the re-run diverges or an output cannot"
head -c "$(( $(stat -c %s "$log") * 2 / 3 ))" "$log" > "$tmp/cut.mlog"
run genomes "$tmp/cut.mlog" --pca --clusters-at 5 --out "$tmp/g/cut"
check "genomes --clusters-at past a truncated log's end exits 2" code_is 2
check "genomes --clusters-at past a truncated log's end says the log ends first" \
  stderr_has "--clusters-at 5: the log ends before that generation's end"
run genomes "$log"
check "genomes without --pca exits 2" code_is 2
for flag in --k --clusters-at; do
  run genomes "$log" --pca --out "$tmp/g/empty" $flag ""
  check "genomes $flag '' exits 2" code_is 2
  check "genomes $flag '' says what it expects" stderr_has "$flag: expected an integer from 0 to"
  check "genomes $flag '' writes nothing" test ! -e "$tmp/g/empty_pca.csv"
done
run genomes "$log" --pca --out "$tmp/g/x" --clusters-at 9
check "--clusters-at past the end exits 2" code_is 2
run genomes "$log" --pca --out "$tmp/g/x" --k 999
check "--k above the genomes exits 2" code_is 2
check "--k above the genomes says the range" stderr_has "--k 999: expected 1 to"

# medea track on a perceptron two_suns with restarts and e-puck steps of 0.2 s: 4 generations of
# 100 steps, the sun moving every 2.
"$medea" run scenarios/two_suns.toml --generations 4 --set robots.count=30 \
  --set world.width=400 --set world.height=300 --set 'sun.positions=[[350.0, 150.0], [50.0, 150.0]]' \
  --set medea.lifetime=100 --set sun.switch_every_generations=2 --set controller.hidden=0 \
  --set medea.restart_after_inactive_generations=1 --set clock.seconds_per_step=0.2 \
  --out "$tmp/real" --quiet > /dev/null
real="$tmp/real/run.mlog"

run track "$real" --active --out "$tmp/t/active.csv"
check "track into a missing folder exits 1" code_is 1
check "track into a missing folder leaves nothing" test ! -e "$tmp/t/active.csv.partial"
run track --help
check "track --help says an unwritable CSV exits 1" \
  stdout_has "1 if the re-run diverges or --out cannot be written"
mkdir -p "$tmp/t"
run track "$real" --active --out "$tmp/t/active.csv"
check "track --active exits 0" code_is 0
check "track --active says what it wrote" stdout_has "wrote $tmp/t/active.csv (400 rows)"
check "active per step: a row per step, in seconds too, agreeing with indicators.csv" \
  "$python" - "$tmp/t/active.csv" "$tmp/real/indicators.csv" <<'PY'
import sys, pandas as pd
t = pd.read_csv(sys.argv[1])
assert list(t.columns) == ["step", "seconds", "generation", "active"], t.columns
assert list(t.step) == list(range(400))
assert ((t.seconds - 0.2 * t.step).abs() < 1e-9).all()
assert list(t.generation) == [s // 100 for s in range(400)]
ind = pd.read_csv(sys.argv[2])
last = t[t.step % 100 == 99].reset_index()
assert list(last.active) == list(ind.active_robots), (list(last.active), list(ind.active_robots))
PY

run track "$real" --sun-distance --every 20
check "track --sun-distance to stdout exits 0" code_is 0
check "sun distances: every robot every 20 steps, inside the arena's reach" \
  "$python" - "$tmp/stdout" <<'PY'
import sys, pandas as pd
t = pd.read_csv(sys.argv[1])
assert list(t.columns) == ["robot", "step", "seconds", "distance", "active"], t.columns
assert len(t) == 30 * 20 and sorted(t.step.unique()) == list(range(0, 400, 20))
assert t.distance.between(0, (400 ** 2 + 300 ** 2) ** 0.5).all()
assert set(t.active) <= {0, 1}
PY
"$medea" track "$real" --sun-distance --out "$tmp/t/distance.csv" > /dev/null

run track "$real" --weights 'sun_bearing->rotation' --weights 'sun_bearing->translation' \
  --out "$tmp/t/weights.csv"
check "track --weights exits 0" code_is 0
run track "$real" --restarts --out "$tmp/t/restarts.csv"
check "track --restarts exits 0" code_is 0
check "weights and restarts agree with the log's births and restarts (medea export)" \
  "$python" - "$tmp/t" <<'PY'
import sys, pandas as pd
w = pd.read_csv(sys.argv[1] + "/weights.csv")
assert list(w.columns) == ["robot", "generation", "genome", "sun_bearing->rotation",
                           "sun_bearing->translation"], w.columns
assert w.genome.is_unique and (w.generation.between(0, 3)).all()
assert w["sun_bearing->rotation"].between(-1, 1).all()  # weight bounds
r = pd.read_csv(sys.argv[1] + "/restarts.csv")
assert list(r.columns) == ["robot", "step", "seconds", "generation"], r.columns
assert ((r.seconds - 0.2 * r.step).abs() < 1e-9).all()
assert len(r) > 0 and (r.step % 100 == 0).all() and (r.generation == r.step // 100).all()
# Each restart is followed by a fresh genome of that robot in that generation.
born = set(zip(w.robot, w.generation))
assert all((x.robot, x.generation) in born for x in r.itertuples())
PY

# The figures of the tables: valid PNG and SVG of the size asked, drawing every row.
image_ok() {  # image_ok BASE W H: PNG and SVG of W x H
  "$python" - "$1" "$2" "$3" <<'PY'
import struct, sys, xml.etree.ElementTree as ET
base, w, h = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
png = open(base + ".png", "rb").read(24)
assert png[:8] == b"\x89PNG\r\n\x1a\n" and struct.unpack(">II", png[16:24]) == (w, h)
svg = ET.parse(base + ".svg").getroot()
assert svg.tag.endswith("svg") and (svg.get("width"), svg.get("height")) == (str(w), str(h))
PY
}
dat_rows() { grep -v '^#' "$1" | grep -c .; }
run plot "$tmp/t/active.csv" --kind active --out "$tmp/t/active"
check "plot --kind active exits 0" code_is 0
check "the active figure is 800 x 500" image_ok "$tmp/t/active" 800 500
check "the active figure draws every step" test "$(dat_rows "$tmp/t/active.dat")" = 400
run plot "$tmp/t/distance.csv" --kind sun-distance --out "$tmp/t/distance" --width 1000 --height 400
check "plot --kind sun-distance exits 0" code_is 0
check "the density map is 1000 x 400" image_ok "$tmp/t/distance" 1000 400
check "the density map counts every active robot sample once" \
  test "$("$python" -c 'import sys, pandas as pd; print(pd.read_csv(sys.argv[1]).active.sum())' \
         "$tmp/t/distance.csv")" = "$(awk '!/^#/ && NF { s += $4 } END { print s }' "$tmp/t/distance.dat")"
check "the density map shows time in minutes" grep -q "set xlabel 'time (minutes)'" "$tmp/t/distance.gp"
check "the density map is a full grid: 40 distance bins of 40 samples" \
  test "$(dat_rows "$tmp/t/distance.dat")" = 1600
run plot "$tmp/t/weights.csv" --kind weights --out "$tmp/t/weights"
check "plot --kind weights exits 0" code_is 0
check "the weights figure is 800 x 500" image_ok "$tmp/t/weights" 800 500
check "the weights figure draws every row of both weights, and 4 medians each" \
  test "$(dat_rows "$tmp/t/weights.dat")" = $(( 2 * ($(wc -l < "$tmp/t/weights.csv") - 1) + 8 ))
for size in "--width 0" "--height 99" "--width 100000" "--height 10001"; do
  run plot "$tmp/t/active.csv" --kind active --out "$tmp/t/size" $size
  check "plot $size exits 2" code_is 2
  check "plot $size names the flag and its range" \
    stderr_has "${size% *}: Value ${size#* } not in range 100 to 10000"
  check "plot $size writes nothing" test -z "$(find "$tmp/t" -name 'size*')"
done
run plot "$tmp/t/active.csv" --kind active --out "$tmp/t/small" --width 100 --height 10000
check "plot at the ends of the size range exits 0" code_is 0
# A gnuplot that fails after creating its figures (as Cairo does on a canvas too large for it).
mkdir -p "$tmp/bin"
printf '#!/bin/sh\n: > failing.png\n: > failing.svg\nexit 1\n' > "$tmp/bin/gnuplot"
chmod +x "$tmp/bin/gnuplot"
PATH="$tmp/bin:$PATH" run plot "$tmp/t/active.csv" --kind active --out "$tmp/t/failing"
check "a failing gnuplot exits 1" code_is 1
check "a failing gnuplot is named" stderr_has "gnuplot $tmp/t/failing.gp failed (exit 1)"
check "a failing gnuplot leaves no figure" \
  test ! -e "$tmp/t/failing.png" -a ! -e "$tmp/t/failing.svg"
check "a failing gnuplot leaves the script to try again" test -s "$tmp/t/failing.gp"
run plot "$tmp/t/weights.csv" --kind sun-distance --out "$tmp/t/bad"
check "plot --kind sun-distance of another table exits 2" code_is 2
check "plot --kind sun-distance of another table says which it needs" \
  stderr_has "expected a table of medea track --sun-distance"

run track "$real"
check "track without a table exits 2" code_is 2
check "track without a table says which in one line" \
  test "$(cat "$tmp/stderr")" = "medea track: expected one of --active, --sun-distance, --weights IN->OUT or --restarts"
run track "$real" --active --restarts
check "track with two tables exits 2" code_is 2
run track "$real" --active --every 5
check "--every without --sun-distance exits 2" code_is 2
run track "$real" --weights 'sun->rotation' --out "$tmp/t/none.csv"
check "an unknown weight exits 2" code_is 2
check "an unknown weight lists the valid names in one line" test "$(wc -l < "$tmp/stderr")" = 1
check "an unknown weight lists the valid names" stderr_has "no such weight; this controller's weights are proximity_0->translation,"
check "an unknown weight writes nothing" test ! -e "$tmp/t/none.csv"
run track "$tmp/commons/run.mlog" --sun-distance
check "--sun-distance without a sun exits 2" code_is 2
check "--sun-distance without a sun says so in one line" \
  test "$(cat "$tmp/stderr")" = "medea track: $tmp/commons/run.mlog: --sun-distance: the scenario has no sun"

# A branch's log (medea run --from) starts after every event of its branch point: what is
# sampled before it is the parent's, so a branch's tables start there, and without --set they
# equal the parent's from there on.
run run scenarios/two_suns.toml --generations 3 --set robots.count=20 --set run.snapshot_every=1 \
  --out "$tmp/parent" -q
run run --from "$tmp/parent/run.mlog" --at 1 --out "$tmp/branch" -q
check "the branch for the analysis checks runs" code_is 0
run track "$tmp/parent/run.mlog" --active --out "$tmp/parent_active.csv"
run track "$tmp/branch/run.mlog" --active --out "$tmp/branch_active.csv"
check "track of a branch exits 0" code_is 0
check "track of a branch starts at its branch point, step 400" \
  test "$(sed -n 2p "$tmp/branch_active.csv" | cut -d, -f1)" = 400
check "track of a branch without --set has the parent's rows from the branch point" \
  cmp -s <(tail -n +2 "$tmp/branch_active.csv") <(tail -n +402 "$tmp/parent_active.csv")
run genomes "$tmp/branch/run.mlog" --pca --out "$tmp/branch_genomes"
check "genomes --pca of a branch exits 0" code_is 0
check "genomes --pca of a branch has the generations after its branch point" \
  test "$(tail -n +2 "$tmp/branch_genomes_pca.csv" | cut -d, -f1 | sort -u | paste -sd' ')" = "1 2"

report "analysis cli"
