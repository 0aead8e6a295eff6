#!/usr/bin/env bash
# The same pour in hscell and in LAMMPS over several seeds: `hscell run` and the input
# `hscell export-lammps --pour` writes (run by lmp, measured by `export-lammps --measure`), one
# thread each, side by side. Prints each seed's final kappa, kappa_fit and theta in both codes,
# then the means, their standard errors and Welch's t of the difference (|t| < 2: no difference
# seen at this number of seeds), and the wall time of each code.
# Usage: bench/dem/compare_lammps_pour.sh SCENE SEEDS [--set key=value ...]
#   e.g. bench/dem/compare_lammps_pour.sh scenes/study_w6.toml 4 --set pour.grains=3000 --set pour.release=box
set -euo pipefail
cd "$(dirname "$0")/../.."
SCENE=${1:?usage: compare_lammps_pour.sh SCENE SEEDS [--set key=value ...]}
SEEDS=${2:?usage: compare_lammps_pour.sh SCENE SEEDS [--set key=value ...]}
shift 2
HSCELL=${HSCELL:-$PWD/build/cli/hscell}
work=${WORK:-$(mktemp -d)}
mkdir -p "$work"
echo "work folder: $work" >&2
for seed in $(seq 1 "$SEEDS"); do
  set_seed=(--set "run.seed=$seed")
  (
    t0=$(date +%s%N)
    OMP_NUM_THREADS=1 "$HSCELL" run "$SCENE" "$@" "${set_seed[@]}" --threads 1 --quiet --out "$work/h$seed" > "$work/h$seed.log" 2>&1
    echo "$(( ($(date +%s%N) - t0) / 1000000 ))" > "$work/h$seed.ms"
  ) &
  (
    "$HSCELL" export-lammps "$SCENE" --pour "$@" "${set_seed[@]}" --out "$work/l$seed" > /dev/null
    t0=$(date +%s%N)
    (cd "$work/l$seed" && OMP_NUM_THREADS=1 lmp -in in.lmp -log log.lammps -screen none -nocite > /dev/null)
    echo "$(( ($(date +%s%N) - t0) / 1000000 ))" > "$work/l$seed.ms"
    "$HSCELL" export-lammps "$SCENE" "$@" "${set_seed[@]}" --measure "$work/l$seed" > /dev/null
  ) &
  wait
done
python3 - "$work" "$SEEDS" <<'PY'
import csv, math, sys
work, seeds = sys.argv[1], int(sys.argv[2])
def last(path):
    rows = list(csv.DictReader(open(path)))
    return {k: float(v) for k, v in rows[-1].items()}
qs = ["kappa", "kappa_fit", "theta_deg", "sigma_b", "N"]
h = [last(f"{work}/h{s}/batches.csv") for s in range(1, seeds + 1)]
l = [last(f"{work}/l{s}/batches.csv") for s in range(1, seeds + 1)]
print("seed " + " ".join(f"{'hscell ' + q:>16} {'lammps ' + q:>16}" for q in qs))
for s in range(seeds):
    print(f"{s + 1:4d} " + " ".join(f"{h[s][q]:16.4f} {l[s][q]:16.4f}" for q in qs))
def stats(v):
    m = sum(v) / len(v)
    var = sum((x - m) ** 2 for x in v) / (len(v) - 1) if len(v) > 1 else float("nan")
    return m, var
for q in qs[:-1]:
    (mh, vh), (ml, vl) = stats([r[q] for r in h]), stats([r[q] for r in l])
    se = math.sqrt(vh / seeds + vl / seeds)
    print(f"{q:10s} hscell {mh:.4f} +- {math.sqrt(vh / seeds):.4f}  lammps {ml:.4f} +- {math.sqrt(vl / seeds):.4f}  "
          f"Welch t = {(mh - ml) / se if se > 0 else float('nan'):+.2f}")
th = [float(open(f"{work}/h{s}.ms").read()) / 1000 for s in range(1, seeds + 1)]
tl = [float(open(f"{work}/l{s}.ms").read()) / 1000 for s in range(1, seeds + 1)]
print(f"wall time per pour (side by side, one thread each): hscell {sum(th) / seeds:.0f} s, lammps {sum(tl) / seeds:.0f} s")
PY
