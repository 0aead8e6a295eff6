#!/usr/bin/env python3
"""Two pours of the same scene batch by batch (two batches.csv): over the N both have in
[N0, N1], each run's mean of a quantity and the difference, with the standard error of the
difference from block means of B consecutive batches within each run (neighbouring batches of
one pile are correlated; blocks of 4 are about independent). The error is within-run only: the
seed-to-seed spread is not in it.
  bench/dem/compare_batches.py A.csv B.csv N0 N1 [B=4] [columns=kappa,theta_deg,sigma_b,sigma_v]"""
import csv
import math
import sys


def rows(path):
    with open(path) as f:
        return {int(r["N"]): r for r in csv.DictReader(f)}


def block_se(xs, b):
    blocks = [sum(xs[k:k + b]) / b for k in range(0, len(xs) - b + 1, b)]
    if len(blocks) < 2:
        return float("nan")
    m = sum(blocks) / len(blocks)
    return math.sqrt(sum((x - m) ** 2 for x in blocks) / (len(blocks) - 1) / len(blocks))


def main(argv):
    if len(argv) < 5:
        sys.exit(__doc__)
    a, b = rows(argv[1]), rows(argv[2])
    n0, n1 = int(argv[3]), int(argv[4])
    block, cols = 4, ["kappa", "theta_deg", "sigma_b", "sigma_v"]
    for extra in argv[5:]:
        key, _, value = extra.partition("=")
        if key == "B":
            block = int(value)
        elif key == "columns":
            cols = value.split(",")
        else:
            sys.exit(f"compare_batches.py: unknown argument '{extra}' (B=, columns=)")
    ns = sorted(n for n in a if n in b and n0 <= n <= n1)
    if len(ns) < 2 * block:
        sys.exit(f"compare_batches.py: only {len(ns)} batches in both runs with N in [{n0}, {n1}]")
    print(f"N = {ns[0]}-{ns[-1]}, {len(ns)} batches in both; +- from blocks of {block}")
    print("column,mean_a,se_a,mean_b,se_b,b_minus_a,se_diff")
    for c in cols:
        for r in (a, b):
            if c not in r[ns[0]]:
                sys.exit(f"compare_batches.py: no column '{c}'")
        xa = [float(a[n][c]) for n in ns]
        xb = [float(b[n][c]) for n in ns]
        sa, sb = block_se(xa, block), block_se(xb, block)
        ma, mb = sum(xa) / len(xa), sum(xb) / len(xb)
        print(f"{c},{ma:.4f},{sa:.4f},{mb:.4f},{sb:.4f},{mb - ma:+.4f},{math.hypot(sa, sb):.4f}")


if __name__ == "__main__":
    main(sys.argv)
