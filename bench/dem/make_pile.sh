#!/usr/bin/env bash
# Makes a settled pile of the study's base scene (w = 6, mu_p = mu_w = 0.5, rough bottom) by a
# pour in ten batches, and keeps its final state as bench/piles/pile_N.data (LAMMPS data file,
# which the benchmarks and `particles.from` read). Usage: bench/dem/make_pile.sh N [threads]
set -euo pipefail
cd "$(dirname "$0")/../.."
N=${1:?usage: make_pile.sh N [threads]}
THREADS=${2:-1}
HSCELL=${HSCELL:-build/cli/hscell}
mkdir -p bench/piles
out=bench/piles/pour_$N
# Batch of N/10 from a box long enough that a batch is a few layers deep; a cell sized for the pile.
batch=$(( N / 10 ))
box=$(python3 -c "print(max(8, round(($batch * 0.5236 / 0.25 / 6 / 12) ** 1 , 1)))")
length=$(python3 -c "import math; print(round(1.4 * math.sqrt(2 * $N * 0.5236 / (0.55 * 6) / 0.47) + 10))")
height=$(python3 -c "print(round(0.6 * $length + 10))")
"$HSCELL" run scenes/study_w6.toml --out "$out" --threads "$THREADS" \
  --set pour.grains="$N" --set pour.batch="$batch" --set pour.box_length="$box" \
  --set cell.length="$length" --set cell.height="$height"
cp "$out/final.data" "bench/piles/pile_$N.data"
echo "bench/piles/pile_$N.data"
