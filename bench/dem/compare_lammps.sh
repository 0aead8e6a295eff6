#!/usr/bin/env bash
# Side by side with LAMMPS on the same settled pile, in the same run: PILE (a LAMMPS data file of
# any pile, e.g. bench/piles/plain_N.data of make_plain_pile.sh, or a number N for our poured
# bench/piles/pile_N.data) stepped STEPS steps by hscell (free protocol, four planar walls) and
# by lmp (the input hscell export-lammps writes: gran/hooke/history, four wall/gran, nve/sphere;
# fixed grains frozen and their own pairs excluded from the list), for each skin, the two codes
# alternating ROUNDS times (default 2) so that both see the same load. Prints ns per
# particle-step of each code and the ratio LAMMPS / hscell.
# Usage: bench/dem/compare_lammps.sh PILE [STEPS] [SKINS...]
set -euo pipefail
cd "$(dirname "$0")/../.."
N=${1:?usage: compare_lammps.sh PILE [STEPS] [SKINS...]}
ROUNDS=${ROUNDS:-2}
STEPS=${2:-2000}
shift 2 || shift $#
SKINS=("${@:-0.3}")
[ ${#SKINS[@]} -gt 0 ] || SKINS=(0.3)
HSCELL=${HSCELL:-$PWD/build/cli/hscell}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
printf "%-24s %-6s %14s %14s %8s\n" pile skin "hscell ns/ps" "lammps ns/ps" ratio
for skin in "${SKINS[@]}"; do
for round in $(seq "$ROUNDS"); do
  bench/dem/pile_scene.sh "$N" "$skin" "$STEPS" > "$work/pile.toml"
  rm -rf "$work/h" "$work/l"
  "$HSCELL" run "$work/pile.toml" --out "$work/h" --threads 1 --quiet > /dev/null
  ours=$(python3 -c "import json; print(json.load(open('$work/h/summary.json'))['ns_per_particle_step'])")
  "$HSCELL" export-lammps "$work/pile.toml" --out "$work/l" --steps "$STEPS" > /dev/null
  (cd "$work/l" && OMP_NUM_THREADS=1 lmp -in in.lmp -log log.lammps -screen none -nocite > /dev/null)
  theirs=$(python3 - "$work/l/log.lammps" <<'PY'
import re, sys
m = re.search(r"Loop time of ([0-9.eE+-]+) on 1 procs for (\d+) steps with (\d+) atoms", open(sys.argv[1]).read())
t, s, n = float(m.group(1)), int(m.group(2)), int(m.group(3))
print(1e9 * t / (s * n))
PY
)
  printf "%-24s %-6s %14.1f %14.1f %8.2f\n" "$(basename "$N")" "$skin" "$ours" "$theirs" "$(python3 -c "print($theirs / $ours)")"
done
done
