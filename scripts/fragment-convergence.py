#!/usr/bin/python3
"""Fragment statistics of the default 1:1 ring against resolution, with seed scatter (issue 13,
item 4; docs/fragment_convergence.md).

usage: scripts/fragment-convergence.py [--dx 1.5e-3,1.2e-3,1.0e-3,0.879e-3] [--seeds N]
                                       [--threads T] [--end-time S] [--case CASE]
                                       [-o out/fragment_convergence] [--figure PNG]
                                       [--solver PATH] [--dry-run] [--report-only]

Runs cases/ring_1x1.prm at every dx with seeds k = 1..N, one run at a time, each with
`--set steel/seed=k --set "layout seed=k"`: the seed changes both the initial damage field
(steel/seed) and the hashed phases of the cylindrical layout's particle rings (layout seed;
docs/sph.md, "Particle layouts"). seed 1 is the case file as shipped. Runs go to
OUT/dx_<mm>/seed_<k>/ and are skipped when already complete with the same inputs (case hash,
sets, dx, end time, seed, solver hash): the run, skip and freeze logic is that of
scripts/run-study.py (imported), so an interrupted set resumes where it stopped and a rebuild of
build/ while it runs cannot mix binaries. Each run folder also gets load.json (the 1-minute load
average before and after the run: the machine is shared).

The report (OUT/report/table.md, table.csv, runs.csv, and the figure, default OUT/report/
fragment_convergence.png, with FIGURE_masses.png beside it: N(mass >= m) per dx) is written from every completed run under OUT, whatever --dx this
invocation ran, so the set can be run in stages. Per run:

  n_1g        fragments of at least 1 g (fragments.csv)
  largest_g   the largest fragment
  mass_5g_g   the mass in fragments of at least 5 g
  dust_g, dust_pct  summary.json's dust_mass_kg (failed particles and single-particle groups,
              the definition of the summary and of the study reports) and its share of
              summary.json's ring_mass_kg
  first_failure_us  summary.json's first_failure_time_s
  separation_us     the first fragment_count.csv row with >= 2 fragments (so to the snapshot
              interval, 5 us)
  settled_us  the time from which fragment_count.csv's count no longer changed
  lattice_symmetric compare/lattice_symmetry.py's paired fraction (>= 1 g, 3 mm, 2 %), and
              lattice_random_p95 the 95th percentile of its random placements of the same masses
  ring_mass_g summary.json's ring_mass_kg
  v30_mps, v_end_mps  the ring's mean radial velocity (history.csv) at 30 us and at the end
and per dx the mean, sample std, min and max over the seeds, with the Grady and Mott count
bands of compare/study_report.py (docs/studies.md) at the first separation's hoop strain rate.
"""
import argparse
import csv
import datetime
import glob
import importlib.util
import json
import math
import os
import re
import sys
import time

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(REPO, "compare"))

_spec = importlib.util.spec_from_file_location("run_study",
                                               os.path.join(REPO, "scripts", "run-study.py"))
run_study = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(run_study)

import lattice_symmetry  # noqa: E402  compare/lattice_symmetry.py
import study_report  # noqa: E402  compare/study_report.py: strain rate, Grady/Mott bands, stats
from study_report import _replace, _stats  # noqa: E402

DEFAULT_DX = (1.5e-3, 1.2e-3, 1.0e-3, 0.879e-3)
DEFAULT_CASE = "cases/ring_1x1.prm"
DEFAULT_END_TIME = 120e-6
MIN_MASS_KG = 1e-3       # "fragments over 1 g" (also the lattice-symmetry measure's threshold)
LARGE_MASS_KG = 5e-3     # "mass in fragments over 5 g"

