#!/usr/bin/env python3
# Writes this synthetic stand-in for a DEM run folder (see README.md): an analytic Janssen heap
# in the contract's format. Rerun from this folder to regenerate; the tests assume its formulas.
import json, math

w, mu, th, phi, k = 6.0, 0.5, 24.0, 0.58, 0.55
rho = phi * 6 / math.pi
t = math.tan(math.radians(th))
l = w / (2 * k * mu)
cols = ("batch,N,t,F_b,F_v_front,F_v_rear,F_v,F_s,L,H,theta_deg,sigma_b,sigma_v,sigma_s,kappa,"
        "ke_per_grain,weight,wall_friction_z")
rows = []
for b in range(0, 21):
    N = 2000 * b
    if N == 0:
        rows.append([b, 0, 0.0] + [0.0] * 15)
        continue
    H = math.sqrt(2 * N * t / (rho * w)); L = H / t
    I1 = rho * l * (H + l * math.expm1(-H / l))                        # int_0^H sigma
    I2 = rho * l * (H * H / 2 - l * H - l * l * math.expm1(-H / l))    # int_0^H int_0^h sigma
    wobble = 1 + 0.03 * math.sin(1.7 * b)
    Fb = w * I1 / t * wobble; Fv = k * I2 / t; Fs = w * k * I1 * (1.1 - 0.004 * b)
    sb = Fb / (L * w); sv = 2 * Fv / (L * H); ss = Fs / (H * w)
    rows.append([b, N, 50.0 * b, Fb, Fv * 1.01, Fv * 0.99, Fv, Fs, L, H, th + 0.3 * math.sin(b),
                 sb, sv, ss, sv / sb, 1e-9, N, N - Fb])
with open("batches.csv", "w") as f:
    f.write(cols + "\n")
    for r in rows:
        f.write(",".join(str(x) if isinstance(x, int) else repr(float(x)) for x in r) + "\n")
last = dict(zip(cols.split(","), rows[-1]))
last.update({"theta_deg": th, "packing_fraction": phi, "w": 99.0, "mu_w": 99.0, "steps": 1000,
             "grains_lost": 0})
with open("summary.json", "w") as f:
    json.dump(last, f, indent=2)
with open("scene.toml", "w") as f:
    f.write("# synthetic fixture in the format of hscell run --out (see README.md)\n"
            "[cell]\nw = 6.0\nlength = 400.0\n\n[wall]\nmu = 0.5\n\n[contact]\nmu = 0.5\n")
