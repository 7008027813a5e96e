#!/usr/bin/env bash
# End-to-end checks of `medea consensus` and `medea genomes --pca` as a user runs them, on a real
# short two_suns log: exit codes, one-line errors on bad input, and the files they write, read
# back with pandas.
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
run genomes "$log"
check "genomes without --pca exits 2" code_is 2
run genomes "$log" --pca --out "$tmp/g/x" --clusters-at 9
check "--clusters-at past the end exits 2" code_is 2
run genomes "$log" --pca --out "$tmp/g/x" --k 999
check "--k above the genomes exits 2" code_is 2
check "--k above the genomes says the range" stderr_has "--k 999: expected 1 to"

report "analysis cli"