# (key, header of table.md, digits)
QUANTITIES = [
    ("n_1g", "fragments >= 1 g", 1),
    ("n_fragments", "fragments (all)", 1),
    ("largest_g", "largest [g]", 2),
    ("mass_5g_g", "mass in >= 5 g [g]", 1),
    ("dust_g", "dust [g]", 2),
    ("dust_pct", "dust [% of ring]", 1),
    ("first_failure_us", "first failure [us]", 2),
    ("separation_us", "first separation [us]", 0),
    ("settled_us", "count settled from [us]", 0),
    ("lattice_symmetric", "lattice-symmetric", 2),
    ("lattice_random_p95", "random placement, 95th percentile", 2),
    ("ring_mass_g", "ring mass [g]", 3),
    ("v30_mps", "v_r at 30 us [m/s]", 0),
    ("v_end_mps", "v_r at the end [m/s]", 0),
    ("energy_error_pct", "energy error [%]", 2),
    ("wall_time_s", "wall [s]", 0),
]


def mm(dx):
    """dx [m] as millimetres for tables: 1.5, 1.0, 0.879."""
    text = f"{dx * 1e3:.3f}".rstrip("0")
    return text + "0" if text.endswith(".") else text


def dx_label(dx):
    return f"dx_{dx * 1e3:g}mm"


def plan(case, dxs, seeds, end_time, out_dir, solver):
    case_path = run_study.resolve_case(case)
    case_hash = run_study.sha256(case_path)
    runs = []
    for dx in dxs:
        for seed in range(1, seeds + 1):
            sets = [f"steel/seed={seed}", f"layout seed={seed}"]
            inputs = {"case": os.path.relpath(case_path, REPO), "case_sha256": case_hash,
                      "sets": sets, "dx": dx, "end_time": end_time, "seed": seed,
                      "solver": solver["original"], "solver_sha256": solver["sha256"],
                      "solver_mtime": solver["mtime"], "solver_copy": solver["path"]}
            runs.append({"ring": os.path.splitext(os.path.basename(case))[0], "variant": "",
                         "seed": seed, "case_path": case_path, "inputs": inputs,
                         "dir": os.path.join(out_dir, dx_label(dx), f"seed_{seed}")})
    return runs


def _read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def _velocity_at(history, t):
    """The ring's mean radial velocity [m/s] at time t (history.csv, linear interpolation)."""
    rate, radius = study_report._rate_at(history, t)
    return rate * radius


def load_run(run_dir):
    """The per-run quantities of one completed run folder, or None."""
    try:
        with open(os.path.join(run_dir, "summary.json")) as f:
            summary = json.load(f)
        with open(os.path.join(run_dir, "inputs.json")) as f:
            inputs = json.load(f)
    except (OSError, json.JSONDecodeError):
        return None
    if summary.get("status") != "completed":
        return None
    masses = sorted((float(r["mass_kg"]) for r in
                     _read_csv(os.path.join(run_dir, "fragments.csv"))), reverse=True)
    counts = _read_csv(os.path.join(run_dir, "fragment_count.csv"))
    history = _read_csv(os.path.join(run_dir, "history.csv"))
    ring_mass = summary["ring_mass_kg"]
    t_fail = summary.get("first_failure_time_s")
    t_sep = next((float(c["time_s"]) for c in counts if int(c["n_fragments"]) >= 2), None)
    settled = None
    for previous, row in zip(counts, counts[1:]):
        if int(row["n_fragments"]) != int(previous["n_fragments"]):
            settled = float(row["time_s"])
    rate_sep, r_sep = study_report._rate_at(history, t_sep)
    band = study_report._band(r_sep, rate_sep)
    fragments = lattice_symmetry.read_fragments(run_dir)
    fraction = lattice_symmetry.paired_fraction(*fragments)[0]
    random_mean, random_p95 = lattice_symmetry.random_reference(*fragments)
    load = {}
    try:
        with open(os.path.join(run_dir, "load.json")) as f:
            load = json.load(f)
    except (OSError, json.JSONDecodeError):
        pass
    nan = math.nan
    return {
        "dir": run_dir, "dx": inputs["dx"], "seed": inputs["seed"],
        "solver_sha256": inputs.get("solver_sha256"), "masses": masses,
        "n_particles": summary.get("n_particles"), "n_steps": summary.get("n_steps"),
        "threads": summary.get("threads"), "ranks": summary.get("ranks"),
        "n_1g": sum(1 for m in masses if m >= MIN_MASS_KG),
        "n_fragments": summary["n_fragments"],
        "largest_g": (masses[0] if masses else 0.0) * 1e3,
        "mass_5g_g": sum(m for m in masses if m >= LARGE_MASS_KG) * 1e3,
        "dust_g": summary["dust_mass_kg"] * 1e3,
        "dust_pct": 100.0 * summary["dust_mass_kg"] / ring_mass,
        "first_failure_us": t_fail * 1e6 if t_fail is not None else nan,
        "separation_us": t_sep * 1e6 if t_sep is not None else nan,
        "settled_us": settled * 1e6 if settled is not None else 0.0,
        "lattice_symmetric": fraction,
        "lattice_random_p95": random_p95,
        "ring_mass_g": ring_mass * 1e3,
        "v30_mps": _velocity_at(history, 30e-6),
        "v_end_mps": float(history[-1]["ring_mean_radial_velocity_mps"]),
        "energy_error_pct": 100.0 * summary.get("energy_error_rel", nan),
        "wall_time_s": summary.get("wall_time_s", nan),
        "load_before": load.get("load_before", nan), "load_after": load.get("load_after", nan),
        "strain_rate_separation": rate_sep, "radius_separation": r_sep,
        "grady_low": band[0], "grady_high": band[1], "mott_low": band[2], "mott_high": band[3],
    }


