#!/usr/bin/env python3
"""Tabulated bore pressure (issue 4 loading mode (b)) in the SPH 'ring pressure' scene, and the
bore_pressure.csv that the 'ring' scene (explosive modelled) records, at dx = 3 mm.

Independent values:
1. Table = analytic loading. With `bore/initial radius = 10` m the analytic loading's relative
   volume V = (r / 10 m)^2 is floored at 1, so behind the front p = p_s(1) (the JWL isentrope's
   constant-volume state, computed here from the JWL constants as in check_ring_pressure.py),
   p = 0 before it: p(t, z) = p_s(1) H(t - (z - z0) / D), independent of the bore radius. A table
   sampled from that formula here (irregular in time: 2 ns steps while the front crosses the
   ring) must drive the ring the same way: ringfrag-compare's relative L2 difference of the
   radial velocity < 1 % and of the hoop stress < 5 % (the front smeared over one table step).
2. Impulse: the table run's radial momentum at t1 = (h - z0) / D + 1 us against the applied
   impulse I = p_s(1) 2 pi ri h (t1 - t_mid) (t_mid the mean lighting time; no strength, no
   damage). The pressure stays p_s(1) here (no widening loss as in check_ring_pressure.py), and
   in the compressed wall the hoop stress adds to the radial momentum: d/dt sum m v_r =
   p 2 pi ri h - 2 pi h int sigma_tt dr with sigma_tt = -p < 0 behind the wave. A plane wave at
   U_s = c0 + S1 u_p (4570 + 1.4 * 250 m/s) with p behind it gives at most the ratio
   1 + U_s (t1 - t_mid) / (2 ri) = 1.20 (release from the outer and axial faces lowers it):
   accept 0.98 .. that bound.
3. Recording: the ring on its charge writes bore_pressure.csv with the header time_s,z_m,
   pressure_pa, the same z set at every time, bins as docs/sph.md defines them: the ring
   particles' z range plus dx/2 at each end cut into round(extent / dx) equal bins. The
   cylindrical layout's steel layers sit at (l + 1/2) h / n_z, n_z = round(h / dx) = 3, so the
   bins are 3 of 3.111 mm from 0.083 mm, centred at z = 1.639, 4.750, 7.861 mm (on the cubic
   lattice, the default until issue 13: 1.5, 4.5, 7.5 mm), p = 0 at t = 0, p < 1 % of P_CJ
   before the front is within 2 h (kernel support, h = 1.2 dx) of a bin's lower edge, and a peak
   of 0.5 .. 3 p_s(1) in every bin once the front has passed.
4. Replay: the recording is the products' pair force on the ring per bin (docs/sph.md), so by
   momentum balance the ring alone, driven by it with `bore/loading = table`, moves as the ring
   on its charge: mean radial velocity within 3 % relative L2 over the run (issue 12's
   acceptance for the replay; the differences left are where in the bin the force acts and the
   components other than the radial one, which the table does not hold).
usage: check_ring_pressure_table.py EXE SOURCE_DIR WORK_DIR
"""
import csv
import math
import subprocess
import sys
from pathlib import Path

import numpy as np

from check_ring_pressure import isentrope_constant_volume_pressure
from sph_check import finish, run

RI, H, Z0, D, P_CJ, DX = 19.05e-3, 9.5e-3, -45e-3, 8250.0, 29.2e9, 3e-3


def write_front_table(path, p1, end):
    """p_s(1) behind the front, 0 before it, at z every 0.1 mm over the ring."""
    z = np.linspace(0, H, 96)
    light = (z - Z0) / D
    times = np.concatenate([[0.0], np.arange(light[0] - 20e-9, light[-1] + 20e-9, 2e-9), [end]])
    with open(path, "w") as f:
        f.write("# p_s(1) H(t - (z - z0)/D), check_ring_pressure_table.py\ntime_s,z_m,pressure_pa\n")
        for t in times:
            for zj, tl in zip(z, light):
                f.write(f"{t:.12g},{zj:.12g},{p1 if t >= tl else 0.0:.12g}\n")


