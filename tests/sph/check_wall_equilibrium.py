#!/usr/bin/env python3
"""The ring's wall is in radial equilibrium: no layer-to-layer stress mode (docs/sph.md, "Density
diffusion").

    check_wall_equilibrium.py EXE SOURCE_DIR WORK_DIR

Runs cases/ring_1x1.prm (on its charge) at dx = 1.5 mm with `steel/damage=none` to 30 us,
snapshots every 5 us, and reads the radial stress sigma_rr of the steel particles of the inner
axial layers (not the end faces), median per radial layer of the cylindrical layout (by the
particle's initial radius), at 20, 25 and 30 us, when the push is over and the wall flies free.

Independent estimate (hand calculation): radial equilibrium of the wall, d sigma_rr / dr = f(r)
= (sigma_tt - sigma_rr) / r + rho a_r, with sigma_rr = -p_products at the bore (compressive,
about -0.1 to -0.3 GPa at 20-30 us) and 0 at the outer surface. The wall's own radial momentum
balance makes the mean of f over the wall ~0 (rho a_r ~ -mean(sigma_tt) / r), so f is the
hoop stress' departure from its mean over r: in plastic flow sigma_tt is the flow stress, which
varies by much less than +-0.5 GPa across the wall (the material-point driver gives Y = 1.44-1.58
GPa at the ring's plastic strains and rates of 30-60 us, docs/fem_replay_check.md). So |f| <=
0.5e9 / 0.0345 = 1.5e10 Pa/m, and sigma_rr departs from the line between its two end values by
at most 1.5e10 x 9.5e-3 / 2 = 0.07 GPa. Criteria:
  - every interior layer (neither surface layer) has |sigma_rr| <= 0.3 GPa (the bound above,
    0.07 GPa, plus the products' pressure, and 0.2 GPa for the noise of a median of particles);
  - the layer-to-layer mode, |sigma_rr[k-1] - 2 sigma_rr[k] + sigma_rr[k+1]| / 4 at the interior
    layers (the amplitude of a pattern alternating from layer to layer), is at most 0.15 GPa: a
    smooth profile has about 0.
Before the density diffusion (`steel/sph/density diffusion = 0`) this run gave, at 30 us,
sigma_rr = +0.60 +1.45 -1.31 +0.75 -0.46 +0.50 GPa from the bore out (mode 1.20 GPa; this
check fails), and in the damaged ring the second layer failed by that tension.
"""
import glob
import sys
from pathlib import Path

import h5py
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import sph_check  # noqa: E402

ARGS = ["--dx", "1.5e-3", "--end-time", "30e-6", "--set", "steel/damage=none",
        "--set", "snapshot interval=5e-6"]
TIMES_US = (20.0, 25.0, 30.0)
INTERIOR_BOUND = 0.3e9  # Pa
MODE_BOUND = 0.15e9  # Pa


def read(path):
    with h5py.File(path, "r") as h:
        return {k: h[k][...] for k in h.keys()}, float(h.attrs["time"])


def layer_centres(values, gap=1e-4):
    """The layout's layers along one coordinate: distinct values closer than 0.1 mm merged."""
    v = np.sort(values)
    return np.array([g.mean() for g in np.split(v, np.flatnonzero(np.diff(v) > gap) + 1)])


def layer_profile(snapshot, r0_of, rc, zc):
    """Median sigma_rr per radial layer of the intact steel away from the end faces."""
    steel = (snapshot["material"] == 0) & (snapshot["damage"] < 0.999)
    x = snapshot["position"][steel]
    stress = snapshot["stress"][steel].reshape(-1, 3, 3)
    theta = np.arctan2(x[:, 1], x[:, 0])
    c, s = np.cos(theta), np.sin(theta)
    sigma_rr = c * c * stress[:, 0, 0] + 2 * c * s * stress[:, 0, 1] + s * s * stress[:, 1, 1]
    r0, z0 = r0_of(snapshot["id"][steel])
    k = np.abs(r0[:, None] - rc[None, :]).argmin(axis=1)
    kz = np.abs(z0[:, None] - zc[None, :]).argmin(axis=1)
    inner = (kz > 0) & (kz < zc.size - 1)
    return np.array([np.median(sigma_rr[inner & (k == j)]) for j in range(rc.size)])


def main():
    exe, source, work = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3])
    work.mkdir(parents=True, exist_ok=True)
    out = work / "ring"
    summary = sph_check.run(exe, source / "cases" / "ring_1x1.prm", out, *ARGS)
    files = sorted(glob.glob(str(out / "snapshots" / "snapshot_*.h5")))
    first, _ = read(files[0])
    steel = first["material"] == 0
    ids = first["id"][steel]
    x0 = first["position"][steel]
    radius0 = np.hypot(x0[:, 0], x0[:, 1])
    order = np.argsort(ids)
    rc = layer_centres(radius0)
    zc = layer_centres(x0[:, 2])

    def r0_of(query):
        at = order[np.searchsorted(ids[order], query)]
        return radius0[at], x0[at, 2]

    failures = []
    if summary.get("status") != "completed":
        failures.append(f"status {summary.get('status')}")
    snaps = [read(f) for f in files]
    for t in TIMES_US:
        snapshot, time = min(snaps, key=lambda st: abs(st[1] * 1e6 - t))
        profile = layer_profile(snapshot, r0_of, rc, zc)
        mode = np.abs(profile[:-2] - 2 * profile[1:-1] + profile[2:]) / 4
        interior = np.abs(profile[1:-1])
        print(f"t = {time * 1e6:.1f} us: sigma_rr per layer (bore -> outer) "
              + " ".join(f"{p / 1e9:+.2f}" for p in profile)
              + f" GPa; interior max |.| {interior.max() / 1e9:.2f}, mode {mode.max() / 1e9:.2f} GPa")
        if interior.max() > INTERIOR_BOUND:
            failures.append(f"t = {t} us: interior |sigma_rr| {interior.max() / 1e9:.2f} GPa > "
                            f"{INTERIOR_BOUND / 1e9} GPa (radial equilibrium: <= 0.07 GPa)")
        if mode.max() > MODE_BOUND:
            failures.append(f"t = {t} us: layer-to-layer mode {mode.max() / 1e9:.2f} GPa > "
                            f"{MODE_BOUND / 1e9} GPa")
    return sph_check.finish(failures)


if __name__ == "__main__":
    sys.exit(main())
