#!/usr/bin/python3
"""Stability on hard cases (issue 5): runs each hard case, checks that it stayed stable, writes a report.

    /usr/bin/python3 scripts/hard-cases.py [--small] [-o out/hard_cases] [--report docs/hard_cases.md]

Stable means, for every case: the run ends normally (exit status 0, summary `status` =
"completed"), no NaN/inf in history.csv, the energy error below the case's stated bound, the
kinetic energy never above the energy put in (times 1 + that bound), and no particle or node
faster than the case's stated physical speed bound (read from the last output: SPH snapshot or
1D profile, FE mesh). Some cases add their own criterion (plate: no particle pairing). The bounds
are physical or taken from the verification criteria, stated next to each case below; they are not
the measured values. `--small` runs reduced versions (the ctest `hard_cases.small`, < 60 s);
the exit status is 1 when any case is not stable (a case run to show an instability, marked
"expected unstable", does not count).

Each case's result is kept in OUT/<case>.json. `--only sod,noh` runs the named cases and rebuilds
the report from the kept results of the whole set (`--report-only`: runs nothing): each row names the run (UTC date) it comes
from, so a report can mix a new row with the rows of an earlier full run.
"""
import argparse
import base64
import csv
import datetime
import json
import math
import re
import shlex
import struct
import subprocess
import sys
import time
import zlib
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
DEFAULT_OUT = ROOT / "out/hard_cases"  # the full runs whose report is docs/hard_cases.md
SPH = ROOT / "build/bin/ringfrag-sph"
FEM = ROOT / "build/bin/ringfrag-fem"

GAMMA = 1.4
C_LEFT = math.sqrt(GAMMA * 1.0 / 1.0)          # Sod left state: p = 1, rho = 1
U_ESCAPE_SOD = 2 * C_LEFT / (GAMMA - 1)         # 5.92 m/s: expansion into vacuum, the fastest any
                                                # Riemann solution from the left state can move
D_COMPB = 8250.0                                # m/s, detonation velocity (study Section 2.7)
V_GURNEY = 1090.0                               # m/s, Gurney velocity of the ring (verify_gurney.prm)
PLATE_TIP_SPEED = 0.01 * 57.0266                # m/s, V_f c0 of verify_oscillating_plate.prm
PLATE_PERIOD = 0.254061                         # s, thin-plate theory (Gray et al. 2001)
NOH_GAMMA = 5.0 / 3.0                           # cases/hard_noh.prm
NOH_INFLOW = 1.0                                # m/s, u0 of cases/hard_noh.prm (rho0 = 1)
NOH_POST_SHOCK_DENSITY = ((NOH_GAMMA + 1) / (NOH_GAMMA - 1)) ** 2   # 16 rho0 (Noh 1987)
RUBBER_E, RUBBER_NU, RUBBER_RHO = 1e6, 0.3975, 1000.0   # cases/hard_rubber_rings.prm
RUBBER_C0 = math.sqrt(RUBBER_E / (3 * (1 - 2 * RUBBER_NU)) / RUBBER_RHO)   # sqrt(K / rho0)
RUBBER_SPEED = 0.059 * RUBBER_C0                # m/s, each ring (Gray et al. 2001: 0.059 c0)


