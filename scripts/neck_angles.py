#!/usr/bin/python3
"""Where an SPH ring necks: the angles of the largest plastic strain around the circumference.

usage: neck_angles.py RUN_DIR [--snapshot N] [--count K] [--sector DEG]

Reads the snapshot N (default: the last) of an SPH ring run, bins the steel particles by their
current angle about the ring's axis into sectors of `sector` degrees (default 5), and prints
the K (default 8) sectors of largest mean plastic strain that are local maxima at least 3
sectors from a larger one, with their failed fraction (D >= 0.999). A ring that has necked
but not yet separated (the total-Lagrangian SPH ring at 120 us, docs/imperfection.md) shows its
necks here where fragments.csv has none; compare the angles with crack_match.py's cracks.
"""
import argparse
import glob
import os

import h5py
import numpy as np


def neck_angles(snapshot, count=8, sector=5.0):
    """[(angle_deg, mean eps_p, failed fraction, particles)] of the K largest local maxima."""
    with h5py.File(snapshot) as f:
        steel = f["material"][:] == 0
        x = f["position"][:][steel]
        eps = f["plastic_strain"][:][steel]
        failed = f["damage"][:][steel] >= 0.999
        time = float(f.attrs["time"])
    theta = np.degrees(np.arctan2(x[:, 1], x[:, 0])) % 360.0
    n = int(round(360.0 / sector))
    k = np.minimum((theta / sector).astype(int), n - 1)
    counts = np.bincount(k, minlength=n)
    mean = np.bincount(k, eps, n) / np.maximum(counts, 1)
    broken = np.bincount(k, failed.astype(float), n) / np.maximum(counts, 1)
    chosen = []
    for i in np.argsort(-mean):
        if all(min(abs(i - j), n - abs(i - j)) >= 3 for j in chosen):
            chosen.append(i)
        if len(chosen) == count:
            break
    rows = [((i + 0.5) * sector, mean[i], broken[i], counts[i]) for i in chosen]
    return time, sorted(rows)


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run")
    ap.add_argument("--snapshot", type=int)
    ap.add_argument("--count", type=int, default=8)
    ap.add_argument("--sector", type=float, default=5.0)
    a = ap.parse_args()
    files = sorted(glob.glob(os.path.join(a.run, "snapshots", "snapshot_*.h5")))
    if not files:
        raise SystemExit(f"neck_angles: no snapshots in {a.run}/snapshots")
    path = files[-1] if a.snapshot is None else os.path.join(
        a.run, "snapshots", f"snapshot_{a.snapshot:05d}.h5")
    time, rows = neck_angles(path, a.count, a.sector)
    print(f"{a.run} at {time * 1e6:.1f} us: necks (largest mean plastic strain per "
          f"{a.sector:g}-degree sector)")
    for angle, eps, broken, particles in rows:
        print(f"  {angle:6.1f} deg  eps_p {eps:.2f}  failed {broken:.2f}  ({particles} particles)")


if __name__ == "__main__":
    main()
