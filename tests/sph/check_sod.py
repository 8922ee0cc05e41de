#!/usr/bin/env python3
"""Sod shock tube (cases/verify_sod.prm) against the exact Riemann solution.

    check_sod.py EXE SOURCE_DIR WORK_DIR

Runs the case at dx = 2.5, 1.25, 0.625 and 0.3125 mm (6 s in all) and computes, for density,
velocity and pressure at t = 0.2, the L1 error

    L1(q) = (1 / 0.8) * integral_{-0.4}^{0.4} |q_h(x) - q_exact(x)| dx

(q_h: the piecewise-linear interpolant through the particles; the integral by the trapezoidal
rule on 4001 points; q_exact from compare/exact_riemann.py, Toro Chapter 4). The walls at
x = +-0.5 are left out. rho_L = 1, so L1(rho) is also L1(rho) / rho_L. Passes when (issue 17)

- L1(density) falls by at least 20 % at each halving of dx and is at most 0.006 at 0.3125 mm;
- L1(velocity) and L1(pressure) fall with dx;
- at the finest dx the mean pressure on each side of the contact (0.02 < x < 0.16 and
  0.21 < x < 0.33, inside the star region -0.014 < x < 0.350) is within 1 % of the exact
  p* = 0.30313 (exact_riemann.star_state).

Measured 2026-12-17 (docs/sph.md, "The gas"): with the case's summation density
L1(rho) = 0.0166, 0.0093, 0.0058, 0.0042 and p* = 0.3035 on both sides at 0.3125 mm; with the
continuity density of Eq. 1 (`--set "fluid density=continuity"`) L1(rho) stalls at 0.0177,
0.0120, 0.0104, 0.0103 and the contact holds a pressure jump, 0.2854 left against 0.3205 right.
"""
import math
import sys
from pathlib import Path

import numpy as np

from sph_check import run  # noqa: E402

SPACINGS = [2.5e-3, 1.25e-3, 0.625e-3, 0.3125e-3]
DENSITY_LIMIT = 0.006  # L1(rho) / rho_L at the finest dx
MIN_DROP = 0.20  # least relative fall of L1(rho) per halving of dx
STAR_TOLERANCE = 0.01
STAR_WINDOWS = {"left of the contact": (0.02, 0.16), "right of the contact": (0.21, 0.33)}
X_RANGE = (-0.4, 0.4)


def read_profile(path):
    data = np.genfromtxt(path, delimiter=",", names=True)
    order = np.argsort(data["x_m"])
    return {name: data[name][order] for name in data.dtype.names}


def l1_errors(p, t, exact_riemann):
    """L1(density), L1(velocity), L1(pressure) of profile `p` at time t (module docstring)."""
    xs = np.linspace(*X_RANGE, 4001)
    exact = exact_riemann.sample(xs, t)
    row = []
    for column, reference in zip(("density_kgpm3", "velocity_mps", "pressure_pa"), exact):
        numeric = np.interp(xs, p["x_m"], p[column])
        row.append(np.trapz(np.abs(numeric - reference), xs) / (X_RANGE[1] - X_RANGE[0]))
    return row


def window_mean(p, column, lower, upper):
    """Mean of the linear interpolant of `column` over lower < x < upper."""
    xs = np.linspace(lower, upper, 2001)
    return np.trapz(np.interp(xs, p["x_m"], p[column]), xs) / (upper - lower)


def main():
    exe, source, work = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3])
    sys.path.insert(0, str(source / "compare"))
    import exact_riemann  # noqa: E402

    work.mkdir(parents=True, exist_ok=True)
    errors = []
    p = None
    for dx in SPACINGS:
        out = work / f"dx_{dx:g}"
        summary = run(exe, source / "cases" / "verify_sod.prm", out, "--dx", repr(dx))
        t = summary["end_time_s"]
        p = read_profile(out / "profile.csv")
        row = l1_errors(p, t, exact_riemann)
        errors.append(row)
        print(f"dx = {dx:g} m: {len(p['x_m'])} particles, t = {t:g}, wall {summary['wall_time_s']:.2f} s, "
              f"L1 rho = {row[0]:.4f}, L1 u = {row[1]:.4f}, L1 p = {row[2]:.4f}")

    failures = []
    for k, name in enumerate(("density", "velocity", "pressure")):
        values = [e[k] for e in errors]
        orders = [math.log(values[i] / values[i + 1]) / math.log(SPACINGS[i] / SPACINGS[i + 1])
                  for i in range(len(values) - 1)]
        print(f"{name}: observed order {', '.join(f'{o:.2f}' for o in orders)}")
        if not all(values[i + 1] < values[i] for i in range(len(values) - 1)):
            failures.append(f"L1({name}) does not fall with dx: {values}")
    density = [e[0] for e in errors]
    for i in range(len(density) - 1):
        drop = 1 - density[i + 1] / density[i]
        if drop < MIN_DROP:
            failures.append(f"L1(density) falls by {100 * drop:.0f} % from dx = {SPACINGS[i]:g} to "
                            f"{SPACINGS[i + 1]:g} m, less than {100 * MIN_DROP:.0f} %")
    if not density[-1] <= DENSITY_LIMIT:
        failures.append(f"L1(density) = {density[-1]:.4f} at dx = {SPACINGS[-1]:g} m, "
                        f"limit {DENSITY_LIMIT}")
    p_star, _ = exact_riemann.star_state((1.0, 0.0, 1.0), (0.125, 0.0, 0.1))
    for side, (lower, upper) in STAR_WINDOWS.items():
        mean = window_mean(p, "pressure_pa", lower, upper)
        print(f"star pressure {side} ({lower} < x < {upper}): {mean:.4f}, exact {p_star:.4f} "
              f"({100 * (mean / p_star - 1):+.2f} %)")
        if abs(mean / p_star - 1) > STAR_TOLERANCE:
            failures.append(f"star pressure {side} {mean:.4f} is more than "
                            f"{100 * STAR_TOLERANCE:.0f} % from {p_star:.4f}")
    if failures:
        sys.exit("FAIL: " + "; ".join(failures))
    print(f"PASS: Sod L1(density) falls by >= {100 * MIN_DROP:.0f} % per halving to "
          f"{density[-1]:.4f} <= {DENSITY_LIMIT}; star pressure within "
          f"{100 * STAR_TOLERANCE:.0f} % on both sides of the contact")


if __name__ == "__main__":
    main()
