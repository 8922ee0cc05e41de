#!/usr/bin/env python3
"""Oscillating elastic plate (Gray, Monaghan & Swift 2001, Comput. Methods Appl. Mech. Engrg.
190, 6641-6662): bending period and the tensile instability.

    check_oscillating_plate.py EXE SOURCE_DIR WORK_DIR

Runs cases/verify_oscillating_plate.prm twice, one thread each, side by side:
  coarse  H / 6 over 3 theoretical periods: the period from the tip's zero crossings, the
          lattice kept together (no tensile break-up), the energy, the tip amplitude;
  fine    H / 8 over 1.3 periods: the period again.
The SPH period converges at first order in dx (the bending stiffness of a plate a few particles
thick is too low by about one particle layer's share: measured T = 0.336, 0.328, 0.312, 0.299,
0.292 s at H/4, H/5, H/6, H/8, H/10), so the check extrapolates the two periods linearly to
dx -> 0 (Richardson, order 1) and compares that with thin-plate theory
    omega^2 = E H^2 k^4 / (12 rho (1 - nu^2)),  k L = 1.875   ->  T = 0.2541 s
(REFERENCE.md section 4). Tolerance 5 %.

The tip deflection is read from the snapshots (HDF5 dataset `position`): the run keeps particle
order (`sort interval = 0`), so snapshot index = particle id and the tip column found at t = 0
can be followed.
"""
import math
import pathlib
import subprocess
import sys
import time

import h5py
import numpy as np

from sph_check import finish  # noqa: E402

# Gray et al. 2001 plate, as in cases/verify_oscillating_plate.prm.
LENGTH, THICKNESS, RHO, YOUNGS, POISSON, KL, V_F = 0.2, 0.02, 1000.0, 2e6, 0.3975, 1.875, 0.01
K = KL / LENGTH
OMEGA = math.sqrt(YOUNGS * THICKNESS**2 * K**4 / (12 * RHO * (1 - POISSON**2)))
PERIOD = 2 * math.pi / OMEGA  # 0.2541 s
C0 = math.sqrt(YOUNGS / (3 * (1 - 2 * POISSON)) / RHO)  # 57.03 m/s

RUNS = {"coarse": (THICKNESS / 6, 3 * PERIOD), "fine": (THICKNESS / 8, 1.3 * PERIOD)}
TOLERANCE = 0.05


def run(exe, case, out, dx, end_time):
    out.mkdir(parents=True, exist_ok=True)
    # dx through --set: --dx passes through std::to_string (6 decimals).
    command = [exe, str(case), "-o", str(out), "--set", f"dx={dx!r}", "--end-time", repr(end_time),
               "--threads", "1", "--no-plot", "--set", "snapshot interval=2.5e-3",
               "--set", "history interval=1e-3", "--set", "sort interval=0"]
    log = open(out / "run.log", "w")
    return subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT), command


def snapshots(out):
    files = sorted((out / "snapshots").glob("snapshot_*.h5"))
    for name in files:
        with h5py.File(name, "r") as f:
            yield float(f.attrs["time"]), f["position"][:, :2]


def analyse(out, dx):
    """Tip history, zero crossings, lattice statistics of one run."""
    series = list(snapshots(out))
    t0, x0 = series[0]
    tip = np.where(np.abs(x0[:, 0] - x0[:, 0].max()) < 1e-9)[0]
    clamp = x0[:, 0] < 0
    free = ~clamp
    across = round(THICKNESS / dx)
    assert len(tip) == across, f"tip column has {len(tip)} particles, expected {across}"
    times, tip_y, nn_max, nn_min, few = [], [], [], [], []
    for t, x in series:
        # The clamp never moves: a reordering of the particles would show here first.
        assert np.array_equal(x[clamp], x0[clamp]), f"particles reordered at t = {t}"
        times.append(t)
        tip_y.append(x[tip, 1].mean())
        r = np.sqrt(((x[:, None, :] - x[None, :, :]) ** 2).sum(-1))
        np.fill_diagonal(r, np.inf)
        nearest = r.min(axis=1)[free] / dx
        nn_max.append(nearest.max())
        nn_min.append(nearest.min())
        few.append(int(((r < 1.5 * dx).sum(axis=1)[free] < 3).sum()))
    times, tip_y = np.array(times), np.array(tip_y)
    # Zero crossings of the tip deflection (linear interpolation); t = 0 is one (y = 0 there).
    crossings = [0.0]
    for i in range(1, len(tip_y)):
        a, b = tip_y[i - 1], tip_y[i]
        if (a > 0 >= b) or (a < 0 <= b):
            crossings.append(times[i - 1] + (times[i] - times[i - 1]) * a / (a - b))
    crossings = np.array(crossings)
    # c_k = c_0 + k T / 2: least squares over all crossings.
    k = np.arange(len(crossings))
    period = 2 * np.polyfit(k, crossings, 1)[0] if len(crossings) >= 3 else float("nan")
    return {"times": times, "tip_y": tip_y, "crossings": crossings, "period": period,
            "nn_max": np.array(nn_max), "nn_min": np.array(nn_min), "few": np.array(few)}