def collect(out_dir):
    """Every completed run under out_dir, grouped by dx (coarse to fine), seeds in order."""
    dirs = [d for d in sorted(glob.glob(os.path.join(out_dir, "dx_*", "seed_*")))
            if re.fullmatch(r"seed_[0-9]+", os.path.basename(d))]  # not .partial / .old
    results = [r for r in (load_run(d) for d in dirs) if r is not None]
    groups = {}
    for r in sorted(results, key=lambda r: (-r["dx"], r["seed"])):
        groups.setdefault(r["dx"], []).append(r)
    return groups


def _cell(values, digits):
    mean, std, lo, hi = _stats(values)
    if math.isnan(mean):
        return "-"
    if len(values) == 1:
        return f"{mean:.{digits}f}"
    return f"{mean:.{digits}f} ± {std:.{digits}f} [{lo:.{digits}f}, {hi:.{digits}f}]"


def write_tables(groups, report):
    per_run = ["dx_mm", "seed", "n_particles", "n_steps"] + [q for q, _, _ in QUANTITIES] + [
        "strain_rate_separation_per_s", "grady_low", "grady_high", "mott_low", "mott_high",
        "load_before", "load_after", "masses_g"]

    def write_runs(path):
        with open(path, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(per_run)
            for dx, results in groups.items():
                for r in results:
                    w.writerow([mm(dx), r["seed"], r["n_particles"], r["n_steps"]]
                               + [f"{r[q]:.6g}" for q, _, _ in QUANTITIES]
                               + [f"{r['strain_rate_separation']:.6g}"]
                               + [f"{r[k]:.3g}" for k in ("grady_low", "grady_high", "mott_low",
                                                          "mott_high", "load_before",
                                                          "load_after")]
                               + [" ".join(f"{m * 1e3:.4g}" for m in r["masses"])])
    _replace(os.path.join(report, "runs.csv"), write_runs)

    header = ["dx_mm", "seeds", "n_particles"]
    for q, _, _ in QUANTITIES:
        header += [f"{q}_mean", f"{q}_std", f"{q}_min", f"{q}_max"]
    header += ["grady_low", "grady_high", "mott_low", "mott_high"]

    def write_summary(path):
        with open(path, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(header)
            for dx, results in groups.items():
                row = [mm(dx), len(results), results[0]["n_particles"]]
                for q, _, _ in QUANTITIES:
                    row += [f"{v:.6g}" for v in _stats([r[q] for r in results])]
                row += [f"{_stats([r[k] for r in results])[0]:.3g}"
                        for k in ("grady_low", "grady_high", "mott_low", "mott_high")]
                w.writerow(row)
    _replace(os.path.join(report, "table.csv"), write_summary)

    lines = []
    halves = (QUANTITIES[:6], QUANTITIES[6:])
    for k, half in enumerate(halves):
        lines += ["| dx [mm] | seeds | particles (ring + charge) | "
                  + " | ".join(h for _, h, _ in half)
                  + (" | Grady N | Mott N |" if k == 0 else " |"),
                  "|" + "---|" * (3 + len(half) + (2 if k == 0 else 0))]
        for dx, results in groups.items():
            band = [_stats([r[key] for r in results])[0]
                    for key in ("grady_low", "grady_high", "mott_low", "mott_high")]
            lines.append(f"| {mm(dx)} | {len(results)} | {results[0]['n_particles']:,} | "
                         + " | ".join(_cell([r[q] for r in results], d) for q, _, d in half)
                         + (f" | {band[0]:.0f}-{band[1]:.0f} | {band[2]:.0f}-{band[3]:.0f} |"
                            if k == 0 else " |"))
        lines.append("")
    lines += ["Cells: mean ± sample std [min, max] over the seeds. Grady and Mott: the bands "
              "of compare/study_report.py (docs/studies.md) at the hoop strain rate v_r / r of "
              "the first separation, seed mean.", "", "Per run:", "",
              "| dx [mm] | seed | fragments >= 1 g | largest [g] | mass in >= 5 g [g] | dust [g] "
              "(%) | first failure [us] | first separation [us] | lattice-symmetric | ring mass "
              "[g] | wall [s] | load before/after |", "|" + "---|" * 12]
    for dx, results in groups.items():
        for r in results:
            lines.append(f"| {mm(dx)} | {r['seed']} | {r['n_1g']} | {r['largest_g']:.2f} | "
                         f"{r['mass_5g_g']:.1f} | {r['dust_g']:.2f} ({r['dust_pct']:.1f}) | "
                         f"{r['first_failure_us']:.2f} | {r['separation_us']:.0f} | "
                         f"{r['lattice_symmetric']:.2f} | {r['ring_mass_g']:.3f} | "
                         f"{r['wall_time_s']:.0f} | {r['load_before']:.1f}/{r['load_after']:.1f} |")
    _replace(os.path.join(report, "table.md"),
             lambda p: open(p, "w").write("\n".join(lines) + "\n"))
    return lines


def plot(groups, path):
    import matplotlib.pyplot as plt  # Agg: selected by study_report
    import numpy as np

    dxs = np.array(sorted(groups, reverse=True)) * 1e3
    fig, axes = plt.subplots(2, 3, figsize=(15, 8.5))

    def panel(ax, key, label, colour="C0", marker="o", name=None):
        for dx in groups:
            values = [r[key] for r in groups[dx]]
            ax.plot([dx * 1e3] * len(values), values, marker, color=colour, alpha=0.45, ms=5,
                    mfc="none")
        stats = np.array([_stats([r[key] for r in groups[dx]]) for dx in sorted(groups,
                                                                                 reverse=True)])
        ax.errorbar(dxs, stats[:, 0], yerr=stats[:, 1], color=colour, marker=marker, capsize=4,
                    label=name or "mean ± std (seeds: open)")
        ax.set_ylabel(label)

    ax = axes[0, 0]
    bands = np.array([[_stats([r[k] for r in groups[dx]])[0]
                       for k in ("grady_low", "grady_high", "mott_low", "mott_high")]
                      for dx in sorted(groups, reverse=True)])
    ax.fill_between(dxs, bands[:, 0], bands[:, 1], color="C1", alpha=0.25,
                    label="Grady (K_Ic 50-100 MPa m^0.5)")
    ax.fill_between(dxs, bands[:, 2], bands[:, 3], color="C2", alpha=0.18,
                    label="Mott (gamma 10-40, sigma_f 0.88-1.8 GPa)")
    panel(ax, "n_1g", "fragments >= 1 g")
    ax.set_title("(a) fragment count; bands at the first separation's v_r / r", fontsize=9)
    panel(axes[0, 1], "largest_g", "largest fragment [g]")
    axes[0, 1].set_title("(b) largest fragment", fontsize=9)
    panel(axes[0, 2], "mass_5g_g", "mass in fragments >= 5 g [g]")
    axes[0, 2].set_title("(c) mass in fragments >= 5 g", fontsize=9)
    ax = axes[1, 0]
    panel(ax, "dust_pct", "dust [% of the ring]")
    # A through-crack one particle layer wide holds rho h w dx (docs/sph.md, "The dust"); a ring
    # of N pieces has N cracks.
    count = [_stats([r["n_1g"] for r in groups[dx]])[0] for dx in sorted(groups, reverse=True)]
    crack = [100.0 * n * 7800 * 9.5e-3 * 9.5e-3 * dx * 1e-3 / 0.1059338
             for n, dx in zip(count, dxs)]
    ax.plot(dxs, crack, "k:", marker=".",
            label="(fragments >= 1 g) x one crack layer rho h w dx")
    ax.set_title("(d) dust (failed + single particles)", fontsize=9)
    ax = axes[1, 1]
    panel(ax, "separation_us", "time [us]", name="first separation")
    panel(ax, "first_failure_us", "time [us]", colour="C3", marker="s", name="first failure")
    panel(ax, "settled_us", "time [us]", colour="C4", marker="^", name="count settled from")
    ax.set_title("(e) first failure, first separation, last change of the count", fontsize=9)
    ax = axes[1, 2]
    panel(ax, "lattice_symmetric", "lattice-symmetric fraction (>= 1 g)")
    panel(ax, "lattice_random_p95", "lattice-symmetric fraction (>= 1 g)", colour="C7",
          marker="v", name="same masses at random angles: 95th percentile")
    ax2 = ax.twinx()
    ring = np.array([_stats([r["ring_mass_g"] for r in groups[dx]])[0]
                     for dx in sorted(groups, reverse=True)])
    ax2.plot(dxs, 100.0 * (ring / 105.9338 - 1.0), "k--", marker="x",
             label="ring mass error [%] (right)")
    ax2.set_ylim(-1, 1)
    ax2.set_ylabel("ring mass / 105.934 g - 1 [%]")
    ax2.legend(fontsize=7, loc="center right")
    ax.set_ylim(-0.05, 1.0)
    ax.set_title("(f) lattice symmetry (compare/lattice_symmetry.py), ring mass", fontsize=9)
    for ax in axes.flat:
        ax.set_xlabel("dx [mm]")
        ax.invert_xaxis()
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7, loc="best")
    n = {dx: len(r) for dx, r in groups.items()}
    fig.suptitle("Default 1:1 ring (cases/ring_1x1.prm, 120 us) against dx; seeds per dx: "
                 + ", ".join(f"{mm(dx)} mm: {k}" for dx, k in n.items()), fontsize=10)
    fig.tight_layout()
    _replace(path, lambda p: fig.savefig(p, dpi=100))
    plt.close(fig)


def plot_masses(groups, path):
    """N(mass >= m) per dx, mean over the seeds and min-max band (study_report's drawing)."""
    import numpy as np
    curves = [(f"dx {mm(dx)} mm", [{"masses": np.array(r["masses"])} for r in results])
              for dx, results in groups.items()]
    study_report._plot_masses({"1:1 ring, 120 us": curves}, ["1:1 ring, 120 us"], path)


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--dx", default=",".join(f"{d:g}" for d in DEFAULT_DX),
                        help="comma-separated spacings [m], run in this order")
    parser.add_argument("--seeds", type=int, default=3, help="seeds 1..N per dx (default 3)")
    parser.add_argument("--threads", type=int, default=1, help="threads per run (default 1)")
    parser.add_argument("--end-time", type=float, default=DEFAULT_END_TIME)
    parser.add_argument("--case", default=DEFAULT_CASE)
    parser.add_argument("-o", "--output", default=os.path.join(REPO, "out",
                                                               "fragment_convergence"))
    parser.add_argument("--figure", help="figure path (default OUT/report/"
                                         "fragment_convergence.png)")
    parser.add_argument("--solver", default=os.path.join(REPO, "build", "bin", "ringfrag-sph"))
    parser.add_argument("--dry-run", action="store_true")
    parser.add_argument("--report-only", action="store_true")
    args = parser.parse_args()
    try:
        dxs = [run_study._positive_number(float(d), "--dx") for d in args.dx.split(",")]
    except ValueError as e:
        print(f"fragment-convergence: error: --dx: {e}", file=sys.stderr)
        return 2
    if args.seeds < 1 or args.threads < 1:
        print("fragment-convergence: error: --seeds and --threads must be >= 1", file=sys.stderr)
        return 2
    out_dir = os.path.abspath(args.output)
    failed = []
    if not args.report_only:
        if not os.access(args.solver, os.X_OK):
            print(f"fragment-convergence: error: solver '{args.solver}' is not an executable",
                  file=sys.stderr)
            return 2
        solver = run_study.freeze_solver(args.solver, out_dir)
        runs = plan(args.case, dxs, args.seeds, args.end_time, out_dir, solver)
        todo = [r for r in runs if not run_study.is_done(r)]
        print(f"fragment-convergence: {len(runs)} runs, {len(runs) - len(todo)} up to date, "
              f"{len(todo)} to run, {args.threads} thread(s) each, one at a time", flush=True)
        for k, run in enumerate(todo):
            name = os.path.relpath(run["dir"], out_dir)
            if args.dry_run:
                print(f"  run {name}: " + " ".join(f"--set '{s}'" for s in run["inputs"]["sets"]))
                continue
            before = os.getloadavg()[0]
            print(f"  {datetime.datetime.utcnow():%H:%M:%S} start {name} (load {before:.1f})",
                  flush=True)
            start = time.time()
            ok, message = run_study.execute(run, solver["path"], args.threads)
            after = os.getloadavg()[0]
            if ok:
                with open(os.path.join(run["dir"], "load.json"), "w") as f:
                    json.dump({"load_before": before, "load_after": after,
                               "wall_s": time.time() - start,
                               "started_utc": datetime.datetime.utcfromtimestamp(start)
                               .isoformat(timespec="seconds")}, f)
            else:
                failed.append(name)
            print(f"  [{k + 1}/{len(todo)}] {'done' if ok else 'FAILED'} {name}: {message} "
                  f"(load {after:.1f})", flush=True)
        if args.dry_run:
            return 0
    groups = collect(out_dir)
    if not groups:
        print("fragment-convergence: no completed runs to report", file=sys.stderr)
        return 1
    hashes = {r["solver_sha256"] for rs in groups.values() for r in rs}
    if len(hashes) > 1:
        print(f"fragment-convergence: warning: the runs come from {len(hashes)} solver builds",
              file=sys.stderr)
    report = os.path.join(out_dir, "report")
    os.makedirs(report, exist_ok=True)
    lines = write_tables(groups, report)
    figure = os.path.abspath(args.figure or os.path.join(report, "fragment_convergence.png"))
    os.makedirs(os.path.dirname(figure), exist_ok=True)
    plot(groups, figure)
    masses_figure = os.path.splitext(figure)[0] + "_masses.png"
    plot_masses(groups, masses_figure)
    print("\n".join(lines[:2 * (3 + len(groups))]))
    print(f"fragment-convergence: report in {report}, figures {figure}, {masses_figure}")
    if failed:
        print(f"fragment-convergence: error: {len(failed)} run(s) failed: {', '.join(failed)}",
              file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
