#!/usr/bin/env bash
# Prints a free-run scene of the settled pile bench/piles/pile_N.data in the study's cell (four
# planar walls). Usage: bench/dem/pile_scene.sh N SKIN STEPS
set -euo pipefail
N=$1 SKIN=$2 STEPS=$3
pile=$(cd "$(dirname "$0")/../.." && pwd)/bench/piles/pile_$N.data
[ -f "$pile" ] || { echo "no $pile: run bench/dem/make_pile.sh $N" >&2; exit 2; }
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
