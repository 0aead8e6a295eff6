#!/usr/bin/env python3
"""Writes bench/piles/pile_<N*k>.data: k copies of the settled pile_<N>.data side by side along
x (copy c shifted by c * (the pile's length + 5)), for measuring how memory and time per grain
grow with N beyond the piles a pour can make in a session. Only the first copy leans on the
spacer; the others are free-standing heaps, so use the result for a few hundred steps (kernel
benchmark), not as a physical pile.  Usage: bench/dem/tile_pile.py N k"""
import sys
from pathlib import Path

n, k = int(sys.argv[1]), int(sys.argv[2])
src = Path(__file__).resolve().parents[2] / "bench" / "piles" / f"pile_{n}.data"
lines = src.read_text().splitlines()
atoms_at = next(i for i, l in enumerate(lines) if l.startswith("Atoms"))
vel_at = next((i for i, l in enumerate(lines) if l.startswith("Velocities")), len(lines))
atoms = [l.split() for l in lines[atoms_at + 1:vel_at] if l.strip()]
vels = [l.split() for l in lines[vel_at + 1:] if l.strip()]
count = len(atoms)
length = max(float(a[4]) for a in atoms) + 5.0
out = [lines[0] + f" (tiled {k} times by bench/dem/tile_pile.py)", "", f"{count * k} atoms", "2 atom types", ""]
for l in lines[1:atoms_at]:
    if "xlo xhi" in l:
        lo, hi = l.split()[:2]
        out.append(f"{lo} {float(hi) + (k - 1) * length} xlo xhi")
    elif l.strip() and "atoms" not in l and "atom types" not in l:
        out.append(l)
out += ["", "Atoms # sphere", ""]
for c in range(k):
    for a in atoms:
        b = list(a)
        b[0] = str(int(a[0]) + c * count)
        b[4] = repr(float(a[4]) + c * length)
        out.append(" ".join(b))
if vels:
    out += ["", "Velocities", ""]
    for c in range(k):
        for v in vels:
            out.append(" ".join([str(int(v[0]) + c * count)] + v[1:]))
dst = src.with_name(f"pile_{n * k}.data")
dst.write_text("\n".join(out) + "\n")
print(dst)
