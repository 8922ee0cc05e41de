#!/usr/bin/env python3
"""Figures of the SPH verification scenes (docs/sph_verification.md).

Usage (from the repository root, after building ringfrag-sph; ~1.5 min on one thread, most of
it the oscillating plate and the Taylor bar):

    /usr/bin/python3 compare/plot_verification.py [--exe build/bin/ringfrag-sph]
        [--out docs/figures] [--work /tmp/ringfrag_verification]
        [--only sod,plate,detonation,gurney,oscillating,taylor]

Runs the cases itself (single-threaded, --no-plot, outputs under --work) and writes
    sph_sod.png           density, velocity, pressure at t = 0.2 for dx = 2.5, 0.625, 0.3125 mm
                          (summation density, the case's) and 0.3125 mm with the continuity
                          density, against the exact Riemann solution (compare/exact_riemann.py)
    sph_plate_impact.png  pressure profiles at t = 1 us for 200, 500, 1000 m/s against
                          rho0 U_s u_p with U_s = c0 + S1 u_p
    sph_detonation.png    pressure profiles at t = 10 us for dx = 1 ... 0.125 mm with the case
                          file's variable h (and fixed h at 0.125 mm) against P_CJ, and the peak
                          pressure against time for variable and fixed h
    sph_gurney.png        ring mean radial velocity against time, strength off and on, with the
                          Gurney velocity 1.09 km/s
    sph_oscillating_plate.png  tip deflection at dx = H/6 (3 periods) and H/8 (1.3 periods)
                          against thin-plate theory (the tip followed by the snapshots' `id`)
    sph_taylor_bar.png    Taylor bar at D/9: shape and plastic strain at 50 us, length and
                          diameter against time
"""
import argparse
import subprocess
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "compare"))
import exact_riemann  # noqa: E402


def run(exe, case, out, *args):
    cmd = [str(exe), str(ROOT / "cases" / case), "-o", str(out), "--no-plot", "--threads", "1",
           *args]
    result = subprocess.run(cmd, capture_output=True, text=True)
    if result.returncode != 0:
        print(f"warning: {' '.join(cmd)} exited with {result.returncode}", file=sys.stderr)
    return out


def csv(path):
    return np.genfromtxt(path, delimiter=",", names=True)


def sorted_profile(out):
    d = csv(out / "profile.csv")
    return d[np.argsort(d["x_m"])]


def plot_sod(exe, work, figures):
    fig, axes = plt.subplots(1, 4, figsize=(16, 3.8))
    xs = np.linspace(-0.5, 0.5, 2001)
    exact = exact_riemann.sample(xs, 0.2)
    names = [("density_kgpm3", "density"), ("velocity_mps", "velocity"), ("pressure_pa", "pressure")]
    for ax, (_, label), e in zip(axes, names + [("pressure_pa", "pressure, star region")],
                                 list(exact) + [exact[2]]):
        ax.plot(xs, e, "k-", lw=1.2, label="exact")
        ax.set_xlabel("x")
        ax.set_title(label)
    runs = [((2.5e-3,), "C0.", "summation (the case)"), ((0.625e-3,), "C1.", "summation (the case)"),
            ((0.3125e-3,), "C2.", "summation (the case)"),
            ((0.3125e-3, "--set", "fluid density=continuity"), "C3.", "continuity (Eq. 1)")]
    for args, style, density in runs:
        dx = args[0]
        tag = "_continuity" if len(args) > 1 else ""
        p = sorted_profile(run(exe, "verify_sod.prm", work / f"sod_{dx:g}{tag}", "--dx", repr(dx),
                               *args[1:]))
        label = f"SPH dx = {dx * 1e3:g} mm, {density}"
        for ax, (column, _) in zip(axes, names + [("pressure_pa", "")]):
            ax.plot(p["x_m"], p[column], style, ms=2.5, label=label)
    axes[3].set_xlim(-0.05, 0.4)
    axes[3].set_ylim(0.27, 0.33)
    axes[0].legend(fontsize=7)
    fig.suptitle("Sod shock tube, t = 0.2 (cases/verify_sod.prm): the continuity density holds a "
                 "pressure jump at the contact")
    fig.tight_layout()
    fig.savefig(figures / "sph_sod.png", dpi=120)
    plt.close(fig)


def plot_plate(exe, work, figures):
    fig, ax = plt.subplots(figsize=(7, 4))
    for v, color in ((200, "C0"), (500, "C1"), (1000, "C2")):
        out = run(exe, "verify_plate_impact.prm", work / f"plate_{v}",
                  "--set", f"plate impact/impact velocity={v}")
        p = sorted_profile(out)
        up = 0.5 * v
        us = 4570 + 1.4 * up
        expected = 7800 * us * up
        ax.plot(p["x_m"] * 1e3, p["pressure_pa"] / 1e9, ".", color=color, ms=2,
                label=f"SPH {v} m/s")
        front = (us - up) * 1e-6 * 1e3
        ax.plot([-front, -front, front, front], [0, expected / 1e9, expected / 1e9, 0], "-",
                color=color, lw=0.8, label=f"rho0 U_s u_p = {expected / 1e9:.2f} GPa")
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("pressure [GPa]")
    ax.set_title("Symmetric steel plate impact, t = 1 us, dx = 0.05 mm")
    ax.legend(fontsize=7, ncol=1, loc="upper left")
    fig.tight_layout()
    fig.savefig(figures / "sph_plate_impact.png", dpi=120)
    plt.close(fig)


