#!/bin/bash
# Runs a campaign on a Slurm cluster: one array task per case not yet done, then a job that
# gathers the tables, fits, models and draws the figures once the array is over.
#   scripts/slurm-campaign.sh campaigns/study.toml full /scratch/$USER/study-full [sbatch options...]
# The output folder must be on a file system every node sees. Rerunning it submits only the
# cases that are not done (failed or never run).
set -euo pipefail
if [ $# -lt 3 ]; then
  echo "usage: $0 CAMPAIGN.toml SCALE OUTDIR [sbatch options...]" >&2
  exit 2
fi
campaign=$1 scale=$2 out=$3
shift 3
hscell=${HSCELL:-$(command -v hscell || echo "$(dirname "$0")/../build/cli/hscell")}
"$hscell" campaign "$campaign" --scale "$scale" --out "$out" --emit-slurm
n=$(wc -l < "$out/slurm/cases.txt")
if [ "$n" -eq 0 ]; then
  echo "every case is done; gathering only"
  exec sbatch "$@" "$out/slurm/gather.sbatch"
fi
jid=$(sbatch --parsable "$@" "$out/slurm/cases.sbatch")
echo "submitted array job $jid ($n cases)"
sbatch --dependency=afterany:"$jid" "$@" "$out/slurm/gather.sbatch"
