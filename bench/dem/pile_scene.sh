#!/usr/bin/env bash
# Prints a free-run scene of a settled pile in the study's cell (four planar walls). PILE is a
# LAMMPS data file (atom_style sphere, e.g. bench/piles/plain_N.data of make_plain_pile.sh), or
# a number N for bench/piles/pile_N.data (make_pile.sh). Usage: bench/dem/pile_scene.sh PILE SKIN STEPS
set -euo pipefail
PILE=$1 SKIN=$2 STEPS=$3
root=$(cd "$(dirname "$0")/../.." && pwd)
if [[ "$PILE" =~ ^[0-9]+$ ]]; then
  pile=$root/bench/piles/pile_$PILE.data
  [ -f "$pile" ] || { echo "no $pile: run bench/dem/make_pile.sh $PILE" >&2; exit 2; }
else
  pile=$(realpath "$PILE")
  [ -f "$pile" ] || { echo "no pile file $PILE" >&2; exit 2; }
fi
cat <<TOML
protocol = "free"
[run]
skin = $SKIN
duration = $(python3 -c "print($STEPS * 0.002)")
[particles]
from = "$pile"
[[plane]]
name = "bottom"
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]
[[plane]]
name = "front"
point = [0.0, 0.0, 0.0]
normal = [0.0, 1.0, 0.0]
[[plane]]
name = "rear"
point = [0.0, 6.0, 0.0]
normal = [0.0, -1.0, 0.0]
[[plane]]
name = "spacer"
point = [0.0, 0.0, 0.0]
normal = [1.0, 0.0, 0.0]
TOML
