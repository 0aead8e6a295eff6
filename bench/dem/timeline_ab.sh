#!/usr/bin/env bash
# Two builds of bench_dem_sleep_timeline on the same stretch of the same pour, in turn, ROUNDS
# times (this machine's speed drifts by tens of percent between minutes: alternating puts both
# in the same minutes). Each run's CSV goes to OUT/{a,b}_RUN.csv; the table is OUT/cost.csv (one
# row per run, bench/dem/timeline_cost.awk's columns and the run's wall seconds, which include
# what the stages do not: loading the pile, the pour's looks at it and its measurement), and the
# median of the rounds' ratios a/b of stage time per non-frozen grain per tau is printed.
#   bench/dem/timeline_ab.sh A_BINARY B_BINARY ROUNDS OUT SCENE.toml key=value ... until=T
set -euo pipefail
[ $# -ge 5 ] || { echo "usage: $0 A_BINARY B_BINARY ROUNDS OUT SCENE.toml [key=value ...] until=T" >&2; exit 2; }
a=$1 b=$2 rounds=$3 out=$4; shift 4
for x in "$a" "$b"; do [ -x "$x" ] || { echo "$0: $x is not an executable" >&2; exit 2; }; done
[[ "$rounds" =~ ^[1-9][0-9]*$ ]] || { echo "$0: ROUNDS must be a positive integer, not '$rounds'" >&2; exit 2; }
[[ " $* " == *" until="* ]] || { echo "$0: give until=T, the simulated time each run stops at" >&2; exit 2; }
here=$(dirname "$0")
mkdir -p "$out"
echo "run,binary,t_end,stage_s,nonfrozen_grain_tau,us_per_grain_tau,pair_s,neighbors_s,integrate_s,gather_s,walls_s,builds,wall_s" > "$out/cost.csv.tmp"
for r in $(seq 1 "$rounds"); do
  for side in a b; do
    bin=$a; [ $side = b ] && bin=$b
    t0=$(date +%s.%N)
    "$bin" "$@" > "$out/${side}_$r.csv.tmp" || { echo "$0: $bin failed (round $r)" >&2; exit 1; }
    t1=$(date +%s.%N)
    mv "$out/${side}_$r.csv.tmp" "$out/${side}_$r.csv"
    cost=$(awk -F, -f "$here/timeline_cost.awk" "$out/${side}_$r.csv")
    echo "$r,$side,$cost,$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.2f", b - a }')" >> "$out/cost.csv.tmp"
    tail -1 "$out/cost.csv.tmp" >&2
  done
done
mv "$out/cost.csv.tmp" "$out/cost.csv"
awk -F, 'NR > 1 { c[$1 "," $2] = $6 } END {
  n = 0; for (k in c) { split(k, p, ","); if (p[2] == "a") r[++n] = c[k] / c[p[1] ",b"] }
  for (i = 2; i <= n; ++i) for (j = i; j > 1 && r[j - 1] > r[j]; --j) { x = r[j]; r[j] = r[j - 1]; r[j - 1] = x }
  m = n % 2 ? r[(n + 1) / 2] : 0.5 * (r[n / 2] + r[n / 2 + 1])
  printf "a/b of us per non-frozen grain per tau: median %.3f over %d rounds (", m, n
  for (i = 1; i <= n; ++i) printf "%s%.3f", (i > 1 ? " " : ""), r[i]; print ")" }' "$out/cost.csv"
