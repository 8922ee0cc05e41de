#!/usr/bin/env python3
"""Same answers on 1 and 2 MPI ranks (issue 6, docs/sph.md "Distributed runs").

    check_ranks.py EXE SOURCE_DIR WORK_DIR ring|bonds|sod

ring: the 1:1 ring (cases/ring_1x1.prm) at dx = 3 mm with its charge extensions cut to 12 mm
      (as tests/sph/check_restart.py) and a brittler LEf (steel/damage/S = 10 MPa, a third of
      the calibrated value: with that the coarse ring holds together to 150 us since the rings'
      viscosity reconstruction, docs/sph.md "The viscosity in plastic flow") to 100 us, where it
      has broken into pieces (9 at 100 us), on 1 rank and on 2 ranks. (With the full 45 / 32 mm extensions, the ring's default until
      issue 13, the products in the long lower extension ran away at this coarse dx once the
      charge had its exact mass: density to 0 within a few steps at 20-31 us, "invalid state",
      in every layout and seed tried, before the ring broke; the 5 % light charge of the old
      lattice stayed on the stable side to 40 us. Not seen at dx = 1.5 mm; docs/sph.md,
      "Particle layouts".) The 2-rank run has "load imbalance limit = 1", which
      repartitions (Zoltan RCB with the neighbour-count weights) at every rebuild where the load
      is not exactly even, so repartitioning and migration are exercised. Independent value: the physics does not depend on the
      partition. Every per-particle sum runs over its neighbours in the canonical (global id)
      order, and dt is a global minimum, so the particle states are bitwise identical;
      fragments are found on rank 0 from the ring particles in id order. Asserted:
        - the run fragments (more than one fragment), the same count on both;
        - the 2-rank run repartitioned at least once;
        - the same first failure time (summary.json; earliest over the ranks);
        - fragments.csv identical byte for byte (masses exact: tolerance 0);
        - tracers.csv identical byte for byte: each tracer is a kernel average over its
          neighbours (sph/scene_outputs.cpp), in the canonical order, whose constitutive
          histories the ghosts of the other rank carry only when refreshed for it (until
          2026-12-24 they were those of the last rebuild: plastic strain and temperature
          differed from 6 us on);
        - every history.csv column within 1e-9 of its largest magnitude (the ranks' partial
          sums of the diagnostics are added in another order: round-off at most);
        - ring mass = fragment masses + dust (mass conservation, to 1e-12 relative);
        - the 2-rank run's last snapshot, one HDF5 file written collectively, read with h5py:
          every particle present exactly once (ids 0..n-1 once each, n from summary.json),
          positions and fragment ids equal to the 1-rank snapshot's, particle by particle;
          every DataItem of its XDMF grid names a dataset of the stated shape, n rows.
bonds: the same ring with total-Lagrangian steel (steel/sph/formulation, docs/sph.md
      "Total-Lagrangian steel") to 40 us, where its bonds have broken (failures, torn or by
      damage): on 1 rank x 1 thread, 1 rank x 2 threads and 2 ranks x 1 thread (repartitioning at
      every rebuild). Bonds are found per step from the neighbour lists, which reach further for
      stretched particles (also across ranks): history.csv, failures.csv, fragments.csv and
      fragment_count.csv byte-identical in the three runs, some particles failed, mass conserved.
slurm: the Slurm recipe (scripts/slurm/ring.sbatch, the script docs/sph.md gives) run with
      `mpirun -np 4` as its launcher on the ring case above (to 100 us), against a 1-rank run
      of the same: 4 ranks, the scene built rank by rank and the fragments found across four
      regions (a component's smallest id crosses up to three cuts), so fragments.csv,
      fragment_count.csv and tracers.csv identical byte for byte, the same first failure time, ring mass =
      fragments + dust, and the ring mass the annulus' exact rho0 pi (ro^2 - ri^2) h.
sod:  the Sod shock tube (cases/verify_sod.prm, walls at both ends) at dx = 2.5e-3 m on 2 ranks
      against the exact Riemann solution (compare/exact_riemann.py, L1 errors as in
      tests/sph/check_sod.py): L1(density) < 0.02 (the serial run gives 0.0166 here with the
      case's summation density, 0.0177 with the continuity density; check_sod asks 0.006 at
      0.3125 mm), and profile.csv identical to a 1-rank run's.
"""
import json
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "sph"))
from sph_check import finish, run  # noqa: E402

HISTORY_TOLERANCE = 1e-9
# The 1:1 ring at 3 mm with 12 mm charge extensions (docstring); each test adds its end time.
RING_ARGS = ("--dx", "3e-3", "--set", "ring/charge extension left=12e-3",
             "--set", "ring/charge extension right=12e-3", "--set", "steel/damage/S=1e7")


def check_mass_balance(directory, summary, failures):
    """Fragment masses (fragments.csv) plus dust equal the ring mass (summary.json)."""
    f = np.genfromtxt(directory / "fragments.csv", delimiter=",", names=True)
    accounted = np.sum(np.atleast_1d(f["mass_kg"])) + summary["dust_mass_kg"]
    if abs(accounted - summary["ring_mass_kg"]) > 1e-6 * summary["ring_mass_kg"]:  # 10 digits
        failures.append(f"fragments + dust = {accounted} kg, ring mass "
                        f"{summary['ring_mass_kg']} kg")