def energy(out):
    h = np.genfromtxt(out / "history.csv", delimiter=",", names=True)
    k0 = h["kinetic_energy_j"][0]
    deviation = (h["total_energy_j"] - h["total_energy_j"][0]) / k0
    return np.abs(deviation).max(), deviation[-1]


def main():
    exe, source, work = sys.argv[1], pathlib.Path(sys.argv[2]), pathlib.Path(sys.argv[3])
    case = source / "cases" / "verify_oscillating_plate.prm"
    start = time.time()
    jobs = {name: run(exe, case, work / name, dx, end) for name, (dx, end) in RUNS.items()}
    for name, (process, command) in jobs.items():
        if process.wait() != 0:
            print(f"FAIL: {' '.join(command)} exited with {process.returncode}; see "
                  f"{work / name / 'run.log'}")
            return 1
    wall = time.time() - start
    results = {name: analyse(work / name, RUNS[name][0]) for name in RUNS}
    failures = []

    print(f"thin-plate theory: omega = {OMEGA:.4f} rad/s, T = {PERIOD:.4f} s "
          f"(Gray et al. 2001; REFERENCE.md section 4)")
    for name, r in results.items():
        dx = RUNS[name][0]
        print(f"{name:6s} dx = H/{round(THICKNESS / dx)}: {len(r['crossings'])} zero crossings "
              f"{np.round(r['crossings'], 4).tolist()}, T = {r['period']:.4f} s "
              f"({r['period'] / PERIOD - 1:+.1%} of theory)")
    dc, df = RUNS["coarse"][0], RUNS["fine"][0]
    tc, tf = results["coarse"]["period"], results["fine"]["period"]
    extrapolated = tf + (tf - tc) * df / (dc - df)
    error = extrapolated / PERIOD - 1
    print(f"first-order extrapolation to dx -> 0: T = {extrapolated:.4f} s ({error:+.1%}), "
          f"tolerance {TOLERANCE:.0%}")
    if not abs(error) < TOLERANCE:
        failures.append(f"extrapolated period {extrapolated:.4f} s is {error:+.1%} off theory")
    if not tc > tf:
        failures.append(f"period does not converge: coarse {tc:.4f} s, fine {tf:.4f} s")

    # Tensile instability (coarse run, 3 periods): particles clump in pairs and the plate breaks
    # up into strands. Measured with artificial stress 0.3: nearest-neighbour distance in
    # [0.97, 1.01] dx; with it off the pairs close to 0.82 dx within the first period.
    c = results["coarse"]
    print(f"coarse run over {c['times'][-1]:.3f} s: nearest-neighbour distance "
          f"{c['nn_min'].min():.3f} .. {c['nn_max'].max():.3f} dx; particles with < 3 "
          f"neighbours within 1.5 dx: {c['few'][0]} at t = 0, at most {c['few'].max()}")
    if not c["nn_max"].max() < 1.5:
        failures.append(f"plate breaks up: a particle's nearest neighbour at "
                        f"{c['nn_max'].max():.2f} dx")
    if not c["nn_min"].min() > 0.9:
        failures.append(f"tensile instability: particles pair up at {c['nn_min'].min():.2f} dx")
    if c["few"].max() > c["few"][0]:
        failures.append("isolated particles appear (fewer than 3 neighbours within 1.5 dx)")

    # Amplitude: linear theory releases the mode with tip speed V_f c0, so the amplitude is
    # V_f c0 / omega with the plate's own omega (2 pi / measured T).
    amplitude = 0.5 * (c["tip_y"].max() - c["tip_y"].min())
    expected = V_F * C0 * tc / (2 * math.pi)
    print(f"tip amplitude {amplitude * 1e3:.2f} mm, V_f c0 T_SPH / (2 pi) = "
          f"{expected * 1e3:.2f} mm ({amplitude / expected - 1:+.1%})")
    if not abs(amplitude / expected - 1) < 0.1:
        failures.append(f"tip amplitude {amplitude:.4f} m, expected {expected:.4f} m +- 10 %")

    # Energy: conserved to round-off by the compatible energy equation, which charges each
    # particle with the work of every pair force (the artificial stress included) over the
    # half kicks that applied it (docs/sph.md, "The compatible energy equation"; measured
    # 6e-15 of the initial kinetic energy, against 2e-3 with the trapezoidal energy equation).
    worst, last = energy(work / "coarse")
    print(f"total energy: max deviation {worst:.3g}, final {last:+.3g} of the initial kinetic "
          f"energy")
    if not (worst < 1e-9 and abs(last) < 1e-9):
        failures.append(f"energy: max deviation {worst:.3f}, final {last:+.3f} of kinetic")

    print(f"runs: {wall:.1f} s wall (side by side, one thread each)")
    return finish(failures)


if __name__ == "__main__":
    sys.exit(main())
