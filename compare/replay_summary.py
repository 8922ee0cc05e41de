#!/usr/bin/python3
"""replay_summary.py: one markdown table of a scripts/replay-check.sh folder.

usage: replay_summary.py OUT_DIR [HOOP_FROM_S]   (out/replay_check/h<SIZE>_t<END>_<DAMAGE>)

Per ring and run (the SPH charge run is the reference): the mean radial velocity's relative L2
difference over the whole common history (not only to the first failure, as ringfrag-compare's
window), the velocity at the end, the first failure (SPH: first failed particle; FE: first
eroded element), the eroded elements and how many of them by inversion, the energy error, and the mean mid-wall hoop
stress from HOOP_FROM_S (default 15e-6 s: after the first waves across the wall) to the end.
"""
import json
import os
import sys

import numpy as np

FIXED_RUNS = [("charge", "SPH, charge"), ("sph", "SPH, replay"), ("fem", "FE, bore table"),
              ("fem_ends", "FE, bore and end tables"), ("fem_table", "FE, bore and end tables")]


def runs_of(base):
    """The runs of one ring folder: the fixed ones, then the FE replays fem_h<SIZE> by size."""
    runs = list(FIXED_RUNS[:2])
    sizes = sorted((f for f in os.listdir(base) if f.startswith("fem_h")),
                   key=lambda f: -float(f[5:]))
    runs += [(f, f"FE h={float(f[5:]) * 1e3:g} mm, replay") for f in sizes]
    return runs + FIXED_RUNS[2:]


def history(run):
    return np.genfromtxt(os.path.join(run, "history.csv"), delimiter=",", names=True)


def main():
    out = sys.argv[1]
    hoop_from = float(sys.argv[2]) if len(sys.argv) > 2 else 15e-6
    print("| ring | run | velocity L2 [%] | v(end) [m/s] | first failure [us] | eroded (by inversion) "
          f"| energy error [%] | mid-wall hoop from {hoop_from * 1e6:g} us [MPa] |")
    print("|---|---|---:|---:|---:|---:|---:|---:|")
    for ring in sorted(os.listdir(out)):
        base = os.path.join(out, ring)
        if not os.path.isdir(os.path.join(base, "charge")):
            continue
        reference = history(os.path.join(base, "charge"))
        t = reference["time_s"]
        v_ref = reference["ring_mean_radial_velocity_mps"]
        for folder, label in runs_of(base):
            run = os.path.join(base, folder)
            if not os.path.exists(os.path.join(run, "summary.json")):
                continue
            h = history(run)
            s = json.loads(open(os.path.join(run, "summary.json")).read())
            keep = t <= h["time_s"][-1]
            v = np.interp(t[keep], h["time_s"], h["ring_mean_radial_velocity_mps"])
            l2 = np.sqrt(np.sum((v - v_ref[keep]) ** 2) / np.sum(v_ref[keep] ** 2))
            first = s.get("first_failure_time_s", s.get("first_erosion_time_s"))
            eroded = (f"{s['n_eroded']} ({s['n_eroded_by_distortion']}) of {s['n_elements']}"
                      if "n_eroded" in s else "-")
            late = h["time_s"] >= hoop_from
            hoop = np.mean(h["ring_hoop_stress_mid_pa"][late]) / 1e6 if late.any() else float("nan")
            print(f"| {ring} | {label} | {100 * l2:.1f} | {h['ring_mean_radial_velocity_mps'][-1]:.0f} "
                  f"| {'none' if first is None else f'{first * 1e6:.2f}'} | {eroded} "
                  f"| {100 * s['energy_error_rel']:.2f} | {hoop:.0f} |")


if __name__ == "__main__":
    main()