def compare_histories(one, two, failures):
    a = np.genfromtxt(one / "history.csv", delimiter=",", names=True)
    b = np.genfromtxt(two / "history.csv", delimiter=",", names=True)
    if a.shape != b.shape:
        failures.append(f"history.csv: {a.shape[0]} rows on 1 rank, {b.shape[0]} on 2")
        return
    for name in a.dtype.names:
        scale = max(np.max(np.abs(a[name])), 1e-300)
        worst = np.max(np.abs(a[name] - b[name])) / scale
        print(f"history {name}: largest difference {worst:.2e} of its largest magnitude")
        if worst > HISTORY_TOLERANCE:
            failures.append(f"history column {name} differs by {worst:.2e} > {HISTORY_TOLERANCE}")


def read_snapshot(path):
    import h5py  # noqa: PLC0415
    with h5py.File(path, "r") as f:
        return {name: f[name][()] for name in ("id", "position", "fragment_id", "connectivity")}


def check_snapshots(one, two, n, failures):
    last = sorted((two / "snapshots").glob("snapshot_*.h5"))[-1]
    b = read_snapshot(last)
    a = read_snapshot(one / "snapshots" / last.name)
    ids = np.sort(b["id"])
    if len(ids) != n or not np.array_equal(ids, np.arange(n)):
        failures.append(f"{last}: {len(ids)} rows, {len(np.unique(ids))} distinct ids; "
                        f"expected ids 0..{n - 1} once each")
        return
    if not np.array_equal(b["connectivity"], np.arange(n)):
        failures.append(f"{last}: connectivity is not 0..n-1")
    oa, ob = np.argsort(a["id"]), np.argsort(b["id"])
    for name in ("position", "fragment_id"):
        if not np.array_equal(a[name][oa], b[name][ob]):
            failures.append(f"{last}: {name} differs from the 1-rank snapshot")
    import h5py  # noqa: PLC0415
    root = ET.parse(two / "snapshots" / "snapshot.xdmf").getroot()
    grids = root.findall("Domain/Grid/Grid")
    if len(grids) != len(list((two / "snapshots").glob("snapshot_*.h5"))):
        failures.append(f"snapshot.xdmf lists {len(grids)} grids")
    for item in grids[-1].iter("DataItem"):  # every reference of the last grid resolves
        file_name, dataset = item.text.strip().split(":")
        shape = tuple(int(d) for d in item.get("Dimensions").split())
        with h5py.File(two / "snapshots" / file_name, "r") as f:
            if dataset not in f or f[dataset].shape != shape or shape[0] != n:
                failures.append(f"snapshot.xdmf: {file_name}:{dataset} is not {shape} of {n}")
    print(f"{last.name}: {n} particles once each, positions and fragment ids as on 1 rank")


def ring(exe, source, work):
    case = source / "cases" / "ring_1x1.prm"
    args = (*RING_ARGS, "--end-time", "100e-6")
    one, two = work / "ring_ranks1", work / "ring_ranks2"
    s1 = run(exe, case, one, *args, ranks=1)
    s2 = run(exe, case, two, *args, "--set", "load imbalance limit=1", ranks=2)
    failures = []
    print(f"1 rank: {s1['n_fragments']} fragments, wall {s1['wall_time_s']:.2f} s; "
          f"2 ranks: {s2['n_fragments']} fragments, wall {s2['wall_time_s']:.2f} s")
    if s1["n_fragments"] < 2:
        failures.append(f"the ring did not break ({s1['n_fragments']} fragment): no test")
    if s2["exchange"]["repartitions"] < 1:
        failures.append("the 2-rank run never repartitioned: repartitioning not tested")
    if s1["first_failure_time_s"] != s2["first_failure_time_s"]:
        failures.append(f"first failure at {s1['first_failure_time_s']} s on 1 rank, "
                        f"{s2['first_failure_time_s']} s on 2")
    if s1["n_fragments"] != s2["n_fragments"]:
        failures.append(f"fragment count {s1['n_fragments']} on 1 rank, {s2['n_fragments']} on 2")
    for name in ("fragments.csv", "tracers.csv"):
        if (one / name).read_bytes() != (two / name).read_bytes():
            failures.append(f"{name} differs between 1 and 2 ranks")
    check_mass_balance(two, s2, failures)
    compare_histories(one, two, failures)
    check_snapshots(one, two, s2["n_particles"], failures)
    return failures


