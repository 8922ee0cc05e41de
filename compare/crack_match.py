#!/usr/bin/python3
"""Do two ring runs crack at the same places? The angles of the through-cracks, matched.

usage: crack_match.py RUN_A RUN_B [...] [--min-mass G] [--tolerance DEG] [--figure PNG]
                      [--label NAME ...]

Each run's fragments (fragments.csv: mass, centre of mass; SPH or FE, the same columns) of at
least `min_mass` are put in order of their angle about the ring's axis. A fragment of mass m
spans about 2 pi m / M of the circle (M: the mass of the listed fragments), so the crack
between neighbours i and i + 1 lies at the mean of theta_i + pi m_i / M and
theta_{i+1} - pi m_{i+1} / M. The cracks of RUN_A are matched to the nearest crack of each
other run: a crack is *matched* when one lies within `tolerance` degrees (default 10: one
fragment of 40 around the circle spans 9 degrees). Reference: cracks at independent uniform
angles, N of them, put one within the tolerance with probability 1 - (1 - 2 tol / 360)^N.

A match well above the reference says the two runs break where the material is weak (the
imperfection field of shared_materials/strength_imperfection.hpp, the same in both solvers),
not where their discretisations happen to put a crack.
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from lattice_symmetry import read_fragments  # noqa: E402

MIN_MASS_KG = 1e-3
TOLERANCE_DEG = 10.0


def crack_angles(masses, centres, min_mass=MIN_MASS_KG):
    """Crack angles [deg, 0-360) between the fragments of at least min_mass, in order."""
    keep = np.asarray(masses) >= min_mass
    m = np.asarray(masses)[keep]
    c = np.asarray(centres).reshape(-1, 3)[keep]
    if len(m) < 2:
        return np.array([])
    theta = np.degrees(np.arctan2(c[:, 1], c[:, 0])) % 360.0
    order = np.argsort(theta)
    theta, half_span = theta[order], 180.0 * m[order] / m.sum()
    cracks = []
    for i in range(len(m)):
        j = (i + 1) % len(m)
        end_of_i = theta[i] + half_span[i]
        start_of_j = theta[j] - half_span[j] + (360.0 if j == 0 else 0.0)
        cracks.append((0.5 * (end_of_i + start_of_j)) % 360.0)
    return np.sort(np.array(cracks))


def angular_distance(a, b):
    d = abs(a - b) % 360.0
    return min(d, 360.0 - d)


def match(cracks, other, tolerance=TOLERANCE_DEG):
    """(matched fraction of `cracks`, random reference, nearest distances [deg])."""
    if len(cracks) == 0 or len(other) == 0:
        return 0.0, 0.0, []
    nearest = [min(angular_distance(a, b) for b in other) for a in cracks]
    matched = sum(d <= tolerance for d in nearest) / len(cracks)
    reference = 1.0 - (1.0 - 2.0 * tolerance / 360.0) ** len(other)
    return matched, reference, nearest


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("runs", nargs="+", help="run directories or fragments.csv files; the first is "
                    "matched against the others")
    ap.add_argument("--min-mass", type=float, default=MIN_MASS_KG * 1e3, help="grams (default 1)")
    ap.add_argument("--tolerance", type=float, default=TOLERANCE_DEG, help="degrees (default 10)")
    ap.add_argument("--label", action="append", default=[], help="one per run, in order")
    ap.add_argument("--figure", help="PNG: the cracks of every run, one row each")
    a = ap.parse_args(argv)
    if len(a.runs) < 2:
        ap.error("give at least two runs")
    labels = a.label + a.runs[len(a.label):]
    cracks = []
    for run in a.runs:
        masses, centres = read_fragments(run)
        cracks.append(crack_angles(masses, centres, a.min_mass * 1e-3))
    for label, c in zip(labels, cracks):
        print(f"{label}: {len(c)} cracks at " + " ".join(f"{x:.0f}" for x in c))
    for label, c in zip(labels[1:], cracks[1:]):
        for name, x, y in ((labels[0], cracks[0], c), (label, c, cracks[0])):
            matched, reference, _ = match(x, y, a.tolerance)
            other = label if name == labels[0] else labels[0]
            print(f"cracks of {name} within {a.tolerance:g} deg of one of {other}: "
                  f"{matched:.2f} (independent uniform cracks: {reference:.2f})")
    if a.figure:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(7.5, 0.45 * len(cracks) + 1.2))
        for x in cracks[0]:
            ax.axvspan(x - a.tolerance, x + a.tolerance, color="0.9", lw=0)
        for k, c in enumerate(cracks):
            ax.plot(c, np.full(len(c), k), "|", ms=14, mew=2.5)
        ax.set_yticks(range(len(cracks)))
        ax.set_yticklabels([f"{label} ({len(c)})" for label, c in zip(labels, cracks)])
        ax.set_ylim(len(cracks) - 0.5, -0.5)
        ax.set_xlim(0, 360)
        ax.set_xticks(range(0, 361, 45))
        ax.set_xlabel("crack angle about the ring's axis [deg]")
        ax.set_title(f"cracks between fragments >= {a.min_mass:g} g; grey: within "
                     f"{a.tolerance:g} deg of the first run's", fontsize=9)
        fig.savefig(a.figure, dpi=130, bbox_inches="tight")
    return 0


if __name__ == "__main__":
    sys.exit(main())
