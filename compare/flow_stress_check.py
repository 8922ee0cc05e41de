#!/usr/bin/python3
"""flow_stress_check.py: the mid-wall hoop stress of replayed ring runs against an independent
estimate, the steel's flow stress at the ring's state (issue 12, item 1).

usage: flow_stress_check.py MATERIAL_EXE CASE RUN_DIR [RUN_DIR ...] [--label L ...]
                            [--times 30e-6,45e-6,60e-6] [--window 5e-6]

Once the bore load has died away the ring flies free and its wall is in hoop tension with
sigma_r, sigma_z ~ 0: then sigma_tt equals the flow stress Y(eps_p, eps_dot, T). For each time t
and run: the mean of the history's mid-wall hoop stress over [t - window/2, t + window/2] (the
wall rings radially: the mean removes it); the estimate Y from the material-point driver
(MATERIAL_EXE, the case's steel, uniaxial stress, adiabatic from 293 K) at the hoop strain rate
v / r of the ring's mean radius and velocity at t, read at the plastic strain of the run's
mid-wall tracers (mean of 'mid-wall 0' and 'mid-wall 37'). Prints a markdown table.
"""
import argparse
import os
import subprocess
import tempfile

import numpy as np


def flow_stress(exe, case, rate, plastic_strain):
    """Y at `plastic_strain` on the adiabatic uniaxial curve at `rate` [1/s] from 293 K [Pa]."""
    with tempfile.TemporaryDirectory() as out:
        subprocess.run([exe, case, "--damage", "none", "--rate", f"{rate:.6g}", "--temperature",
                        "293", "--max-strain", f"{max(1.2 * plastic_strain + 0.05, 0.1):.4g}",
                        "--steps", "3000", "-o", out], check=True, capture_output=True)
        curve = [f for f in os.listdir(out) if f.endswith(".csv")][0]
        d = np.genfromtxt(os.path.join(out, curve), delimiter=",", names=True, skip_header=1)
    return float(np.interp(plastic_strain, d["plastic_strain"], d["equivalent_stress_pa"]))


def mid_wall_tracers(run, t):
    rows = np.genfromtxt(os.path.join(run, "tracers.csv"), delimiter=",", names=True, dtype=None,
                         encoding=None)
    values = []
    for name in ("mid-wall 0", "mid-wall 37"):
        sel = rows[rows["tracer"] == name]
        values.append(float(np.interp(t, sel["time_s"], sel["plastic_strain"])))
    return float(np.mean(values))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("material_exe")
    parser.add_argument("case")
    parser.add_argument("runs", nargs="+")
    parser.add_argument("--label", action="append", default=[])
    parser.add_argument("--times", default="30e-6,45e-6,60e-6")
    parser.add_argument("--window", type=float, default=5e-6)
    a = parser.parse_args()
    labels = a.label + [os.path.basename(r) for r in a.runs[len(a.label):]]
    print("| run | t [us] | eps_p mid-wall | eps_dot = v / r [1/s] | Y (driver) [MPa] "
          "| hoop, mid-wall mean [MPa] | hoop / Y |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    for run, label in zip(a.runs, labels):
        h = np.genfromtxt(os.path.join(run, "history.csv"), delimiter=",", names=True)
        for t in (float(x) for x in a.times.split(",")):
            if t > h["time_s"][-1] + 1e-9:
                continue
            win = np.abs(h["time_s"] - t) <= 0.5 * a.window
            hoop = float(np.mean(h["ring_hoop_stress_mid_pa"][win]))
            v = float(np.interp(t, h["time_s"], h["ring_mean_radial_velocity_mps"]))
            r = float(np.interp(t, h["time_s"], h["ring_mean_radius_m"]))
            ep = mid_wall_tracers(run, t)
            y = flow_stress(a.material_exe, a.case, max(v / r, 1.0), ep)
            print(f"| {label} | {t * 1e6:.0f} | {ep:.3f} | {v / r:.3g} | {y / 1e6:.0f} "
                  f"| {hoop / 1e6:.0f} | {hoop / y:.3f} |")


if __name__ == "__main__":
    main()