def plot_detonation(exe, work, figures):
    """The case file's variable smoothing length (with the compression burn) against fixed h."""
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(12, 4))
    spacings = ((1e-3, "C0"), (0.5e-3, "C1"), (0.25e-3, "C2"), (0.125e-3, "C3"))
    for variable, style in ((True, "-"), (False, ":")):
        name = "variable h" if variable else "fixed h"
        for dx, color in spacings:
            out = run(exe, "verify_detonation.prm", work / f"det_{'vh' if variable else 'fh'}_{dx:g}",
                      "--dx", repr(dx), "--set",
                      f"variable smoothing length={'true' if variable else 'false'}")
            if not (out / "history.csv").exists():
                continue
            h = csv(out / "history.csv")
            bx.plot(h["time_s"] * 1e6, h["max_pressure_pa"] / 1e9, style, color=color, lw=1,
                    label=f"{name}, dx = {dx * 1e3:g} mm")
            if variable or dx == spacings[-1][0]:
                p = sorted_profile(out)
                ax.plot(p["x_m"] * 1e3, p["pressure_pa"] / 1e9, style, color=color, lw=1,
                        label=f"{name}, dx = {dx * 1e3:g} mm")
    for a in (ax, bx):
        a.axhline(29.5, color="k", ls="--", lw=0.8, label="P_CJ = 29.5 GPa")
    ax.axvline(7980 * 10e-6 * 1e3, color="gray", ls=":", lw=0.8, label="x = D t")
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("pressure [GPa]")
    ax.set_ylim(0, 35)
    ax.set_title("Comp B (LLNL) column, t = 10 us")
    ax.legend(fontsize=7)
    bx.set_xlabel("t [us]")
    bx.set_ylabel("max pressure [GPa]")
    bx.set_ylim(0, 35)
    bx.set_title("peak pressure: variable h (solid, the case file) and fixed h (dotted)")
    bx.legend(fontsize=6, ncol=2, loc="lower right")
    fig.tight_layout()
    fig.savefig(figures / "sph_detonation.png", dpi=120)
    plt.close(fig)


