#!/usr/bin/env bash
# The flight group's cost in accuracy: the base scene poured to N = 3000 with run.flight_group
# off and on, for seeds 1..SEEDS and both releases, one thread each; one line per pour:
# seed release flight_group wall_s kappa kappa_fit theta_deg neighbor_builds balance_residual
# (a pour stopped by the watchdog prints nothing). Usage: bench/dem/flight_group_seeds.sh [SEEDS]
set -euo pipefail
cd "$(dirname "$0")/../.."
SEEDS=${1:-8}
HSCELL=${HSCELL:-$PWD/build/cli/hscell}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for seed in $(seq "$SEEDS"); do for rel in follow box; do for fg in false true; do
  "$HSCELL" run scenes/study_w6.toml --set pour.grains=3000 --set pour.release=$rel --set run.seed=$seed \
      --set run.flight_group=$fg --threads 1 --quiet --out "$work/p" > /dev/null 2>&1 || { rm -rf "$work/p"; continue; }
  python3 - "$work/p/summary.json" "$seed $rel $fg" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
print(sys.argv[2], round(d['wall_time_s'], 2), d['kappa'], d['kappa_fit'], d['theta_deg'], d['neighbor_builds'], d['balance_residual'])
PY
  rm -rf "$work/p"
done; done; done
