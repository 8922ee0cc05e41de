#!/usr/bin/python3
"""Neighbour-pair counts for scripts/bench-pysph.sh (issue 14: ringfrag-sph against PySPH).

Both codes' pairs are counted the same way, with scipy's cKDTree on the initial positions:
ordered pairs (a, b), a != b, with |r_ab| < support, summed over all particles (so a pair counts
twice, once for each side, as each particle's neighbour loop sees it). Pairs at exactly the
support (a lattice distance of 3 dx with support 3 dx) are left out: the kernel is zero there.

  bench_pysph_pairs.py pysph EXAMPLE.py SUPPORT_OVER_H
      builds the example's particles with its own create_particles() (no solver, no
      compilation) and counts over all its particle arrays together; h is the arrays' own.
  bench_pysph_pairs.py ours SNAPSHOT.h5 SUPPORT_OVER_H H
      our snapshot (positions); h given, since the snapshot does not store it.

Prints: particles pairs (pairs = ordered pairs in the support, one rate evaluation's worth).
"""
import importlib.util
import sys

import numpy as np
from scipy.spatial import cKDTree


def ordered_pairs(positions, support):
    tree = cKDTree(positions)
    # query_pairs gives unordered pairs with r <= radius; shave the radius so that pairs at
    # exactly the support (zero kernel) are not counted whatever the rounding.
    return 2 * len(tree.query_pairs(support * (1.0 - 1e-9)))


def pysph_example(path, support_over_h):
    spec = importlib.util.spec_from_file_location("example", path)
    module = importlib.util.module_from_spec(spec)
    sys.argv = [path]  # the Application must not see this script's arguments
    spec.loader.exec_module(module)
    from pysph.solver.application import Application
    apps = [c for c in vars(module).values()
            if isinstance(c, type) and issubclass(c, Application) and c is not Application]
    if len(apps) != 1:
        sys.exit(f"{path}: expected one Application subclass, found {len(apps)}")
    app = apps[0]()  # runs initialize() (the examples' parameters), parses no arguments
    arrays = app.create_particles()
    xyz = np.concatenate([np.column_stack([a.x, a.y, a.z]) for a in arrays])
    h = np.concatenate([a.h for a in arrays])
    if not np.allclose(h, h[0]):
        sys.exit(f"{path}: h varies ({h.min()} to {h.max()}); this count assumes one h")
    return len(xyz), ordered_pairs(xyz, support_over_h * h[0])


def ours_snapshot(path, support_over_h, h):
    import h5py
    with h5py.File(path, "r") as f:
        xyz = np.asarray(f["position"])
    return len(xyz), ordered_pairs(xyz, support_over_h * h)


if __name__ == "__main__":
    if len(sys.argv) == 4 and sys.argv[1] == "pysph":
        n, pairs = pysph_example(sys.argv[2], float(sys.argv[3]))
    elif len(sys.argv) == 5 and sys.argv[1] == "ours":
        n, pairs = ours_snapshot(sys.argv[2], float(sys.argv[3]), float(sys.argv[4]))
    else:
        sys.exit(__doc__)
    print(n, pairs)
