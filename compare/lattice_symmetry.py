#!/usr/bin/python3
"""Lattice-symmetry measure of a ring's fragments: does the particle lattice decide them?

usage: lattice_symmetry.py RUN_DIR|fragments.csv [...] [--min-mass G] [--tolerance MM]
                           [--mass-tolerance F] [--samples N] [--seed S] [--against OTHER]

A fragment is *paired* when another fragment sits where a symmetry of the cubic lattice would
put it and has the same mass. The symmetries are those of a square lattice about the ring's
axis (the z axis): the rotations by 90, 180 and 270 degrees and the mirrors about the x axis,
the y axis and the two diagonals (the dihedral group D4 without the identity). Fragment i is
paired when, for one of these maps S and some other fragment j,

    |S(c_i) - c_j| <= tolerance    (c: the fragment's centre of mass, fragments.csv x_m, y_m,
                                    z_m; S acts on x and y and keeps z), and
    |m_i - m_j| <= mass_tolerance * max(m_i, m_j).

Only fragments of at least `min_mass` count, as fragments and as partners. The measure is the
paired fraction of them. Defaults: 1 g, 3 mm, 2 %: 3 mm is 2 particle spacings at dx = 1.5 mm
and 2.5 degrees of the ring's 70 mm radius at 120 us. A ring cut by the cubic lattice's symmetry
gives a fraction near 1. The default 1:1 ring on the cubic lattice at 1.5 mm (issue 13) gave 13
of 15.

Reference: the same masses placed at random. Each fragment keeps its radius from the axis and
its z and gets an angle drawn uniformly from [0, 2 pi); the fraction of `samples` such
placements (numpy's PCG64 with `seed`) gives a mean and a 95th percentile. Masses that occur
twice can still pair by chance; a measured fraction above the 95th percentile is the lattice's
imprint.

--against OTHER: the fraction of the fragments of the first run that have a fragment of OTHER
at the same place (identity map, same tolerances). Two runs that differ only in the layout seed
and give a fraction near 0 crack at different places.

Importable: paired_fraction, random_reference, measure, matching_fraction, read_fragments.
"""
import argparse
import csv
import math
import os
import sys

import numpy as np

MIN_MASS_KG = 1e-3
TOLERANCE_M = 3e-3
MASS_TOLERANCE = 0.02
SAMPLES = 1000
SEED = 13

# The symmetries of the square lattice about the z axis, as maps of (x, y).
SYMMETRIES = {
    "rotation 90": lambda x, y: (-y, x),
    "rotation 180": lambda x, y: (-x, -y),
    "rotation 270": lambda x, y: (y, -x),
    "mirror x axis": lambda x, y: (x, -y),
    "mirror y axis": lambda x, y: (-x, y),
    "mirror diagonal": lambda x, y: (y, x),
    "mirror anti-diagonal": lambda x, y: (-y, -x),
}


def read_fragments(path):
    """fragments.csv (or a run directory holding it) -> (masses [kg], centres [m], shape (n, 3))."""
    if os.path.isdir(path):
        path = os.path.join(path, "fragments.csv")
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(line for line in f if not line.lstrip().startswith("#")))
    except OSError as e:
        raise SystemExit(f"lattice_symmetry: cannot read '{path}': {e.strerror}")
    try:
        masses = np.array([float(r["mass_kg"]) for r in rows])
        centres = np.array([[float(r["x_m"]), float(r["y_m"]), float(r["z_m"])] for r in rows])
    except KeyError as e:
        raise SystemExit(f"lattice_symmetry: '{path}' lacks the column {e}")
    return masses, centres.reshape(len(rows), 3)


def _selected(masses, centres, min_mass):
    keep = np.asarray(masses) >= min_mass
    return np.asarray(masses)[keep], np.asarray(centres, dtype=float).reshape(-1, 3)[keep]


def _same_mass(masses, mass_tolerance):
    m = np.asarray(masses)
    return np.abs(m[:, None] - m[None, :]) <= mass_tolerance * np.maximum(m[:, None], m[None, :])


def _paired(masses, centres, tolerance, mass_tolerance):
    """Boolean array: fragment i has a lattice-symmetric partner j != i."""
    n = len(masses)
    candidates = _same_mass(masses, mass_tolerance) & ~np.eye(n, dtype=bool)
    paired = np.zeros(n, dtype=bool)
    x, y, z = centres[:, 0], centres[:, 1], centres[:, 2]
    for symmetry in SYMMETRIES.values():
        sx, sy = symmetry(x, y)
        distance2 = ((sx[:, None] - x[None, :]) ** 2 + (sy[:, None] - y[None, :]) ** 2
                     + (z[:, None] - z[None, :]) ** 2)
        paired |= np.any(candidates & (distance2 <= tolerance * tolerance), axis=1)
    return paired