def read_history(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    cols = {k: np.array([float(r[k]) for r in rows]) for k in rows[0]} if rows else {}
    return cols


def all_finite(cols):
    return all(np.all(np.isfinite(v)) for v in cols.values())


def last_snapshot(out):
    snaps = sorted((out / "snapshots").glob("snapshot_*.h5"))
    return snaps[-1] if snaps else None


def snapshot_speeds(out):
    """Max speed per material in the last SPH snapshot (active particles)."""
    import h5py
    with h5py.File(last_snapshot(out), "r") as f:
        v = np.linalg.norm(f["velocity"][:], axis=1)
        mat = f["material"][:]
        active = f["active"][:] > 0
        pos = f["position"][:]
    return v, mat, active, pos


def vtu_max_speed(mesh_dir):
    """Max node speed on the last FE mesh (deal.II binary zlib VTU, all ranks' pieces)."""
    pvtus = sorted(mesh_dir.glob("mesh_*.pvtu"))
    stem = pvtus[-1].stem
    vmax = 0.0
    for vtu in sorted(mesh_dir.glob(stem + ".*.vtu")):
        text = vtu.read_text()
        block = re.search(r'Name="velocity"[^>]*>\s*([^<]*)<', text).group(1).strip()
        nblocks = struct.unpack("<I", base64.b64decode(block[:8])[:4])[0]
        hlen = 4 * math.ceil((3 + nblocks) * 4 / 3)
        header = struct.unpack(f"<{3 + nblocks}I", base64.b64decode(block[:hlen]))
        raw = base64.b64decode(block[hlen:])
        data, pos = b"", 0
        for size in header[3:]:
            data += zlib.decompress(raw[pos:pos + size])
            pos += size
        v = np.frombuffer(data, dtype="<f4").reshape(-1, 3)
        if len(v):
            vmax = max(vmax, float(np.linalg.norm(v, axis=1).max()))
    return vmax


def nearest_neighbour(pos):
    """Distance of each point to its nearest other point (k-d tree: N log N)."""
    from scipy.spatial import cKDTree
    d, _ = cKDTree(pos).query(pos, k=2)
    return d[:, 1]


def read_snapshot(path, *fields):
    import h5py
    with h5py.File(path, "r") as f:
        return float(f.attrs["time"]), {k: f[k][:] for k in fields}


def run(cmd, out):
    t0 = time.time()
    res = subprocess.run([str(c) for c in cmd], capture_output=True, text=True)
    wall = time.time() - t0
    summary = {}
    if (out / "summary.json").exists():
        summary = json.loads((out / "summary.json").read_text())
    message = (res.stderr.strip().splitlines() or [""])[-1] if res.returncode else ""
    return res.returncode, summary, wall, message


def common(checks, rc, summary, hist, energy_bound, energy_in, message):
    """Exit status, NaN, energy error, kinetic energy <= energy put in."""
    checks.append(("ends normally", rc == 0 and summary.get("status") == "completed",
                   f"exit {rc}, status {summary.get('status')}" + (f" ({message})" if message else "")))
    checks.append(("no NaN in history", bool(hist) and all_finite(hist), f"{len(hist.get('time_s', []))} rows"))
    err = summary.get("energy_error_rel", float("nan"))
    checks.append((f"energy error < {energy_bound:.0%}", err < energy_bound, f"{err:.3%}"))
    if hist and energy_in > 0:
        ke = float(hist["kinetic_energy_j"].max())
        checks.append((f"KE <= (1 + {energy_bound:.0%}) x energy in", ke <= (1 + energy_bound) * energy_in,
                       f"max KE / energy in = {ke / energy_in:.3f}"))


def run_case(cmd, out, energy_bound, energy_in=lambda h: float(h["total_energy_j"][0])):
    """Runs one case and makes the common checks; energy_in(history) is the energy put in
    (default: the initial total energy). Returns (checks, summary, wall time, history)."""
    rc, summary, wall, message = run(cmd, out)
    checks = []
    hist = read_history(out / "history.csv") if (out / "history.csv").exists() else {}
    common(checks, rc, summary, hist, energy_bound, energy_in(hist) if hist else 0, message)
    return checks, summary, wall, hist


def explosive_speed_checks(checks, out):
    """Steel (material 0) no faster than D, products (material 1) no faster than 2 D."""
    v, mat, active, pos = snapshot_speeds(out)
    vs = float(v[(mat == 0) & active].max())
    ve = float(v[(mat == 1) & active].max())
    checks.append((f"steel max speed <= D = {D_COMPB:.0f} m/s", vs <= D_COMPB,
                   f"{vs:.0f} m/s ({vs / V_GURNEY:.2f} V_Gurney)"))
    checks.append((f"products max speed <= 2 D = {2 * D_COMPB:.0f} m/s", ve <= 2 * D_COMPB, f"{ve:.0f} m/s"))
    return mat, pos


def case_sod(small, out):
    o = out / "sod_1e5"
    dx = [] if small else ["--dx", "0.625e-3"]
    cmd = [SPH, ROOT / "cases/verify_sod.prm", "-o", o, "--no-plot", "--threads", "1",
           "--set", "sod/right pressure=1e-5", *dx]
    checks, s, wall, hist = run_case(cmd, o, 0.02)
    if (o / "profile.csv").exists():
        prof = read_history(o / "profile.csv")
        vmax = float(np.abs(prof["velocity_mps"]).max())
        checks.append((f"max |u| <= 2 c_L/(gamma-1) = {U_ESCAPE_SOD:.2f} m/s", vmax <= U_ESCAPE_SOD,
                       f"{vmax:.3f} m/s"))
    return dict(name="Sod, pressure ratio 1e5", cmd=cmd, wall=wall, checks=checks, summary=s,
                meaning="closed tube (walls): total energy conserved to 2 % (the verification "
                        "scenes' bound); no gas faster than the vacuum-escape speed 2 c_L/(gamma-1) "
                        "of the left state, the upper bound of any Riemann solution from it")


def case_gurney(small, out):
    o = out / "gurney_long"
    extra = ["--dx", "2e-3", "--end-time", "40e-6"] if small else ["--end-time", "60e-6"]
    cmd = [SPH, ROOT / "cases/verify_gurney.prm", "-o", o, "--no-plot", "--threads", "1", *extra]
    checks, s, wall, hist = run_case(cmd, o, 0.05)
    info = ""
    if last_snapshot(o):
        mat, pos = explosive_speed_checks(checks, o)
        dx = 2e-3 if small else 1e-3
        nn = nearest_neighbour(pos[mat == 1][:, :2])
        lost = float(np.mean(nn > 2 * 1.2 * dx))
        info = (f"products: median nearest-neighbour distance {np.median(nn) / dx:.2f} dx, "
                f"{lost:.0%} with no particle within the initial kernel support 2.4 dx")
        checks.append(("(info) products lose neighbours", True, info))
    return dict(name="Explosive-steel interface (rho 7850/1740 = 4.5), products expanding",
                cmd=cmd, wall=wall, checks=checks, summary=s,
                meaning="energy error < 5 % (the Gurney velocity goes as sqrt(E): 5 % of energy is "
                        "2.5 % of velocity, inside the Gurney check's tolerance); KE never above the "
                        "charge's energy; steel no faster than D (a wall pushed by the products "
                        "cannot outrun their escape velocity, D for gamma = 3 products), products no "
                        "faster than 2 D (room for the JWL's softer expansion tail)")


def case_ring(small, out):
    o = out / "ring_1x1"
    cmd = [SPH, ROOT / "cases/ring_1x1.prm", "-o", o, "--no-plot", "--threads", "2"]
    checks, s, wall, hist = run_case(cmd, o, 0.05)
    if last_snapshot(o):
        explosive_speed_checks(checks, o)
    return dict(name="1:1 ring on its charge to 120 us (3D, products escape axially)", cmd=cmd,
                wall=wall, checks=checks, summary=s,
                meaning="as the Gurney case: energy error < 5 %, KE <= charge energy, steel <= D, "
                        "products <= 2 D")


def case_plate(small, out):
    o = out / "plate_10T"
    periods = 5 if small else 10
    dx = 5e-3 if small else 2e-3
    cmd = [SPH, ROOT / "cases/verify_oscillating_plate.prm", "-o", o, "--no-plot", "--threads", "1",
           "--dx", dx, "--end-time", f"{periods * PLATE_PERIOD:.4f}"]
    if small:
        cmd += ["--set", "snapshot interval=0.1"]
    checks, s, wall, hist = run_case(cmd, o, 0.05)
    if last_snapshot(o):
        v, mat, active, pos = snapshot_speeds(o)
        vmax = float(v[active].max())
        checks.append((f"max speed <= 1.5 x initial tip speed = {1.5 * PLATE_TIP_SPEED:.3f} m/s",
                       vmax <= 1.5 * PLATE_TIP_SPEED, f"{vmax:.3f} m/s"))
        nn = nearest_neighbour(pos[active][:, :2])
        checks.append(("min nearest-neighbour distance >= 0.9 dx (no pairing)", nn.min() >= 0.9 * dx,
                       f"{nn.min() / dx:.3f} dx"))
    return dict(name=f"Oscillating plate, {periods} periods (tensile instability)", cmd=cmd, wall=wall,
                checks=checks, summary=s,
                meaning="energy error < 5 %; an elastic mode never moves faster than at release "
                        "(tip speed V_f c0, 50 % margin); no particle pairing: nearest neighbour "
                        ">= 0.9 dx at the end (docs: the tensile instability pairs them to 0.82 dx "
                        "within one period without artificial stress)")


def case_fem(small, out, damage):
    name = "fem_damage" if damage else "fem_distorted"
    o = out / name
    if damage:
        extra = ["--h", "1.5e-3", "--end-time", "15e-6"] if small else ["--h", "1e-3"]
    else:
        extra = ["--h", "1.5e-3", "--end-time", "15e-6"] if small else ["--h", "0.6e-3"]
        extra += ["--set", "steel/damage=none"]
    cmd = [FEM, ROOT / "cases/ring_1x1_pressure.prm", "-o", o, *extra]
    checks, s, wall, hist = run_case(cmd, o, 0.05, lambda h: float(h["external_work_j"].max()))
    if (o / "mesh").exists() and list((o / "mesh").glob("*.pvtu")):
        vmax = vtu_max_speed(o / "mesh")
        checks.append((f"max node speed <= D = {D_COMPB:.0f} m/s", vmax <= D_COMPB,
                       f"{vmax:.0f} m/s ({vmax / V_GURNEY:.2f} V_Gurney)"))
    checks.append(("(info) eroded / by distortion", True,
                   f"{s.get('n_eroded')} / {s.get('n_eroded_by_distortion')} of {s.get('n_elements')}"))
    label = "FE 1:1 ring, LEf damage (erosion)" if damage else \
        "FE 1:1 ring, damage off: bore corners invert and erode by distortion"
    return dict(name=label, cmd=cmd, wall=wall, checks=checks, summary=s,
                meaning="energy error < 5 %; KE never above the bore pressure's work; no node on the "
                        "last mesh faster than D (the load is the JWL products' pressure: nothing it "
                        "pushes outruns their escape velocity, D for gamma = 3 products)")


def case_long(small, out):
    o = out / "long_run"
    end = 11.0 if small else 120.0
    cmd = [SPH, ROOT / "cases/verify_sod.prm", "-o", o, "--no-plot", "--threads", "1", "--dx", "5e-3",
           "--end-time", end, "--set", f"history interval={end / 200}"]
    checks, s, wall, hist = run_case(cmd, o, 0.05)
    need = 10_000 if small else 100_000
    steps = s.get("n_steps", 0)
    checks.append((f"n_steps >= {need}", steps >= need, f"{steps}"))
    if hist:
        e0 = hist["total_energy_j"][0]
        drift = np.abs(hist["total_energy_j"] - e0) / e0
        half = len(drift) // 2
        checks.append(("(info) drift at half / end of the run", True,
                       f"{drift[half]:.3%} / {drift[-1]:.3%}"))
    if (o / "profile.csv").exists():
        prof = read_history(o / "profile.csv")
        vmax = float(np.abs(prof["velocity_mps"]).max())
        checks.append((f"max |u| <= 2 c_L/(gamma-1) = {U_ESCAPE_SOD:.2f} m/s", vmax <= U_ESCAPE_SOD,
                       f"{vmax:.3f} m/s"))
    return dict(name=f"Long run: Sod tube (walls) for >= {need:.0e} steps", cmd=cmd, wall=wall, checks=checks,
                summary=s,
                meaning="the closed tube keeps its total energy: drift < 5 % of it over the whole "
                        "run (shocks bounce between the walls and heat the gas, energy stays); "
                        "speeds below the vacuum-escape speed of the left state")


def case_noh(small, out):
    o = out / "noh"
    dx = 0.02 if small else 0.01
    cmd = [SPH, ROOT / "cases/hard_noh.prm", "-o", o, "--no-plot", "--threads", "1", "--dx", dx]
    checks, s, wall, hist = run_case(cmd, o, 0.05)
    if last_snapshot(o):
        t, f = read_snapshot(last_snapshot(o), "position", "velocity", "density", "pressure")
        x, v = f["position"][:, :2], f["velocity"][:, :2]
        speed = np.linalg.norm(v, axis=1)
        checks.append((f"max speed <= 1.5 u0 = {1.5 * NOH_INFLOW:.1f} m/s", speed.max() <= 1.5 * NOH_INFLOW,
                       f"{speed.max():.3f} m/s"))
        r = np.linalg.norm(x, axis=1)
        vr = (v * x).sum(axis=1) / np.maximum(r, 1e-300)
        r_exact = NOH_INFLOW * t * (NOH_GAMMA - 1) / 2          # t / 3
        # Shock radius: where the binned radial velocity crosses -u0 / 2 (from 0 behind the
        # shock to -u0 ahead of it), bins of one dx.
        edges = np.arange(0, 2 * r_exact + dx, dx)
        centres = 0.5 * (edges[1:] + edges[:-1])
        mean_vr = np.array([vr[(r >= a) & (r < b)].mean() if np.any((r >= a) & (r < b)) else np.nan
                            for a, b in zip(edges[:-1], edges[1:])])
        k = int(np.argmax(mean_vr < -0.5 * NOH_INFLOW))
        r_shock = np.interp(-0.5 * NOH_INFLOW, [mean_vr[k], mean_vr[k - 1]], [centres[k], centres[k - 1]]) \
            if k > 0 else float("nan")
        plateau = (r > 0.25 * r_exact) & (r < 0.75 * r_exact)
        centre = r < 0.25 * r_exact
        ahead = (r > 1.25 * r_exact) & (r < 1.75 * r_exact)
        rho_plateau = float(f["density"][plateau].mean())
        e = f["pressure"] / ((NOH_GAMMA - 1) * f["density"])
        e_exact = 0.5 * NOH_INFLOW ** 2                           # all the inflow's KE
        checks.append(("(info) shock radius / (t/3)", True,
                       f"{r_shock:.4f} / {r_exact:.4f} m = {r_shock / r_exact:.3f}"))
        # Issue 17: within 5 % of Noh's 16 at dx = 0.01 (measured 0.954 with the summation
        # density and the compatible energy equation, docs/sph.md "Noh"); reported at 0.02.
        plateau_ratio = rho_plateau / NOH_POST_SHOCK_DENSITY
        checks.append((f"{'(info) ' if small else ''}post-shock density plateau (0.25-0.75 r_s) / "
                       f"{NOH_POST_SHOCK_DENSITY:.0f}{'' if small else ' within 5 %'}",
                       small or abs(plateau_ratio - 1) <= 0.05,
                       f"{rho_plateau:.2f} / {NOH_POST_SHOCK_DENSITY:.0f} = {plateau_ratio:.3f}; "
                       f"spread (std) {f['density'][plateau].std():.2f}; |u_r| {np.abs(vr[plateau]).mean():.4f} m/s"))
        # The same region's density from the particles themselves: their masses (the scene's
        # concentric rings: ring k at (k + 1/2) dx holds pi (2k + 1) dx^2 rho0 in n_k particles)
        # inside 0.75 r_s over its area. It differs from the solver's (continuity) density when
        # that drifts away from the particle distribution.
        _, f0 = read_snapshot(sorted((o / "snapshots").glob("snapshot_*.h5"))[0], "position", "id")
        ring0 = np.round(np.linalg.norm(f0["position"][:, :2], axis=1) / dx - 0.5)
        mass0 = np.pi * (2 * ring0 + 1) * dx * dx / np.round(2 * np.pi * (ring0 + 0.5))
        mass = dict(zip(f0["id"].tolist(), mass0))
        _, fid = read_snapshot(last_snapshot(o), "id")
        inside = r < 0.75 * r_exact
        rho_particles = sum(mass[i] for i in fid["id"][inside].tolist()) / (np.pi * (0.75 * r_exact) ** 2)
        checks.append(("(info) mean density within 0.75 r_s: from particle masses and positions / solver's", True,
                       f"{rho_particles:.2f} / {f['density'][inside].mean():.2f}"))
        checks.append(("(info) centre r < 0.25 r_s (wall heating): density / 16, e / (u0^2/2)", True,
                       f"{f['density'][centre].mean() / NOH_POST_SHOCK_DENSITY:.3f}, "
                       f"{e[centre].mean() / e_exact:.3f} (plateau e: {e[plateau].mean() / e_exact:.3f})"))
        checks.append(("(info) pre-shock density (1.25-1.75 r_s) / (1 + t/r)", True,
                       f"{np.mean(f['density'][ahead] / (1 + NOH_INFLOW * t / r[ahead])):.3f}"))
    return dict(name="Noh implosion, 2D cylindrical (gamma 5/3, strong converging shock)", cmd=cmd,
                wall=wall, checks=checks, summary=s,
                meaning="energy error < 5 % (the hard cases' bound; the 2 % of the verification "
                        "scenes is the leapfrog's error at the shock, it goes as the CFL number); no "
                        "particle faster than 1.5 u0 (the exact solution never exceeds the inflow "
                        "speed u0; 50 % margin). Reported against Noh's exact solution: shock radius "
                        "against t/3, post-shock density against 16 (wall heating at the centre is "
                        "the known artefact)")


def ring_nearest_neighbours(out, n_per_ring):
    """Per snapshot: (time, smallest and largest nearest-neighbour distance within either ring,
    largest speed); the left ring has ids [0, n), the right one [n, 2n)."""
    rows = []
    for snap in sorted((out / "snapshots").glob("snapshot_*.h5")):
        t, f = read_snapshot(snap, "position", "velocity", "id")
        nn = np.concatenate([nearest_neighbour(f["position"][side][:, :2])
                             for side in (f["id"] < n_per_ring, f["id"] >= n_per_ring)])
        rows.append((t, nn.min(), nn.max(), float(np.linalg.norm(f["velocity"], axis=1).max())))
    return rows


def ring_pieces(out, n_per_ring):
    """Per snapshot: (time, number of (ring, fragment) pairs): 2 when each ring is in one piece,
    the two rings touching or not; failed particles and dust count as pieces of their own."""
    rows = []
    for snap in sorted((out / "snapshots").glob("snapshot_*.h5")):
        t, f = read_snapshot(snap, "id", "fragment_id")
        pieces = 0
        for side in (f["id"] < n_per_ring, f["id"] >= n_per_ring):
            fid = f["fragment_id"][side]
            pieces += len(set(fid[fid >= 0].tolist())) + int(np.sum(fid < 0))
        rows.append((t, pieces))
    return rows


def case_rubber(small, out, artificial_stress):
    o = out / ("rubber_rings" if artificial_stress else "rubber_rings_no_as")
    dx = 2e-3 if small else 1e-3
    cmd = [SPH, ROOT / "cases/hard_rubber_rings.prm", "-o", o, "--no-plot", "--threads", "1", "--dx", dx]
    if not artificial_stress:
        cmd += ["--set", "rubber/sph/artificial stress=0"]
    checks, s, wall, hist = run_case(cmd, o, 0.05)
    if last_snapshot(o):
        rows = ring_nearest_neighbours(o, s["n_particles"] // 2)
        nn_min, nn_max = min(r[1] for r in rows), max(r[2] for r in rows)
        vmax = max(r[3] for r in rows)
        checks.append((f"max speed (all snapshots) <= 3 v0 = {3 * RUBBER_SPEED:.2f} m/s", vmax <= 3 * RUBBER_SPEED,
                       f"{vmax:.2f} m/s = {vmax / RUBBER_SPEED:.2f} v0"))
        split = [t for t, pieces in ring_pieces(o, s["n_particles"] // 2) if pieces > 2]
        checks.append(("no separation inside a ring beyond the kernel support 2h = 2.4 dx: each ring one "
                       "fragment in every snapshot", not split,
                       f"split from t = {split[0] * 1e3:.1f} ms" if split else f"whole in all {len(rows)} snapshots"))
        checks.append(("(info) nearest-neighbour distance within a ring, all snapshots: min / max", True,
                       f"{nn_min / dx:.2f} / {nn_max / dx:.2f} dx (pairing pulls it below 1)"))
        frag = read_history(o / "fragments.csv") if (o / "fragments.csv").exists() else {}
        n_frag = len(frag.get("mass_kg", []))
        ring_mass = s["ring_mass_kg"] / 2
        whole = n_frag == 2 and s["dust_mass_kg"] == 0 and \
            all(abs(m - ring_mass) <= 1e-9 * ring_mass for m in frag["mass_kg"])
        checks.append(("two whole rings at the end (fragment detector: 2 fragments of one ring's mass, no dust)",
                       whole, f"{n_frag} fragments, masses {', '.join(f'{m:.3f}' for m in frag.get('mass_kg', []))} kg "
                              f"(ring {ring_mass:.3f} kg), dust {s['dust_mass_kg']:.3f} kg"))
        if n_frag == 2:
            left, right = np.argsort(frag["x_m"])
            v_apart = frag["vx_mps"][right] - frag["vx_mps"][left]
            checks.append(("rings fly apart at the end", v_apart > 0,
                           f"relative speed {v_apart:.3f} m/s (approach {2 * RUBBER_SPEED:.3f} m/s: "
                           f"restitution {v_apart / (2 * RUBBER_SPEED):.2f})"))
        counts = read_history(o / "fragment_count.csv")
        touching = counts["time_s"][counts["n_fragments"] == 1]
        checks.append(("(info) snapshots with the rings in one piece (touching within the kernel support)", True,
                       f"t = {touching.min() * 1e3:.1f}-{touching.max() * 1e3:.1f} ms (snapshots)"
                       if len(touching) else "never"))
    label = "with artificial stress (eps 0.3, n 4)" if artificial_stress else \
        "artificial stress off (shows the tensile instability)"
    return dict(name=f"Colliding rubber rings (Gray, Monaghan & Swift 2001), {label}", cmd=cmd, wall=wall,
                checks=checks, summary=s, expected_unstable=not artificial_stress,
                meaning="energy error < 5 %; no particle faster than 3 v0 (the collision returns at most "
                        "the impact's energy to motion; a ring vibrating with all of it has antinodes "
                        "near 2 v0); no tensile-instability fragmentation over the run: no "
                        "ring splits into pieces further apart than the kernel support (the fragment "
                        "detector's link, 2 h = 2.4 dx) at any snapshot; at the end two whole rings "
                        "flying apart")


CASES = {
    "sod": case_sod,
    "noh": case_noh,
    "gurney": case_gurney,
    "plate": case_plate,
    "rubber_rings": lambda s, o: case_rubber(s, o, True),
    "rubber_rings_no_as": lambda s, o: case_rubber(s, o, False),
    "fem_distorted": lambda s, o: case_fem(s, o, False),
    "fem_damage": lambda s, o: case_fem(s, o, True),
    "ring": case_ring,
    "long": case_long,
}
FULL_ONLY = {"fem_damage", "ring"}


def set_of(small):
    return [k for k in CASES if not (small and k in FULL_ONLY)]


def held(r):
    return all(ok for _, ok, _ in r["checks"])


def rel(p):
    p = Path(p)
    try:
        return str(p.relative_to(ROOT))
    except ValueError:
        return str(p)


def report(results, small, path):
    """results: the result dicts of the set, in order (a missing case: None)."""
    runs = sorted({r["run"] for r in results if r})
    lines = ["# Stability on hard cases (issue 5)", "",
             f"Written by `/usr/bin/python3 scripts/hard-cases.py{' --small' if small else ''}` "
             f"({'the small set, as in the ctests `hard_cases.small` and `hard_cases.small_noh_rings`' if small else 'the full set'}), "
             f"from the run(s) started {'; '.join(runs)} (UTC, with their options; each row names its run).",
             "Every case: stable = ends normally (exit 0, status completed), no NaN in history.csv, "
             "the energy error below the stated bound, the kinetic energy never above the energy "
             "put in, no particle/node faster than the stated physical bound (last snapshot, 1D "
             "profile or FE mesh), plus the case's own criterion. Rows marked (info) are reported, "
             "not checked. A case marked \"expected unstable\" is run to show an instability; it "
             "does not count against the set. What the Noh and rubber-ring rows show, the "
             "decisions behind them and the side runs: `docs/hard_cases_notes.md`.", "",
             "| case | command | what stable means | measured | held |", "|---|---|---|---|---|"]
    for key, r in zip(set_of(small), results):
        if r is None:
            lines.append(f"| `{key}` | | | not run | - |")
            continue
        cmd = " ".join(shlex.quote(c) for c in r["cmd"]).replace("|", "\\|")
        measured = "<br>".join(f"{c}: {m}" for c, ok, m in r["checks"]).replace("|", "\\|")
        verdict = "yes" if held(r) else "**no**"
        if r.get("expected_unstable"):
            verdict = ("no, as expected" if not held(r) else "yes (unexpected)") + " (expected unstable)"
        lines.append(f"| {r['name']} | `{cmd}` | {r['meaning']} | {measured}; wall {r['wall']:.0f} s; "
                     f"run {r['run']} | {verdict} |")
    lines.append("")
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    Path(path).write_text("\n".join(lines))


def rubber_rings_figure(out, path):
    """Both rubber-ring runs (artificial stress on, off) at five instants, coloured by fragment:
    the tensile instability seen. Nothing when either run is missing."""
    runs = [out / "rubber_rings", out / "rubber_rings_no_as"]
    snaps = [sorted((o / "snapshots").glob("snapshot_*.h5")) for o in runs]
    if not all(snaps):
        return
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    picks = [0, 0.25, 0.5, 0.75, 1.0]
    fig, axes = plt.subplots(2, len(picks), figsize=(3 * len(picks), 5.6), squeeze=False)
    for row, (label, files) in enumerate(zip(["artificial stress on", "artificial stress off"], snaps)):
        for ax, q in zip(axes[row], picks):
            t, f = read_snapshot(files[round(q * (len(files) - 1))], "position", "fragment_id")
            ax.scatter(f["position"][:, 0] * 1e3, f["position"][:, 1] * 1e3, c=f["fragment_id"] % 10,
                       cmap="tab10", vmin=0, vmax=9, s=0.3)
            ax.set_aspect("equal")
            ax.set_title(f"{label}, t = {t * 1e3:.0f} ms", fontsize=8)
            ax.tick_params(labelsize=6)
    fig.suptitle("Colliding rubber rings (x, y in mm; colour: fragment)", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


# This invocation: its start (UTC) and what it ran; every row it writes names it.
RUN = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M") + \
    "".join(" " + (Path(a).name if a.startswith("/") else a) for a in sys.argv[1:])


def run_and_keep(key, small, out):
    """Runs case `key`, prints its checks and keeps the result in OUT/<key>.json."""
    r = CASES[key](small, out)
    r["cmd"] = [rel(c) if isinstance(c, Path) else str(c) for c in r["cmd"]]
    r["checks"] = [(c, bool(ok), m) for c, ok, m in r["checks"]]
    r["run"] = RUN
    r["small"] = small
    r.pop("summary", None)
    print(f"{'PASS' if held(r) else 'FAIL'}{' (expected unstable)' if r.get('expected_unstable') else ''}: "
          f"{r['name']} ({r['wall']:.1f} s)")
    for name, ok, m in r["checks"]:
        print(f"    {'ok ' if ok else 'BAD'} {name}: {m}")
    (out / f"{key}.json").write_text(json.dumps(r, indent=1))
    return r


def kept(key, small, out):
    path = out / f"{key}.json"
    if not path.exists():
        return None
    r = json.loads(path.read_text())
    return r if r.get("small") == small else None


def main():
    global SPH, FEM
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--small", action="store_true", help="reduced versions (the test suite)")
    ap.add_argument("-o", "--out", default=str(DEFAULT_OUT))
    ap.add_argument("--report", default=None,
                    help="report path (default docs/hard_cases.md for the full set in the default "
                         "OUT; with --small or another OUT: OUT/hard_cases.md)")
    ap.add_argument("--sph", default=str(ROOT / "build/bin/ringfrag-sph"))
    ap.add_argument("--fem", default=str(ROOT / "build/bin/ringfrag-fem"))
    ap.add_argument("--report-only", action="store_true",
                    help="run nothing: rebuild the report from the results kept in OUT")
    ap.add_argument("--only", default=None,
                    help="comma-separated cases to run (default: the whole set): " + ", ".join(CASES))
    args = ap.parse_args()
    SPH, FEM = Path(args.sph), Path(args.fem)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    keys = set_of(args.small)
    only = [] if args.report_only else args.only.split(",") if args.only else keys
    for k in only:
        if k not in CASES:
            ap.error(f"--only: unknown case '{k}' (known: {', '.join(CASES)})")
    ran = {k: run_and_keep(k, args.small, out) for k in only}
    results = [ran.get(k) or kept(k, args.small, out) for k in keys]
    # docs/ holds the report of the default folder's full runs only: a run elsewhere (another
    # binary, other options) must not overwrite it with its few cases.
    to_docs = not args.small and not args.report and out.resolve() == DEFAULT_OUT.resolve()
    path = args.report or (ROOT / "docs/hard_cases.md" if to_docs else out / "hard_cases.md")
    report(results, args.small, path)
    print("report:", path)
    if to_docs:
        rubber_rings_figure(out, ROOT / "docs/figures/hard_cases_rubber_rings.png")
    return 0 if all(held(r) or r.get("expected_unstable") for r in ran.values()) else 1


if __name__ == "__main__":
    sys.exit(main())