def read_table(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    return rows[0], np.array(rows[1:], dtype=float)


def main():
    exe, source, work = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3])
    work.mkdir(parents=True, exist_ok=True)
    case = source / "cases" / "ring_1x1_pressure.prm"
    p1 = isentrope_constant_volume_pressure()
    t_mid, t1 = (0.5 * H - Z0) / D, (H - Z0) / D + 1e-6
    common = ["--dx", f"{DX}", "--end-time", f"{t1:.9g}", "--set", "steel/hardening=none",
              "--set", "steel/damage=none", "--set", "history interval=0.05e-6"]
    failures = []

    # 1. and 2.: table sampled from the radius-independent analytic loading.
    run(exe, case, work / "analytic", *common, "--set", "bore/initial radius=10")
    table = work / "front_table.csv"
    write_front_table(table, p1, 1.0)
    summary = run(exe, case, work / "table", *common, "--set", "bore/loading=table",
                  "--set", f"bore/table file={table.resolve()}")
    compare = subprocess.run([sys.executable, str(source / "compare" / "ringfrag-compare"),
                              str(work / "analytic"), str(work / "table"), "-o",
                              str(work / "compare"), "--tolerance", "0.01,0.05"],
                             capture_output=True, text=True)
    print(compare.stdout)
    if compare.returncode != 0:
        failures.append("table and analytic loading differ:\n" + compare.stderr)
    hist = np.genfromtxt(work / "table" / "history.csv", delimiter=",", names=True)
    momentum = summary["ring_mass_kg"] * hist["ring_mean_radial_velocity_mps"][-1]
    impulse = p1 * 2 * math.pi * RI * H * (hist["time_s"][-1] - t_mid)
    ratio = momentum / impulse
    print(f"table run: radial momentum {momentum:.3f} kg m/s, impulse {impulse:.3f}, "
          f"ratio {ratio:.3f} (allowed 0.98 .. {1 + 4920 * (t1 - t_mid) / (2 * RI):.3f})")
    upper = 1 + (4570 + 1.4 * 250) * (t1 - t_mid) / (2 * RI)
    if not 0.98 <= ratio <= upper:
        failures.append(f"table run: momentum / impulse = {ratio:.3f} outside [0.98, {upper:.3f}]")

    # 3. The recording of the ring on its charge, and its replay, with the steel's h at 1.2 dx:
    # at this dx the rings' 1.5 dx (a 9 mm support) spans the whole 9.5 mm wall, and the
    # products' pair force reaches every layer, where a bore table cannot put it (at 1.5 mm the
    # bore-table replay differs by 4.7 % at 1.2 dx and 7.2 % at 1.5 dx: docs/sph.md, "Recorded
    # bore loading"; the replay the cross-check uses, ring_load.csv, holds at any h:
    # check_recorded_load.py). What is checked here is the recording and its momentum balance.
    end = 9e-6
    kernel = ["--set", "steel/sph/smoothing length factor=1.2"]
    run(exe, source / "cases" / "ring_1x1.prm", work / "ring", "--dx", f"{DX}",
        "--end-time", f"{end}", *kernel)
    header, rows = read_table(work / "ring" / "bore_pressure.csv")
    if header != ["time_s", "z_m", "pressure_pa"]:
        failures.append(f"bore_pressure.csv header {header}")
    times = np.unique(rows[:, 0])
    z_bins = rows[rows[:, 0] == times[0], 1]
    n_z = round(H / DX)
    extent = H - H / n_z + DX  # layer centres from h / (2 n_z) to h - h / (2 n_z), plus dx
    count = round(extent / DX)
    expected = H / (2 * n_z) - 0.5 * DX + (np.arange(count) + 0.5) * extent / count
    if not np.allclose(z_bins, expected, rtol=0, atol=1e-9):
        failures.append(f"bins at z = {z_bins}, expected {expected}")
    if len(rows) != len(times) * len(z_bins) or not all(
            np.array_equal(rows[rows[:, 0] == t, 1], z_bins) for t in times):
        failures.append("bore_pressure.csv: not the same z set at every time")
    for zb in z_bins:
        at = rows[rows[:, 1] == zb]
        early = at[at[:, 0] < (zb - 0.5 * DX - 2.4 * DX - Z0) / D]
        late = at[at[:, 0] > (zb - Z0) / D]
        peak = late[:, 2].max() if len(late) else 0.0
        print(f"bin z = {zb * 1e3:.1f} mm: max before the front {early[:, 2].max() / 1e9:.3g} GPa,"
              f" peak after it {peak / 1e9:.3g} GPa (p_s(1) = {p1 / 1e9:.3g} GPa)")
        if at[0, 2] != 0 or early[:, 2].max() >= 0.01 * P_CJ:
            failures.append(f"bin z = {zb}: pressure before the front arrives")
        if not 0.5 * p1 <= peak <= 3 * p1:
            failures.append(f"bin z = {zb}: peak {peak / 1e9:.3g} GPa outside 0.5 .. 3 p_s(1)")
    replay = work / "replay"
    run(exe, case, replay, "--dx", f"{DX}", "--end-time", f"{end}", "--set", "bore/loading=table",
        "--set", f"bore/table file={(work / 'ring' / 'bore_pressure.csv').resolve()}", *kernel)
    charge = np.genfromtxt(work / "ring" / "history.csv", delimiter=",", names=True)
    alone = np.genfromtxt(replay / "history.csv", delimiter=",", names=True)
    v_charge = charge["ring_mean_radial_velocity_mps"]
    v_alone = np.interp(charge["time_s"], alone["time_s"], alone["ring_mean_radial_velocity_mps"])
    l2 = math.sqrt(np.sum((v_alone - v_charge) ** 2) / np.sum(v_charge ** 2))
    print(f"replayed recording: mean radial velocity {v_alone[-1]:.1f} m/s at {end * 1e6:.0f} us "
          f"(with the charge {v_charge[-1]:.1f} m/s), relative L2 over the run {l2:.4f}")
    if not l2 < 0.03:
        failures.append(f"replayed recording: velocity L2 {l2:.4f} to the charge run >= 0.03")
    return finish(failures)


if __name__ == "__main__":
    sys.exit(main())