def plot_gurney(exe, work, figures):
    fig, ax = plt.subplots(figsize=(7, 4))
    for label, args, color in (("strength off", [], "C0"),
                               ("strength on (CS fit)", ["--set", "steel/hardening=CS fit"], "C1")):
        out = run(exe, "verify_gurney.prm", work / ("gurney_" + color), *args)
        h = csv(out / "history.csv")
        ax.plot(h["time_s"] * 1e6, h["ring_mean_radial_velocity_mps"], color=color, label=label)
    v = 2700 / np.sqrt(5.62 + 0.5)
    ax.axhline(v, color="k", ls="--", lw=0.8, label=f"Gurney {v:.0f} m/s")
    ax.axhspan(0.9 * v, 1.1 * v, color="k", alpha=0.07, label="+-10 %")
    ax.set_xlabel("t [us]")
    ax.set_ylabel("ring mean radial velocity [m/s]")
    ax.set_title("Plane-strain ring section, dx = 1 mm (cases/verify_gurney.prm)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(figures / "sph_gurney.png", dpi=120)
    plt.close(fig)


def snapshot_series(out, fields):
    """(time, {field: array}) of every snapshot, rows ordered by particle id."""
    import h5py

    series = []
    for name in sorted((out / "snapshots").glob("snapshot_*.h5")):
        with h5py.File(name, "r") as f:
            order = np.argsort(f["id"][:])
            series.append((float(f.attrs["time"]), {k: f[k][:][order] for k in fields}))
    return series


def plot_oscillating_plate(exe, work, figures):
    """Tip deflection at H/6 (3 periods) and H/8 (1.3 periods), as check_oscillating_plate.py."""
    length, thickness, rho, youngs, poisson, v_f = 0.2, 0.02, 1000.0, 2e6, 0.3975, 0.01
    k = 1.875 / length
    omega = np.sqrt(youngs * thickness**2 * k**4 / (12 * rho * (1 - poisson**2)))
    c0 = np.sqrt(youngs / (3 * (1 - 2 * poisson)) / rho)
    period = 2 * np.pi / omega
    fig, ax = plt.subplots(figsize=(8, 4))
    t = np.linspace(0, 3 * period, 600)
    ax.plot(t, 1e3 * v_f * c0 / omega * np.sin(omega * t), "k-", lw=0.8,
            label=f"thin-plate theory, T = {period:.4f} s")
    for across, periods, color in ((6, 3, "C0"), (8, 1.3, "C1")):
        dx = thickness / across
        out = run(exe, "verify_oscillating_plate.prm", work / f"plate_H{across}",
                  "--set", f"dx={dx!r}", "--end-time", repr(periods * period),
                  "--set", "snapshot interval=2.5e-3", "--set", "history interval=1e-3")
        series = snapshot_series(out, ["position"])
        x0 = series[0][1]["position"]
        tip = np.abs(x0[:, 0] - x0[:, 0].max()) < 1e-9
        ts = np.array([s[0] for s in series])
        ys = np.array([s[1]["position"][tip, 1].mean() for s in series])
        ax.plot(ts, ys * 1e3, ".-", color=color, ms=2, lw=0.8, label=f"SPH dx = H/{across}")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("tip deflection [mm]")
    ax.set_title("Oscillating plate (Gray et al. 2001), cases/verify_oscillating_plate.prm")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(figures / "sph_oscillating_plate.png", dpi=120)
    plt.close(fig)


def plot_taylor_bar(exe, work, figures):
    """Taylor bar at D/9 to 50 us (as check_taylor_bar.py): final shape and L(t), D(t)."""
    length, diameter = 25.4e-3, 7.62e-3
    dx = diameter / 9
    out = run(exe, "taylor_bar.prm", work / "taylor_bar", "--set", f"dx={dx!r}",
              "--end-time", "50e-6", "--set", "snapshot interval=2.5e-6",
              "--set", "history interval=0.5e-6")
    series = snapshot_series(out, ["position", "plastic_strain", "active"])
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(11, 5), gridspec_kw={"width_ratios": [1, 1.5]})
    _, last = series[-1]
    active = last["active"] > 0
    x, eps = last["position"][active], last["plastic_strain"][active]
    # All particles folded onto the r-z plane, r signed by x: both halves of the section.
    r = np.hypot(x[:, 0], x[:, 1]) * np.where(x[:, 0] < 0, -1, 1)
    order = np.argsort(eps)
    sc = ax.scatter(r[order] * 1e3, x[order, 2] * 1e3, c=eps[order], s=5, cmap="viridis")
    fig.colorbar(sc, ax=ax, label="plastic strain")
    half = diameter / 2 * 1e3
    ax.plot([-half, half, half, -half, -half], [0, 0, length * 1e3, length * 1e3, 0], "k--",
            lw=0.8, label="initial")
    ax.set_xlabel("r [mm] (signed by x)")
    ax.set_ylabel("z [mm]")
    ax.set_aspect("equal")
    ax.set_title(f"t = {series[-1][0] * 1e6:.0f} us, dx = D/9")
    ax.legend(fontsize=7, loc="upper right")
    times, lengths, diameters = [], [], []
    for t, f in series:
        a = f["active"] > 0
        p = f["position"][a]
        times.append(t * 1e6)
        lengths.append((p[:, 2].max() - p[:, 2].min() + dx) * 1e3)
        diameters.append((2 * np.hypot(p[:, 0], p[:, 1]).max() + dx) * 1e3)
    bx.plot(times, lengths, "C0.-", label="length (extent + dx)")
    bx.plot(times, diameters, "C1.-", label="largest diameter (2 r_max + dx)")
    bx.axhline(np.exp(-7800 * 208**2 / (2 * 792e6)) * length * 1e3, color="C0", ls=":", lw=0.8,
               label="Wilkins-Guinan, sigma = A (lower bound of the check)")
    bx.set_xlabel("t [us]")
    bx.set_ylabel("[mm]")
    bx.set_title("Taylor bar, 4340 (JC 1983) at 208 m/s, cases/taylor_bar.prm")
    bx.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(figures / "sph_taylor_bar.png", dpi=120)
    plt.close(fig)


FIGURES = {"sod": (plot_sod, "sph_sod.png"), "plate": (plot_plate, "sph_plate_impact.png"),
           "detonation": (plot_detonation, "sph_detonation.png"),
           "gurney": (plot_gurney, "sph_gurney.png"),
           "oscillating": (plot_oscillating_plate, "sph_oscillating_plate.png"),
           "taylor": (plot_taylor_bar, "sph_taylor_bar.png")}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--exe", default=str(ROOT / "build" / "bin" / "ringfrag-sph"))
    parser.add_argument("--out", default=str(ROOT / "docs" / "figures"))
    parser.add_argument("--work", default="/tmp/ringfrag_verification")
    parser.add_argument("--only", default=",".join(FIGURES))
    args = parser.parse_args()
    figures, work = Path(args.out), Path(args.work)
    figures.mkdir(parents=True, exist_ok=True)
    work.mkdir(parents=True, exist_ok=True)
    for name in args.only.split(","):
        plot, file_name = FIGURES[name.strip()]
        plot(args.exe, work, figures)
        print(f"wrote {figures / file_name}")


if __name__ == "__main__":
    main()
