#!/usr/bin/env python3
"""The recorded ring load (`bore/loading = recorded load`, shared_materials/ring_load_table.hpp)
in both solvers, at a coarse size (dx = h = 3 mm).

Independent values:
1. Newton, rigid translation: a hand-written table with the same axial specific force g0 on
   every cell, ramped linearly from 0 at t = 0 to g0 at t_r = 1 us and then held. Every piece of
   the ring gets the same acceleration, so the ring translates without deforming: at t >= t_r its
   axial velocity is g0 (t - t_r / 2), its kinetic energy (1/2) M v^2 with M the ring's mass,
   rho0 pi (ro^2 - ri^2) h = 7800 x 1.4296e-3 x 9.5e-3 = 0.10593 kg (REFERENCE.md, the Mie-
   Gruneisen reference density), and the external work equals that kinetic energy (no strain
   energy; the FE's mesh is a 50-sided polygon around, whose mass is 0.26 % less: M_polygon =
   rho0 (n / 2) sin(2 pi / n) (ro^2 - ri^2) h). Run to 10 us (30 steps of about 0.3 us: the
   leapfrog's O(dt^2) error in the work is then below 0.1 %). Accept the kinetic energy and the
   work within 0.5 % in the SPH and the FE run, and a
   mean radial velocity below 1e-3 of the axial one (a load applied along the wrong axis, to a
   part of the ring only, or with the wrong mass fails it).
2. The recording and its replay: the ring on its charge writes ring_load.csv with the header
   time_s,r0_m,z0_m,radial_m_s2,axial_m_s2 over round((ro - ri) / dx) x round(h / dx) = 3 x 3
   cells at the cylindrical layout's layer centres (ri + (i + 1/2)(ro - ri)/3, (k + 1/2) h / 3),
   0 at t = 0. The table is the products' pair force on the material of each cell over its mass,
   so by momentum balance the ring alone driven by it moves as the ring on its charge: mean
   radial velocity within 1.5 % relative L2 over the run in SPH (same particles, the force averaged
   around the ring and over each history interval; measured 0.91 % at 3 mm, 0.19 % at 1.5 mm) and within 3 % in the FE (issue 12's
   acceptance), with no element eroded (damage off).
usage: check_recorded_load.py SPH_EXE SOURCE_DIR WORK_DIR FEM_EXE
"""
import csv
import math
import sys
from pathlib import Path

import numpy as np

from sph_check import finish, run

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "fem"))
from fem_check import run as run_fem  # noqa: E402

RI, RO, H, RHO0, DX = 19.05e-3, 28.6e-3, 9.5e-3, 7800.0, 3e-3
G0, RAMP, END = 2e6, 1e-6, 10e-6
MASS = RHO0 * math.pi * (RO ** 2 - RI ** 2) * H
# The FE mesh is a polygon of n = round(pi (ri + ro) / h) = 50 sides around (fem/mesh.cpp): its
# annulus is (n / 2) sin(2 pi / n) (ro^2 - ri^2), 0.26 % less than the circle's.
N_AROUND = round(math.pi * (RI + RO) / DX)
MASS_POLYGON = RHO0 * 0.5 * N_AROUND * math.sin(2 * math.pi / N_AROUND) * (RO ** 2 - RI ** 2) * H


def write_uniform_axial_table(path):
    r0 = [RI + (i + 0.5) * (RO - RI) / 3 for i in range(3)]
    z0 = [(k + 0.5) * H / 3 for k in range(3)]
    with open(path, "w") as f:
        f.write("time_s,r0_m,z0_m,radial_m_s2,axial_m_s2\n")
        for t in (0.0, RAMP, 1.0):
            for r in r0:
                for z in z0:
                    f.write(f"{t:.9g},{r:.9g},{z:.9g},0,{G0 * min(t / RAMP, 1.0):.9g}\n")


def history(run_dir):
    return np.genfromtxt(run_dir / "history.csv", delimiter=",", names=True)


