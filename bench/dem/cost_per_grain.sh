#!/usr/bin/env bash
# What each poured grain costs against N, exact and with sleeping grains: the study's base pour
# with its box release poured to N grains twice, side by side on the two cores, one thread each:
# exact (every grain stepped every step), and with sleeping grains at the looser thresholds,
# measured awake (sleep.force = 0.5, sleep.wake_force = 1.0, sleep.relax_time = 2). Each batch's
# wall seconds come from the pour's progress lines (bench/dem/batch_seconds.awk).
#   bench/dem/cost_per_grain.sh N [OUT]     # runs both pours into OUT (runs/cost_per_grain)
#   bench/dem/cost_per_grain.sh --table OUT # only the table, from the logs already in OUT
# Writes OUT/exact.log, OUT/sleep.log, their run folders OUT/exact and OUT/sleep, and
# OUT/cost_per_grain.csv (engine,batch,N,grains,t,seconds,resumed); prints the mean seconds per batch
# and per poured grain over ranges of N. A pour stopped part way continues with
# `hscell run --resume OUT/exact --set pour.grains=M >> OUT/exact.log` (the same for sleep),
# and --table then counts the continuation too.
set -euo pipefail
cd "$(dirname "$0")/../.."
HSCELL=${HSCELL:-$PWD/build/cli/hscell}
usage() { echo "usage: $0 N [OUT] | $0 --table OUT" >&2; exit 2; }
[ $# -ge 1 ] || usage
if [ "$1" = "--table" ]; then
  [ $# -eq 2 ] || usage
  out=$2
else
  n=$1
  out=${2:-runs/cost_per_grain}
  [[ "$n" =~ ^[0-9]+$ ]] && [ "$n" -ge 500 ] || { echo "$0: N must be a whole number of grains >= 500, got '$n'" >&2; exit 2; }
  mkdir -p "$out"
  common=(scenes/study_w6.toml --set pour.grains="$n" --set pour.release=box --threads 1)
  "$HSCELL" run "${common[@]}" --out "$out/exact" > "$out/exact.log" 2>&1 &
  "$HSCELL" run "${common[@]}" --set sleep.enabled=true --set sleep.force=0.5 --set sleep.wake_force=1.0 \
      --set sleep.relax_time=2 --out "$out/sleep" > "$out/sleep.log" 2>&1 &
  wait
fi
for e in exact sleep; do
  [ -f "$out/$e.log" ] || { echo "$0: no $out/$e.log" >&2; exit 2; }
done
{
  echo "engine,batch,N,grains,t,seconds,resumed"
  for e in exact sleep; do awk -f bench/dem/batch_seconds.awk "$out/$e.log" | tail -n +2 | sed "s/^/$e,/"; done
} > "$out/cost_per_grain.csv.tmp"
mv "$out/cost_per_grain.csv.tmp" "$out/cost_per_grain.csv"
python3 - "$out/cost_per_grain.csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
edges = [0, 2000, 5000, 10000, 15000, 20000, 25000, 30000, 35000, 40000]
print("| N (batches ending in) | exact: s per batch | ms per grain | sleeping: s per batch | ms per grain | exact / sleeping |")
print("|---|---|---|---|---|---|")
for lo, hi in zip(edges, edges[1:]):
    cost = {}
    for e in ("exact", "sleep"):
        got = [r for r in rows if r["engine"] == e and lo < int(r["N"]) <= hi]
        if got:
            s = sum(float(r["seconds"]) for r in got)
            cost[e] = (s / len(got), 1000 * s / sum(int(r["grains"]) for r in got))
    if not cost:
        continue
    cell = lambda e: f"{cost[e][0]:.1f} | {cost[e][1]:.0f}" if e in cost else "- | -"
    ratio = f"{cost['exact'][1] / cost['sleep'][1]:.2f}" if len(cost) == 2 and cost["sleep"][1] > 0 else "-"
    print(f"| {lo + 1}-{hi} | {cell('exact')} | {cell('sleep')} | {ratio} |")
for e in ("exact", "sleep"):
    got = [r for r in rows if r["engine"] == e]
    if got:
        print(f"{e}: {len(got)} batches to N = {got[-1]['N']} in {sum(float(r['seconds']) for r in got):.0f} s")
PY
