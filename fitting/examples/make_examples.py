#!/usr/bin/env python3
"""Writes the SYNTHETIC example tables of fitting/README.md (not simulation output).

batches.csv has the columns of `hscell run`'s batches.csv; sigma_b follows Janssen's law in
sqrt(N) plus Gaussian noise, the other columns are plausible fillers shaped like a pour at w = 6.
theta_w.csv has the columns of a campaign table over cell.w: theta_deg from Courrech du Pont's
law (theta_inf = 21.5 deg, B = 1.5) plus Gaussian noise of 0.3 deg, and theta_deg_err = 0.3.
"""
import math
import random

rng = random.Random(20240611)
w = 6.0

cols = ("batch,N,t,F_b,F_v_front,F_v_rear,F_v,F_s,L,H,theta_deg,sigma_b,sigma_v,sigma_s,kappa,"
        "ke_per_grain,weight,wall_friction_z").split(",")
with open("batches.csv", "w") as f:
    f.write(",".join(cols) + "\n")
    for b in range(1, 41):
        N = 500 * b
        L = 1.9 * math.sqrt(N)
        H = 0.42 * L
        theta = 23.0 + rng.gauss(0.0, 0.4)
        sigma_b = 3.2 * (1.0 - math.exp(-math.sqrt(N) / 28.0)) + rng.gauss(0.0, 0.03)
        F_b = sigma_b * L * w
        kappa = 0.51 + rng.gauss(0.0, 0.01)
        sigma_v = kappa * sigma_b
        F_v = sigma_v * L * H / 2.0
        sigma_s = 0.8 * sigma_b
        F_s = sigma_s * H * w
        weight = float(N)
        row = [b, N, 60.0 * b, F_b, F_v * 1.01, F_v * 0.99, F_v, F_s, L, H, theta, sigma_b, sigma_v, sigma_s,
               kappa, 1e-7, weight, weight - F_b]
        f.write(",".join(repr(round(v, 6)) if isinstance(v, float) else str(v) for v in row) + "\n")

deg = math.pi / 180.0
def courrech(wc, theta_inf, B):
    t = B / wc
    g = 1.0 + math.expm1(-t) / t
    return (math.atan(g) + math.asin(math.sin(theta_inf * deg) / math.sqrt(1.0 + g * g))) / deg

with open("theta_w.csv", "w") as f:
    f.write("cell.w,theta_deg,theta_deg_err\n")
    for wc in (4, 5, 6, 8, 10, 12, 14, 16, 18):
        f.write(f"{wc},{courrech(wc, 21.5, 1.5) + rng.gauss(0.0, 0.3):.4f},0.3\n")
