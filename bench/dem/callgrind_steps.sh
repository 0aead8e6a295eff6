#!/usr/bin/env bash
# Instructions per particle-step of hscell on a settled pile, counted by callgrind (repeatable on
# a noisy machine, unlike seconds), with the functions that take them.
# Usage: bench/dem/callgrind_steps.sh N [STEPS] [SKIN]
set -euo pipefail
cd "$(dirname "$0")/../.."
N=${1:?usage: callgrind_steps.sh N [STEPS] [SKIN]}
STEPS=${2:-50}
SKIN=${3:-0.3}
HSCELL=${HSCELL:-$PWD/build/cli/hscell}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
bench/dem/pile_scene.sh "$N" "$SKIN" 0 > "$work/setup.toml"
bench/dem/pile_scene.sh "$N" "$SKIN" "$STEPS" > "$work/run.toml"
sed -i 's/^duration = 0.0$/duration = 0.002/' "$work/setup.toml"
count() {
  OMP_NUM_THREADS=1 valgrind --tool=callgrind --callgrind-out-file="$work/cg.$1" "$HSCELL" run "$work/$1.toml" \
    --out "$work/o_$1" --threads 1 --quiet > /dev/null 2> "$work/vg.$1"
  grep -E "Collected : [0-9]+" "$work/vg.$1" | awk '{print $4}'
}
a=$(count setup)
b=$(count run)
atoms=$(awk '/ atoms$/ {print $1; exit}' "bench/piles/pile_$N.data")
python3 -c "print(f'instructions per particle-step: {($b - $a) / (($STEPS - 1) * $atoms):.0f}  (N = $atoms, {$STEPS - 1} steps, skin $SKIN)')"
callgrind_annotate "$work/cg.run" 2>/dev/null | sed -n '/^Ir/,$p' | head -14