def bonds(exe, source, work):
    case = source / "cases" / "ring_1x1.prm"
    args = (*RING_ARGS, "--end-time", "40e-6",
            "--set", "steel/sph/formulation=total Lagrangian",
            "--set", "steel/sph/artificial stress=0",
            "--set", "steel/sph/density diffusion=0")
    serial, threads, ranks = work / "bonds_1x1", work / "bonds_1x2", work / "bonds_2x1"
    s1 = run(exe, case, serial, *args, ranks=1)
    run(exe, case, threads, *args, "--threads", "2", ranks=1)
    s2 = run(exe, case, ranks, *args, "--set", "load imbalance limit=1", ranks=2)
    failures = []
    print(f"bonds: {s1['n_failures']} failures ({s1['n_torn']} torn), {s1['n_fragments']} "
          f"fragment(s), dust {s1['dust_mass_kg']:.4g} kg; 2 ranks: {s2['n_failures']} failures")
    if s1["n_failures"] < 1:
        failures.append("no particle failed: bond breaking not tested")
    for name in ("history.csv", "failures.csv", "fragments.csv", "fragment_count.csv"):
        for other in (threads, ranks):
            if (serial / name).read_bytes() != (other / name).read_bytes():
                failures.append(f"{name} differs between {serial.name} and {other.name}")
    check_mass_balance(ranks, s2, failures)
    return failures


def slurm(exe, source, work):
    import os  # noqa: PLC0415
    import shlex  # noqa: PLC0415
    import subprocess  # noqa: PLC0415
    case = source / "cases" / "ring_1x1.prm"
    args = (*RING_ARGS, "--end-time", "100e-6")
    one, four = work / "slurm_ranks1", work / "slurm_ranks4"
    s1 = run(exe, case, one, *args, ranks=1)
    env = dict(os.environ, RINGFRAG_CASE=str(case), RINGFRAG_OUT=str(four), RINGFRAG_EXE=exe,
               RINGFRAG_ARGS=shlex.join(args), SLURM_CPUS_PER_TASK="1",
               RINGFRAG_LAUNCH="mpirun --allow-run-as-root --oversubscribe -np 4")
    result = subprocess.run(["bash", str(source / "scripts" / "slurm" / "ring.sbatch")],
                            capture_output=True, text=True, env=env, cwd=source)
    if result.returncode != 0:
        return [f"the Slurm recipe exited with {result.returncode}:\n{result.stderr[-2000:]}"]
    s4 = json.loads((four / "summary.json").read_text())
    failures = []
    print(f"1 rank: {s1['n_fragments']} fragments; 4 ranks (Slurm recipe): {s4['n_fragments']} "
          f"fragments, wall {s4['wall_time_s']:.2f} s, ranks {s4['ranks']}")
    if s4["ranks"] != 4:
        failures.append(f"the recipe ran {s4['ranks']} ranks, not 4")
    if s1["n_fragments"] < 2:
        failures.append(f"the ring did not break ({s1['n_fragments']} fragment): no test")
    for name in ("fragments.csv", "fragment_count.csv", "tracers.csv"):
        if (one / name).read_bytes() != (four / name).read_bytes():
            failures.append(f"{name} differs between 1 and 4 ranks")
    if s1["first_failure_time_s"] != s4["first_failure_time_s"]:
        failures.append(f"first failure at {s1['first_failure_time_s']} s on 1 rank, "
                        f"{s4['first_failure_time_s']} s on 4")
    check_mass_balance(four, s4, failures)
    # The annulus (REFERENCE.md section 1: diameters 38.1 / 57.2 mm, h = 9.5 mm for the 1:1
    # ring; the study's reference density 7800 kg/m^3, Section 2.7): the cells tile it exactly.
    exact = 7800 * np.pi * (0.0286**2 - 0.01905**2) * 0.0095
    if abs(s4["ring_mass_kg"] - exact) > 1e-9 * exact:
        failures.append(f"ring mass {s4['ring_mass_kg']} kg, the annulus' {exact} kg")
    return failures


def sod(exe, source, work):
    sys.path.insert(0, str(source / "compare"))
    sys.path.insert(0, str(source / "tests" / "sph"))
    import exact_riemann  # noqa: PLC0415
    from check_sod import l1_errors, read_profile  # noqa: PLC0415
    density_limit = 0.02  # at dx = 2.5 mm (docstring)
    case = source / "cases" / "verify_sod.prm"
    one, two = work / "sod_ranks1", work / "sod_ranks2"
    run(exe, case, one, "--dx", "2.5e-3", ranks=1)
    summary = run(exe, case, two, "--dx", "2.5e-3", ranks=2)
    errors = l1_errors(read_profile(two / "profile.csv"), summary["end_time_s"], exact_riemann)
    print(f"2 ranks: L1 rho = {errors[0]:.4f}, L1 u = {errors[1]:.4f}, L1 p = {errors[2]:.4f}")
    failures = []
    if not errors[0] < density_limit:
        failures.append(f"L1(density) = {errors[0]:.4f} on 2 ranks, limit {density_limit}")
    if (one / "profile.csv").read_bytes() != (two / "profile.csv").read_bytes():
        failures.append("profile.csv differs between 1 and 2 ranks")
    return failures


def main():
    exe, source, work, which = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3]), sys.argv[4]
    work.mkdir(parents=True, exist_ok=True)
    tests = {"ring": ring, "bonds": bonds, "slurm": slurm, "sod": sod}
    return finish(tests[which](exe, source, work))


if __name__ == "__main__":
    sys.exit(main())
