#!/usr/bin/env python3
"""The stress across a ring's wall: per radial particle layer, the medians of sigma_rr, sigma_tt
and the pressure of the intact steel away from the end faces (docs/sph.md, "Density diffusion").

    /usr/bin/python3 compare/wall_profile.py RUN [RUN ...] [--times 15,30] [--label L ...]
                                             [--axial] [--figure PNG]

RUN is an SPH ring run's output directory (snapshots/); the layers are those of the
cylindrical layout, found from the particles' initial radii in the first snapshot (each particle
keeps its initial layer), and the end layers (the lowest and highest axial layer) are left out.
Prints one table per run and time (layer 0 is the bore); --figure draws sigma_rr and sigma_tt
against the layer's initial depth, one panel per time, one line per run. In a free-flying wall
sigma_rr is small and smooth (radial equilibrium, tests/sph/check_wall_equilibrium.py); a
pattern alternating from layer to layer is the density mode that the steel's density diffusion
removes.

--axial: per axial layer instead, from the top face down, over the radial layers between the
bore's and the outer one: the medians of sigma_zz, sigma_tt and p. A traction-free end face
carries sigma_zz ~ 0 (docs/sph.md, "The end faces").
"""
import argparse
import glob
from pathlib import Path

import h5py
import numpy as np

STEEL = 0  # the ring scenes' first material


def read(path):
    with h5py.File(path, "r") as h:
        return {k: h[k][...] for k in h.keys()}, float(h.attrs["time"])


def layer_centres(values, gap=1e-4):
    """The layers of a layout along one coordinate: the distinct values, those closer than `gap`
    (0.1 mm, far below a layer spacing) merged, as their means [m]."""
    v = np.sort(values)
    breaks = np.flatnonzero(np.diff(v) > gap) + 1
    return np.array([g.mean() for g in np.split(v, breaks)])


def profiles(run, times_us, axial=False):
    """{time: (depth [mm], rows)} of one run at the snapshots nearest the asked times; rows per
    radial layer from the bore (sigma_rr, sigma_tt, p [GPa]) or, `axial`, per axial layer from
    the top face (sigma_zz, sigma_tt, p)."""
    files = sorted(glob.glob(str(Path(run) / "snapshots" / "snapshot_*.h5")))
    if not files:
        raise SystemExit(f"wall_profile: no snapshots in {run}")
    first, _ = read(files[0])
    steel = first["material"] == STEEL
    ids, x0 = first["id"][steel], first["position"][steel]
    r0 = np.hypot(x0[:, 0], x0[:, 1])
    order = np.argsort(ids)
    rc, zc = layer_centres(r0), layer_centres(x0[:, 2])
    stamps = {}
    for f in files:
        with h5py.File(f, "r") as h:
            stamps[f] = float(h.attrs["time"]) * 1e6
    result = {}
    for t in times_us:
        s, time = read(min(stamps, key=lambda f: abs(stamps[f] - t)))
        keep = (s["material"] == STEEL) & (s["damage"] < 0.999)
        at = order[np.searchsorted(ids[order], s["id"][keep])]
        k = np.abs(r0[at][:, None] - rc[None, :]).argmin(axis=1)
        kz = np.abs(x0[at, 2][:, None] - zc[None, :]).argmin(axis=1)
        x = s["position"][keep]
        stress = s["stress"][keep].reshape(-1, 3, 3)
        theta = np.arctan2(x[:, 1], x[:, 0])
        c, sn = np.cos(theta), np.sin(theta)
        srr = c * c * stress[:, 0, 0] + 2 * c * sn * stress[:, 0, 1] + sn * sn * stress[:, 1, 1]
        stt = sn * sn * stress[:, 0, 0] - 2 * c * sn * stress[:, 0, 1] + c * c * stress[:, 1, 1]
        if axial:
            inner, layer, centres = (k > 0) & (k < rc.size - 1), zc.size - 1 - kz, zc[::-1]
            first = stress[:, 2, 2]
        else:
            inner, layer, centres = (kz > 0) & (kz < zc.size - 1), k, rc
            first = srr
        rows = []
        for j in range(centres.size):
            q = inner & (layer == j)
            rows.append([np.median(v[q]) / 1e9 if q.any() else np.nan
                         for v in (first, stt, s["pressure"][keep])])
        result[time * 1e6] = (np.abs(centres - centres[0]) * 1e3, np.array(rows))
    return result


def main():
    a = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    a.add_argument("runs", nargs="+")
    a.add_argument("--times", default="15,30", help="us, comma-separated (nearest snapshots)")
    a.add_argument("--label", action="append", default=[])
    a.add_argument("--axial", action="store_true",
                   help="per axial layer from the top face (sigma_zz) instead of per radial one")
    a.add_argument("--figure")
    args = a.parse_args()
    first, where = ("sigma_zz", "top face") if args.axial else ("sigma_rr", "bore")
    times = [float(t) for t in args.times.split(",")]
    labels = args.label + [Path(r).name for r in args.runs[len(args.label):]]
    data = [profiles(run, times, args.axial) for run in args.runs]
    for label, prof in zip(labels, data):
        for t, (depth, rows) in prof.items():
            print(f"{label}, t = {t:.1f} us (layer 0 = {where}; depth of the layer centre from "
                  "the first layer's, mm)")
            print(f"| layer | depth [mm] | {first} [GPa] | sigma_tt [GPa] | p [GPa] |")
            print("|---:|---:|---:|---:|---:|")
            for j, (d, row) in enumerate(zip(depth, rows)):
                print(f"| {j} | {d:.2f} | {row[0]:+.2f} | {row[1]:+.2f} | {row[2]:+.2f} |")
    if args.figure:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, axes = plt.subplots(2, len(times), figsize=(4.2 * len(times), 6.5), squeeze=False,
                                 sharex=True)
        for label, prof in zip(labels, data):
            for col, (t, (depth, rows)) in enumerate(prof.items()):
                axes[0][col].plot(depth, rows[:, 0], "o-", label=label)
                axes[1][col].plot(depth, rows[:, 1], "o-", label=label)
                axes[0][col].set_title(f"t = {t:.0f} us")
        for col in range(len(times)):
            axes[0][col].axhline(0, color="0.6", lw=0.8)
            axes[1][col].set_xlabel(f"layer depth from the {where} layer [mm]")
        axes[0][0].set_ylabel(f"{first}, median [GPa]")
        axes[1][0].set_ylabel("sigma_tt, median [GPa]")
        axes[0][0].legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(args.figure, dpi=110)
        print(f"wall_profile: wrote {args.figure}")


if __name__ == "__main__":
    main()
