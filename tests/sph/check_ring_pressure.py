#!/usr/bin/env python3
"""Pressure-driven 1:1 ring (cases/ring_1x1_pressure.prm, issue 4 loading (a)) at dx = 3 mm.

Independent values:
1. Energy balance: kinetic + internal energy equals the work of the bore pressure; with the
   case's own models over 20 us the summary's energy_error_rel (drift relative to the largest
   kinetic energy) must stay < 2 %.
2. Impulse: shortly after the front has passed the whole ring (t1 = (h + 45 mm) / D), the bore
   pressure is still close to the constant-volume state p_s(1) of the JWL isentrope through CJ.
   p_s(1) is computed here from the JWL constants (Comp B study set: rho0 = 1740, D = 8250,
   P_CJ = 29.2 GPa with the LLNL A, B, R1, R2, omega, E0; REFERENCE.md section 3). Without
   strength the ring's radial momentum then grows as the applied impulse
   I(t) = p_s(1) 2 pi ri h (t - t_mid), t_mid the mean lighting time of the bore. The bore
   widening (V > 1 lowers p) makes the momentum smaller; the hoop stress, compressive in the
   shocked wall, makes it larger (the ring's radial momentum balance). The FE model of the
   exact ring under the same loading gives 1.042, 1.025, 1.009 at h = 1.5, 0.75, 0.5 mm
   (docs/sph.md, "The pressure ring's momentum"): accept 0.90 .. 1.06 of I at t1 + 1 us.
usage: check_ring_pressure.py EXE SOURCE_DIR WORK_DIR
"""
import math
import sys
from pathlib import Path

import numpy as np

from sph_check import finish, run  # noqa: E402


def isentrope_constant_volume_pressure():
    rho0, d, p_cj = 1740.0, 8250.0, 29.2e9
    a, b, r1, r2, w, e0 = 524.2e9, 7.678e9, 4.2, 1.1, 0.34, 8.5e9
    v_cj = 1 - p_cj / (rho0 * d * d)
    e_cj = e0 + p_cj * (1 - v_cj) / 2
    p_jwl = (a * (1 - w / (r1 * v_cj)) * math.exp(-r1 * v_cj)
             + b * (1 - w / (r2 * v_cj)) * math.exp(-r2 * v_cj) + w * e_cj / v_cj)
    c = (p_jwl - a * math.exp(-r1 * v_cj) - b * math.exp(-r2 * v_cj)) * v_cj ** (1 + w)
    return a * math.exp(-r1) + b * math.exp(-r2) + c


def main():
    exe, source, work = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3])
    work.mkdir(parents=True, exist_ok=True)
    ri, h, z0, det = 19.05e-3, 9.5e-3, -45e-3, 8250.0
    t_mid = (0.5 * h - z0) / det
    t1 = (h - z0) / det + 1e-6
    summary = run(exe, source / "cases" / "ring_1x1_pressure.prm", work, "--dx", "3e-3",
                  "--end-time", f"{t1:.9g}", "--set", "steel/hardening=none",
                  "--set", "steel/damage=none", "--set", "history interval=0.05e-6")
    hist = np.genfromtxt(work / "history.csv", delimiter=",", names=True)
    mass = summary["ring_mass_kg"]
    momentum = mass * hist["ring_mean_radial_velocity_mps"][-1]
    p1 = isentrope_constant_volume_pressure()
    impulse = p1 * 2 * math.pi * ri * h * (hist["time_s"][-1] - t_mid)
    ratio = momentum / impulse
    balance = run(exe, source / "cases" / "ring_1x1_pressure.prm", work / "models", "--dx", "3e-3",
                  "--end-time", "20e-6")
    error = balance["energy_error_rel"]
    print(f"p_s(1) = {p1 / 1e9:.3f} GPa; radial momentum {momentum:.3f} kg m/s, impulse "
          f"{impulse:.3f} kg m/s, ratio {ratio:.3f}; energy error {error:.4f}")
    failures = []
    if not 0.90 <= ratio <= 1.06:
        failures.append(f"momentum / impulse = {ratio:.3f} outside [0.90, 1.06]")
    if not error < 0.02:
        failures.append(f"energy error {error:.4f} >= 0.02")
    return finish(failures)


if __name__ == "__main__":
    sys.exit(main())