def check_translation(label, run_dir, summary, mass, failures):
    h = history(run_dir)
    t = h["time_s"][-1]
    v = G0 * (t - 0.5 * RAMP)
    expected = 0.5 * mass * v * v
    kinetic = h["kinetic_energy_j"][-1]
    v_r = h["ring_mean_radial_velocity_mps"][-1]
    # The work: the FE writes it; the SPH's energy error (total energy against initial energy
    # plus work) then says whether it equals the kinetic energy.
    work = h["external_work_j"][-1] if "external_work_j" in h.dtype.names else None
    print(f"{label}: at {t * 1e6:.3f} us kinetic energy {kinetic:.3f} J, Newton (1/2) M v^2 = "
          f"{expected:.3f} J (v = {v:.3f} m/s); external work "
          f"{'-' if work is None else f'{work:.3f} J'}, energy error "
          f"{summary['energy_error_rel']:.2e}; mean radial velocity {v_r:.2e} m/s")
    if abs(kinetic / expected - 1) > 0.005:
        failures.append(f"{label}: kinetic energy {kinetic:.4f} J, Newton {expected:.4f} J")
    if work is not None and abs(work / expected - 1) > 0.005:
        failures.append(f"{label}: external work {work:.4f} J, Newton {expected:.4f} J")
    if summary["energy_error_rel"] > 0.005:
        failures.append(f"{label}: energy error {summary['energy_error_rel']:.4f} > 0.005")
    if abs(v_r) > 1e-3 * v:
        failures.append(f"{label}: mean radial velocity {v_r:.3g} m/s under an axial load")


def velocity_l2(reference, other):
    v_ref = reference["ring_mean_radial_velocity_mps"]
    v = np.interp(reference["time_s"], other["time_s"], other["ring_mean_radial_velocity_mps"])
    return math.sqrt(np.sum((v - v_ref) ** 2) / np.sum(v_ref ** 2))


def check_recording(path, failures):
    with open(path) as f:
        rows = list(csv.reader(f))
    header, data = rows[0], np.array(rows[1:], dtype=float)
    if header != ["time_s", "r0_m", "z0_m", "radial_m_s2", "axial_m_s2"]:
        failures.append(f"ring_load.csv header {header}")
    first = data[data[:, 0] == data[0, 0]]
    r0 = [RI + (i + 0.5) * (RO - RI) / 3 for i in range(3)]
    z0 = [(k + 0.5) * H / 3 for k in range(3)]
    expected = np.array([[r, z] for r in r0 for z in z0])
    if first.shape[0] != 9 or not np.allclose(first[:, 1:3], expected, rtol=0, atol=1e-9):
        failures.append(f"ring_load.csv cells {first[:, 1:3].tolist()}, expected {expected}")
    if np.any(first[:, 3:] != 0):
        failures.append("ring_load.csv: a load at t = 0")


def main():
    exe, source, work, fem = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3]), sys.argv[4]
    work.mkdir(parents=True, exist_ok=True)
    case = source / "cases" / "ring_1x1_pressure.prm"
    failures = []

    table = work / "uniform_axial.csv"
    write_uniform_axial_table(table)
    load = ["--set", "bore/loading=recorded load", "--set", f"bore/load file={table.resolve()}",
            "--set", "steel/damage=none", "--end-time", f"{END}"]
    summary = run(exe, case, work / "sph_translation", "--dx", f"{DX}", *load)
    check_translation("SPH", work / "sph_translation", summary, MASS, failures)
    summary = run_fem(fem, case, work / "fem_translation", "--h", f"{DX}", *load)
    check_translation("FE", work / "fem_translation", summary, MASS_POLYGON, failures)

    end = 12e-6
    off = ["--set", "steel/damage=none", "--end-time", f"{end}"]
    run(exe, source / "cases" / "ring_1x1.prm", work / "charge", "--dx", f"{DX}", *off)
    recorded = (work / "charge" / "ring_load.csv").resolve()
    check_recording(recorded, failures)
    replay = [*off, "--set", "bore/loading=recorded load", "--set", f"bore/load file={recorded}"]
    run(exe, case, work / "sph_replay", "--dx", f"{DX}", *replay)
    summary = run_fem(fem, case, work / "fem_replay", "--h", f"{DX}", *replay)
    charge = history(work / "charge")
    for label, run_dir, limit in (("SPH", "sph_replay", 0.015), ("FE", "fem_replay", 0.03)):
        l2 = velocity_l2(charge, history(work / run_dir))
        print(f"{label} replay: mean radial velocity L2 {l2:.4f} to the charge run over "
              f"0-{end * 1e6:.0f} us (allowed {limit})")
        if not l2 < limit:
            failures.append(f"{label} replay: velocity L2 {l2:.4f} >= {limit}")
    if summary["n_eroded"] != 0:
        failures.append(f"FE replay: {summary['n_eroded']} elements eroded with damage off")
    return finish(failures)


if __name__ == "__main__":
    sys.exit(main())
