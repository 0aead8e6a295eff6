#!/usr/bin/env bash
# Two threads against one on the plain piles, in the same minutes: ROUNDS rounds, each stepping
# every pile of PILES (default "3000 10000") on one thread and then on two, in each benchmark of
# BENCHES (default BM_PlainPileStep, the pile as LAMMPS left it; BM_PlainPileInSlabs and
# BM_PlainPileMorton sort it first), with the cost of a cache line between the two cores
# (bench_dem_core_to_core) measured before the first round and after the last, since the
# speed-up follows it (bench/README.md, "Two threads"). Writes OUT.csv (round, benchmark, pile,
# threads, ns per particle-step) and prints each round's speed-up and the median per benchmark
# and pile.
#   [BENCHES="..."] bench/dem/two_threads.sh ROUNDS OUT.csv [PILES]
set -euo pipefail
[ $# -ge 2 ] || { echo "usage: $0 ROUNDS OUT.csv [\"3000 10000\"]" >&2; exit 2; }
rounds=$1 out=$2 piles=${3:-3000 10000} benches=${BENCHES:-BM_PlainPileStep}
[[ "$rounds" =~ ^[1-9][0-9]*$ ]] || { echo "$0: ROUNDS must be a positive integer, not '$rounds'" >&2; exit 2; }
build=$(dirname "$0")/../../build/bench/dem
for x in bench_dem_kernel bench_dem_core_to_core; do
  [ -x "$build/$x" ] || { echo "$0: $build/$x is missing: build first (scripts/setup)" >&2; exit 2; }
done
core_to_core() { "$build/bench_dem_core_to_core" | sed 's/^/# /'; }
{
  core_to_core
  echo "round,benchmark,pile,threads,ns_per_particle_step"
  for r in $(seq 1 "$rounds"); do
    for b in $benches; do
      for n in $piles; do
        for t in 1 2; do
          line=$("$build/bench_dem_kernel" --benchmark_filter="^$b/N:$n/threads:$t/" 2>&1 | tail -1)
          ns=$(grep -oE 'ns_per_particle_step=[0-9.]+' <<< "$line" | cut -d= -f2) ||
            { echo "$0: no result of $b for the plain $n-grain pile on $t threads: $line" >&2; exit 1; }
          echo "$r,$b,$n,$t,$ns"
        done
      done
    done
  done
  core_to_core
} > "$out.tmp"
mv "$out.tmp" "$out"
awk -F, '!/^#/ && $1 != "round" { ns[$1 "," $2 "," $3 "," $4] = $5; seen[$2 "," $3] = 1; if ($1 > last) last = $1 }
  END {
    for (bn in seen) {
      k = 0
      for (r = 1; r <= last; ++r) s[++k] = ns[r "," bn ",1"] / ns[r "," bn ",2"]
      line = ""
      for (i = 1; i <= k; ++i) line = line sprintf("%s%.2f", i > 1 ? " " : "", s[i])
      for (i = 2; i <= k; ++i) for (j = i; j > 1 && s[j - 1] > s[j]; --j) { x = s[j]; s[j] = s[j - 1]; s[j - 1] = x }
      m = k % 2 ? s[(k + 1) / 2] : 0.5 * (s[k / 2] + s[k / 2 + 1])
      split(bn, p, ",")
      printf "%s, plain %s: two threads / one, median %.2f over %d rounds (%s)\n", p[1], p[2], m, k, line
    }
  }' "$out"
grep '^# round trip' "$out"