def paired_fraction(masses, centres, min_mass=MIN_MASS_KG, tolerance=TOLERANCE_M,
                    mass_tolerance=MASS_TOLERANCE):
    """(fraction, paired count, fragments considered) over the fragments of >= min_mass;
    fraction 0 when there are fewer than two such fragments (nothing can pair)."""
    m, c = _selected(masses, centres, min_mass)
    if len(m) < 2:
        return 0.0, 0, len(m)
    paired = _paired(m, c, tolerance, mass_tolerance)
    return float(np.mean(paired)), int(np.sum(paired)), len(m)


def random_reference(masses, centres, min_mass=MIN_MASS_KG, tolerance=TOLERANCE_M,
                     mass_tolerance=MASS_TOLERANCE, samples=SAMPLES, seed=SEED):
    """(mean, 95th percentile) of the paired fraction when each fragment of >= min_mass keeps its
    radius and z and gets a uniformly random angle; (0, 0) with fewer than two fragments."""
    m, c = _selected(masses, centres, min_mass)
    if len(m) < 2:
        return 0.0, 0.0
    radius = np.hypot(c[:, 0], c[:, 1])
    rng = np.random.default_rng(seed)
    fractions = np.empty(samples)
    for k in range(samples):
        angle = rng.uniform(0.0, 2.0 * math.pi, len(m))
        placed = np.column_stack([radius * np.cos(angle), radius * np.sin(angle), c[:, 2]])
        fractions[k] = np.mean(_paired(m, placed, tolerance, mass_tolerance))
    return float(np.mean(fractions)), float(np.percentile(fractions, 95))


def matching_fraction(masses, centres, other_masses, other_centres, min_mass=MIN_MASS_KG,
                      tolerance=TOLERANCE_M, mass_tolerance=MASS_TOLERANCE):
    """(fraction, matched, considered): fragments of the first set (>= min_mass) with a fragment
    of the second set (>= min_mass) within `tolerance` of the same place and of the same mass."""
    m, c = _selected(masses, centres, min_mass)
    om, oc = _selected(other_masses, other_centres, min_mass)
    if len(m) == 0 or len(om) == 0:
        return 0.0, 0, len(m)
    same_mass = np.abs(m[:, None] - om[None, :]) <= mass_tolerance * np.maximum(m[:, None],
                                                                               om[None, :])
    distance2 = np.sum((c[:, None, :] - oc[None, :, :]) ** 2, axis=2)
    matched = np.any(same_mass & (distance2 <= tolerance * tolerance), axis=1)
    return float(np.mean(matched)), int(np.sum(matched)), len(m)


def measure(path, min_mass=MIN_MASS_KG, tolerance=TOLERANCE_M, mass_tolerance=MASS_TOLERANCE,
            samples=SAMPLES, seed=SEED):
    """The measure of one fragments.csv (or run directory) with its random reference, as a dict."""
    masses, centres = read_fragments(path)
    fraction, paired, considered = paired_fraction(masses, centres, min_mass, tolerance,
                                                   mass_tolerance)
    mean, p95 = random_reference(masses, centres, min_mass, tolerance, mass_tolerance, samples,
                                 seed)
    return dict(fraction=fraction, paired=paired, considered=considered, n_fragments=len(masses),
                random_mean=mean, random_p95=p95)


def describe(result):
    """One line: 'k of n fragments >= 1 g paired (f); random placement mean a, 95 % b'."""
    return (f"{result['paired']} of {result['considered']} fragments paired by a lattice "
            f"symmetry ({result['fraction']:.2f}); random placement {result['random_mean']:.2f}, "
            f"95th percentile {result['random_p95']:.2f}")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("runs", nargs="+", metavar="RUN_DIR|fragments.csv")
    parser.add_argument("--min-mass", type=float, default=MIN_MASS_KG * 1e3, metavar="G",
                        help="smallest fragment counted [g] (default 1)")
    parser.add_argument("--tolerance", type=float, default=TOLERANCE_M * 1e3, metavar="MM",
                        help="position tolerance [mm] (default 3)")
    parser.add_argument("--mass-tolerance", type=float, default=MASS_TOLERANCE, metavar="F",
                        help="relative mass tolerance (default 0.02)")
    parser.add_argument("--samples", type=int, default=SAMPLES, help="random placements (1000)")
    parser.add_argument("--seed", type=int, default=SEED, help="seed of the random placements")
    parser.add_argument("--against", metavar="OTHER",
                        help="also: fraction of each run's fragments found at the same place in OTHER")
    args = parser.parse_args(sys.argv[1:] if argv is None else argv)
    options = dict(min_mass=args.min_mass * 1e-3, tolerance=args.tolerance * 1e-3,
                   mass_tolerance=args.mass_tolerance)
    for run in args.runs:
        result = measure(run, samples=args.samples, seed=args.seed, **options)
        print(f"{run}: {describe(result)}")
        if args.against:
            fraction, matched, considered = matching_fraction(*read_fragments(run),
                                                              *read_fragments(args.against),
                                                              **options)
            print(f"{run}: {matched} of {considered} fragments at the same place and mass in "
                  f"{args.against} ({fraction:.2f})")


if __name__ == "__main__":
    main()
