#!/usr/bin/python3
"""Checks of compare/lattice_symmetry.py on constructed fragment lists.

usage: check_lattice_symmetry.py SOURCE_DIR WORK_DIR

symmetric  two orbits of the square lattice's symmetry group D4 about the axis (8 images of a
           5 g fragment at 70 mm, 8 of a 3 g one at 65 mm), plus a 0.5 g fragment: the paired
           fraction is 1 (16 of 16; the 0.5 g one not counted), and 1 is above the 95th
           percentile of the random placements of the same masses
random     15 fragments of masses drawn uniformly from 1-10 g at uniformly random angles (fixed
           seed): fraction <= 0.2, and the random reference's mean < 0.2
tolerance  a D4 pair moved apart by 2 mm is paired within 3 mm, not within 1 mm; a pair of
           masses 3 % apart is not paired with the default 2 %
cli        the command line on a written fragments.csv prints "16 of 16"; --against the same
           file matches every fragment, --against the set rotated by 45 degrees none
"""
import csv
import math
import subprocess
import sys
from pathlib import Path

import numpy as np


def d4_orbit(radius, angle, z=5e-3):
    """The 8 images of the point (radius, angle, z) under the square lattice's symmetries."""
    points = []
    for mirror in (1, -1):
        for quarter in range(4):
            a = mirror * angle + quarter * math.pi / 2
            points.append((radius * math.cos(a), radius * math.sin(a), z))
    return points


def write_fragments(path, masses, centres):
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["fragment_id", "mass_kg", "n_particles", "x_m", "y_m", "z_m", "vx_mps",
                    "vy_mps", "vz_mps"])
        for i, (m, c) in enumerate(zip(masses, centres)):
            w.writerow([i, m, 1, *c, 0, 0, 0])


def symmetric_set():
    centres = d4_orbit(70e-3, 0.3) + d4_orbit(65e-3, 1.1) + [(0.0, 71e-3, 5e-3)]
    masses = [5e-3] * 8 + [3e-3] * 8 + [0.5e-3]
    return np.array(masses), np.array(centres)


def check_symmetric(L, failures):
    masses, centres = symmetric_set()
    fraction, paired, considered = L.paired_fraction(masses, centres)
    mean, p95 = L.random_reference(masses, centres, samples=500)
    print(f"symmetric: {paired} of {considered} paired ({fraction:.2f}); random {mean:.3f}, "
          f"95th percentile {p95:.3f}")
    if (fraction, paired, considered) != (1.0, 16, 16):
        failures.append(f"symmetric set: {paired} of {considered} paired, expected 16 of 16")
    if not p95 < 1.0:
        failures.append(f"symmetric set: random 95th percentile {p95} not below 1")


def check_random(L, failures):
    rng = np.random.default_rng(2026)
    masses = rng.uniform(1e-3, 10e-3, 15)
    angles = rng.uniform(0, 2 * math.pi, 15)
    centres = np.column_stack([70e-3 * np.cos(angles), 70e-3 * np.sin(angles), np.full(15, 5e-3)])
    fraction, paired, considered = L.paired_fraction(masses, centres)
    mean, p95 = L.random_reference(masses, centres, samples=500)
    print(f"random: {paired} of {considered} paired ({fraction:.2f}); random {mean:.3f}, "
          f"95th percentile {p95:.3f}")
    if not fraction <= 0.2:
        failures.append(f"random set: fraction {fraction} > 0.2")
    if not mean < 0.2:
        failures.append(f"random set: reference mean {mean} >= 0.2")


def check_tolerance(L, failures):
    a = np.array([70e-3 * math.cos(0.3), 70e-3 * math.sin(0.3), 5e-3])
    b = np.array([a[0], -a[1] - 2e-3, a[2]])  # the mirror image about x, moved by 2 mm
    masses, centres = np.array([5e-3, 5e-3]), np.array([a, b])
    within3 = L.paired_fraction(masses, centres, tolerance=3e-3)[0]
    within1 = L.paired_fraction(masses, centres, tolerance=1e-3)[0]
    mass_apart = L.paired_fraction(np.array([5e-3, 5.15e-3]), np.array([a, [a[0], -a[1], a[2]]]))[0]
    print(f"tolerance: 2 mm apart: {within3} within 3 mm, {within1} within 1 mm; masses 3 % "
          f"apart: {mass_apart}")
    if (within3, within1, mass_apart) != (1.0, 0.0, 0.0):
        failures.append(f"tolerances: got {within3}, {within1}, {mass_apart}; expected 1, 0, 0")


def check_cli(source, work, failures):
    masses, centres = symmetric_set()
    path = work / "symmetric" / "fragments.csv"
    write_fragments(path, masses, centres)
    c, s = math.cos(math.pi / 4), math.sin(math.pi / 4)
    rotated = np.column_stack([c * centres[:, 0] - s * centres[:, 1],
                               s * centres[:, 0] + c * centres[:, 1], centres[:, 2]])
    write_fragments(work / "rotated" / "fragments.csv", masses, rotated)
    tool = source / "compare" / "lattice_symmetry.py"
    outputs = []
    for other in (path, work / "rotated" / "fragments.csv"):
        result = subprocess.run([sys.executable, str(tool), str(path.parent), "--samples", "100",
                                 "--against", str(other)], capture_output=True, text=True)
        print(result.stdout.strip())
        if result.returncode != 0:
            failures.append(f"cli exited with {result.returncode}: {result.stderr[-500:]}")
        outputs.append(result.stdout)
    if "16 of 16 fragments paired" not in outputs[0]:
        failures.append("cli: '16 of 16 fragments paired' not printed")
    if "16 of 16 fragments at the same place" not in outputs[0]:
        failures.append("cli: --against itself did not match every fragment")
    if "0 of 16 fragments at the same place" not in outputs[1]:
        failures.append("cli: --against the rotated set matched some fragment")


def main():
    source, work = Path(sys.argv[1]), Path(sys.argv[2])
    work.mkdir(parents=True, exist_ok=True)
    sys.path.insert(0, str(source / "compare"))
    import lattice_symmetry as L  # noqa: PLC0415
    failures = []
    check_symmetric(L, failures)
    check_random(L, failures)
    check_tolerance(L, failures)
    check_cli(source, work, failures)
    if failures:
        sys.exit("FAIL: " + "; ".join(failures))
    print("PASS: lattice_symmetry pairs the symmetric set, not the random one")


if __name__ == "__main__":
    main()
