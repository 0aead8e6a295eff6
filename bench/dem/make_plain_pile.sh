#!/usr/bin/env bash
# A plain pile, settled by LAMMPS itself: no fixed grains, a flat bottom, the front and rear walls
# w = 6 apart and the spacer at x = 0 (the four planar walls of bench/dem/pile_scene.sh). About N
# grains (whole layers) start on a simple cubic lattice of spacing 1.1 d in a column 60 d wide
# at the spacer, jittered and with random velocities; the column collapses into a heap under
# the study's Table 1 law (gran/hooke/history, the same for the walls). Grains still rolling
# away over the flat plate after 60 tau (speed above 0.05) are deleted twice, as a LAMMPS pour
# deletes its rollers, and the rest settles 10 tau more. Written as bench/piles/plain_N.data:
# the baseline pile of bench/dem/compare_lammps.sh, which no hscell code has touched.
# Usage: bench/dem/make_plain_pile.sh N [SEED]
set -euo pipefail
cd "$(dirname "$0")/../.."
N=${1:?usage: make_plain_pile.sh N [SEED]}
SEED=${2:-4711}
mkdir -p bench/piles
out=$PWD/bench/piles/plain_$N.data
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# 55 x 5 lattice sites per layer in the column (60 d wide: a heap no taller than the study's
# piles, whose deepest contacts overlap by less than the 5% a scene accepts); as many layers as N needs.
layers=$(( (N + 274) / 275 ))
ztop=$(python3 -c "print(($layers - 1) * 1.1 + 0.05)")
zbox=$(python3 -c "print(0.5 + $layers * 1.1 + 5)")
law="2000 571.42857142857144 50 50 0.5 1"
cat > "$work/in.plain" <<LMP
units lj
atom_style sphere
dimension 3
boundary f f f
comm_modify vel yes
region box block -1 240 -1 7 -1 $zbox
create_box 1 box
# sc lattice of spacing 1.1: reduced density 1/1.1^3
lattice sc 0.75131480090157776 origin 0 0 0
region column block -0.05 59.45 -0.05 4.45 -0.05 $ztop units box
create_atoms 1 region column
displace_atoms all move 0.5 0.5 0.5 units box
set type 1 diameter 1.0
set type 1 density 1.9098593171027443
displace_atoms all random 0.05 0.05 0.05 $SEED units box
velocity all create 0.1 $((SEED + 1)) dist gaussian
pair_style gran/hooke/history $law
pair_coeff * *
neighbor 0.3 bin
neigh_modify delay 0 every 1 check yes
timestep 0.002
fix integrate all nve/sphere
fix gravity all gravity 1.0 vector 0 0 -1
fix bottom all wall/gran hooke/history $law zplane 0 NULL
fix sides all wall/gran hooke/history $law yplane 0 6
fix spacer all wall/gran hooke/history $law xplane 0 NULL
thermo_modify lost ignore
thermo 5000
run 30000
variable fast atom "vx*vx+vy*vy+vz*vz > 0.0025"
group fast variable fast
delete_atoms group fast
run 10000
group fast variable fast
delete_atoms group fast
run 5000
write_data plain.data
LMP
(cd "$work" && OMP_NUM_THREADS=1 lmp -in in.plain -log log.lammps -screen none -nocite > /dev/null)
grep -E "^Created|^Deleted" "$work/log.lammps" >&2
cp "$work/plain.data" "$out.tmp" && mv "$out.tmp" "$out"
echo "$out: $(awk '/ atoms$/ {print $1; exit}' "$out") grains" >&2
