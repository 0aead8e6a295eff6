#!/usr/bin/env bash
# The long version of tests/reliability/test_stability.cpp: the settled pile bench/piles/pile_N.data
# (bench/dem/make_pile.sh N) stepped for 4 time units at each dt, from the study's 0.002 to past
# the limit the scene validation enforces. Prints one row per dt: how the run ended (exit code
# and the watchdog's or the validation's reason) and, when it ran to the end, the kinetic energy
# per grain and the wall forces, to be held against the first row (a pile at rest stays so).
#   bench/dem/stability_sweep.sh [N] [dt ...]
set -uo pipefail
cd "$(dirname "$0")/../.."
N=${1:-3000}
shift || true
dts=("$@")
[ ${#dts[@]} -gt 0 ] || dts=(0.002 0.003 0.0035 0.004 0.006 0.01 0.013 0.016 0.021 0.0216)
HSCELL=${HSCELL:-build/cli/hscell}
work=$(mktemp -d "${TMPDIR:-/tmp}/hscell-stability.XXXXXX")
trap 'rm -rf "$work"' EXIT
bench/dem/pile_scene.sh "$N" 0.3 1000 >"$work/pile.toml" || exit 2
echo "| dt | outcome | KE per grain | F_front | F_rear | F_spacer |"
echo "|---|---|---|---|---|---|"
for dt in "${dts[@]}"; do
  out="$work/run_$dt"
  "$HSCELL" run "$work/pile.toml" --set run.dt="$dt" --set run.duration=4.0 --out "$out" --quiet >"$work/log" 2>&1
  rc=$?
  if [ $rc -eq 0 ]; then
    python3 - "$out/summary.json" "$dt" <<'PY'
import json, sys
d = json.load(open(sys.argv[1])); w = d["walls"]
print("| %s | ran to the end | %.2e | %.1f | %.1f | %.1f |" % (sys.argv[2], d["ke_per_grain"], w["front"]["normal"][1],
      -w["rear"]["normal"][1], w["spacer"]["normal"][0]))
PY
  else
    why=$(grep -v "warning" "$work/log" | grep -oE "watchdog: .*|error: run.dt: .*" | head -1 | cut -c1-100)
    echo "| $dt | exit $rc: ${why:-see log} | | | | |"
  fi
done
