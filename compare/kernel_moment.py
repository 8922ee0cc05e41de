#!/usr/bin/env python3
"""The steel's uncorrected kernel moment M = sum_b V_b (x_b - x_a) (x) grad_a W_ab in (r, theta,
z) per axial layer from the top face (mid-wall particles), and what it does to an isochoric
expansion: Eq. 1's divergence of the flow D = rate (-1/2, 1, -1/2) in (r, theta, z) reads
tr(D M) = rate (M_tt - M_rr / 2 - M_zz / 2), 0 for an exact sum (docs/sph.md, "The end faces").

    /usr/bin/python3 compare/kernel_moment.py RUN [--time US] [--layers 4]

RUN is an SPH ring run (snapshots/, summary.json); the steel's same-material neighbours within
2 h, cubic spline, h = 1.2 (m / rho)^(1/3) (the rings' smoothing length factor and variable h),
m the ring mass over its particles (the layouts' equal masses), intact particles only, at the
snapshot nearest --time (default 0).
"""
import json
import argparse
import glob
from pathlib import Path

import h5py
import numpy as np
from scipy.spatial import cKDTree

STEEL = 0


def cubic_spline_derivative(r, h):
    """dW/dr of the 3D cubic spline [1/m^4]."""
    q = r / h
    sigma = 1.0 / (np.pi * h**3)
    return sigma / h * np.where(q < 1, -3 * q + 2.25 * q * q,
                                np.where(q < 2, -0.75 * (2 - q) ** 2, 0.0))


def main():
    a = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    a.add_argument("run")
    a.add_argument("--time", type=float, default=0.0, help="us")
    a.add_argument("--layers", type=int, default=4)
    args = a.parse_args()
    files = sorted(glob.glob(str(Path(args.run) / "snapshots" / "snapshot_*.h5")))
    stamps = {f: float(h5py.File(f, "r").attrs["time"]) * 1e6 for f in files}
    with h5py.File(min(stamps, key=lambda f: abs(stamps[f] - args.time)), "r") as s:
        keep = (s["material"][...] == STEEL) & (s["damage"][...] < 0.999)
        x = s["position"][...][keep]
        ring_mass = json.loads((Path(args.run) / "summary.json").read_text())["ring_mass_kg"]
        mass = ring_mass / np.count_nonzero(s["material"][...] == STEEL)
        volume = mass / s["density"][...][keep]
        h = 1.2 * volume ** (1 / 3)
        time = float(s.attrs["time"]) * 1e6
    tree = cKDTree(x)
    r = np.hypot(x[:, 0], x[:, 1])
    inner, outer = np.percentile(r, [35, 65])
    dz = np.median(volume) ** (1 / 3)
    top = x[:, 2].max()
    print(f"{args.run}, t = {time:.1f} us: median M over mid-wall particles of each axial layer")
    print("| layer from the top | particles | M_rr | M_tt | M_zz | tr(D M) / rate |")
    print("|---:|---:|---:|---:|---:|---:|")
    for layer in range(args.layers):
        chosen = np.flatnonzero((np.abs(x[:, 2] - (top - layer * dz)) < 0.3 * dz)
                                & (r > inner) & (r < outer))
        moments = []
        for p in chosen:
            near = [b for b in tree.query_ball_point(x[p], 2 * h.max()) if b != p]
            x_ab = x[p] - x[near]
            dist = np.linalg.norm(x_ab, axis=1)
            factor = cubic_spline_derivative(dist, 0.5 * (h[p] + h[near])) / dist
            m = -np.einsum("k,ki,kj->ij", volume[near] * factor, x_ab, x_ab)
            t = np.arctan2(x[p, 1], x[p, 0])
            rot = np.array([[np.cos(t), np.sin(t), 0], [-np.sin(t), np.cos(t), 0], [0, 0, 1]])
            mc = rot @ m @ rot.T
            moments.append((mc[0, 0], mc[1, 1], mc[2, 2]))
        mrr, mtt, mzz = np.median(np.array(moments), axis=0)
        print(f"| {layer} | {chosen.size} | {mrr:.3f} | {mtt:.3f} | {mzz:.3f} | "
              f"{mtt - 0.5 * mrr - 0.5 * mzz:+.3f} |")


if __name__ == "__main__":
    main()
