"""Report of a study (scripts/run-study.py): fragment mass distributions, crack patterns, a table
per variant (mean and spread over the seeds) and the Grady / Mott fragment-count sanity band.

write_report(study, out_dir, runs) writes out_dir/report/:
  fragment_masses.png  N(mass >= m) against m (log m), one curve per variant, one panel per ring;
                       with several seeds the mean of N(>= m) over the seeds and its min-max band
  crack_patterns.png   damage on the ring at the final snapshot, along the axis (seed 1)
  table.csv, table.md  per ring and variant: the quantities of QUANTITIES, mean, std, min, max
                       over the seeds, and the Grady / Mott estimates with the values they use
The formulas and material values are in GRADY_MOTT_NOTE (also written into table.md) and
docs/studies.md.
"""
import csv
import glob
import json
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import lattice_symmetry  # noqa: E402  (compare/lattice_symmetry.py: the lattice's imprint)
import plot_snapshot  # noqa: E402  (compare/plot_snapshot.py: the particle drawing)

# Material values of the sanity band (SI). rho and c0: the steel of the case files
# (REFERENCE.md section 2, study Section 2.7). K_Ic and Mott's gamma and fracture stress are not
# in the study; they are assumptions, shown as a range (see GRADY_MOTT_NOTE).
RHO = 7800.0                      # kg/m^3
SOUND_SPEED = 4570.0              # m/s, Mie-Gruneisen c0
K_IC_RANGE = (50e6, 100e6)        # Pa m^0.5, 4340 (depends strongly on the temper)
MOTT_GAMMA_RANGE = (10.0, 40.0)   # -, Mott's statistical constant (assumption)
MOTT_STRESS_RANGE = (0.88e9, 1.8e9)  # Pa: CS fit A (880 MPa) up to the flow stress at eps_p = 0.1
                                     # and 5e4 1/s (Eq. 7)

GRADY_MOTT_NOTE = f"""\
Fragment-count sanity band (around the circumference, N = 2 pi r / size):

- hoop strain rate at failure: eps_dot = v_r / r, the ring's mean radial velocity over its mean
  radius (history.csv) at the first-failure time of summary.json; the same at the first separation
  (the first fragment_count.csv row with 2 or more fragments), which is when the ring actually
  breaks up (the first failure is often the bore layer failing as the detonation passes);
- Grady (energy based; Grady 1982, J. Appl. Phys. 53, 322): s = (sqrt(24) K_Ic / (rho c eps_dot))^(2/3);
- Mott (Mott 1947, Proc. R. Soc. A 189, 300; as written in Grady 2006, Fragmentation of Rings and
  Shells): x0 = sqrt(2 sigma_f / (rho gamma)) / eps_dot (dimensionally m; the r in the issue's
  x0 = sqrt(2 sigma_f / (rho gamma)) / (r eps_dot) belongs to the form with the velocity,
  x0 = sqrt(2 sigma_f / (rho gamma)) r / v);
- values: rho = {RHO:g} kg/m^3, c = {SOUND_SPEED:g} m/s (the case files' steel); assumed, not
  from the study: K_Ic = {K_IC_RANGE[0] / 1e6:g}-{K_IC_RANGE[1] / 1e6:g} MPa m^0.5 (4340; depends on
  the temper), Mott's gamma = {MOTT_GAMMA_RANGE[0]:g}-{MOTT_GAMMA_RANGE[1]:g}, sigma_f = \
{MOTT_STRESS_RANGE[0] / 1e9:g}-{MOTT_STRESS_RANGE[1] / 1e9:g} GPa (CS fit A, up to its flow
  stress at eps_p = 0.1 and 5e4 1/s). Each band runs from the values giving the fewest to those giving the
  most fragments. Both are one-dimensional ring estimates for brittle (Grady) or ideally plastic
  (Mott) fracture: a sanity band, not a prediction.
"""

# (column, header in table.md, unit scale for table.md)
QUANTITIES = [
    ("n_fragments", "fragments", 1.0),
    ("largest_fragment_g", "largest [g]", 1.0),
    ("median_fragment_g", "median [g]", 1.0),
    ("dust_fraction", "dust fraction", 1.0),
    ("lattice_symmetric", "lattice-symmetric", 1.0),
    ("first_failure_us", "first failure [us]", 1.0),
    ("wall_time_s", "wall [s]", 1.0),
]


def grady_count(radius, strain_rate, k_ic, rho=RHO, c=SOUND_SPEED):
    s = (math.sqrt(24.0) * k_ic / (rho * c * strain_rate)) ** (2.0 / 3.0)
    return 2.0 * math.pi * radius / s


def mott_count(radius, strain_rate, sigma_f, gamma, rho=RHO):
    x0 = math.sqrt(2.0 * sigma_f / (rho * gamma)) / strain_rate
    return 2.0 * math.pi * radius / x0


def _read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def _rate_at(history, t):
    """(eps_dot, r) at time t from history.csv rows (linear interpolation), or (nan, nan)."""
    if t is None or not history:
        return math.nan, math.nan
    times = np.array([float(h["time_s"]) for h in history])
    r = np.interp(t, times, [float(h["ring_mean_radius_m"]) for h in history])
    v = np.interp(t, times, [float(h["ring_mean_radial_velocity_mps"]) for h in history])
    return (v / r if r > 0 else math.nan), r


def load_run(run_dir):
    """The quantities of one run folder, or None when it has no completed summary.json."""
    try:
        with open(os.path.join(run_dir, "summary.json")) as f:
            summary = json.load(f)
    except (OSError, json.JSONDecodeError):
        return None
    masses = np.array(sorted((float(r["mass_kg"]) for r in
                              _read_csv(os.path.join(run_dir, "fragments.csv"))), reverse=True))
    history = _read_csv(os.path.join(run_dir, "history.csv"))
    counts = _read_csv(os.path.join(run_dir, "fragment_count.csv"))
    t_fail = summary.get("first_failure_time_s")
    t_sep = next((float(c["time_s"]) for c in counts if int(c["n_fragments"]) >= 2), None)
    rate_fail, r_fail = _rate_at(history, t_fail)
    rate_sep, r_sep = _rate_at(history, t_sep)
    snapshots = sorted(glob.glob(os.path.join(run_dir, "snapshots", "snapshot_*.h5")))
    ring_mass = summary.get("ring_mass_kg") or math.nan
    return {
        "masses": masses,
        "snapshot": snapshots[-1] if snapshots else None,
        "n_fragments": summary["n_fragments"],
        "largest_fragment_g": (summary.get("largest_fragment_kg") or 0.0) * 1e3,
        "median_fragment_g": float(np.median(masses)) * 1e3 if masses.size else math.nan,
        "dust_fraction": (summary.get("dust_mass_kg") or 0.0) / ring_mass,
        "lattice_symmetric": lattice_symmetry.paired_fraction(
            *lattice_symmetry.read_fragments(run_dir))[0],
        "first_failure_us": t_fail * 1e6 if t_fail is not None else math.nan,
        "wall_time_s": summary.get("wall_time_s", math.nan),
        "strain_rate_failure": rate_fail, "radius_failure": r_fail,
        "separation_us": t_sep * 1e6 if t_sep is not None else math.nan,
        "strain_rate_separation": rate_sep, "radius_separation": r_sep,
    }


def _band(radius, rate):
    """(Grady low, high, Mott low, high) fragment counts, nan without a positive rate."""
    if not (rate > 0 and radius > 0):
        return (math.nan,) * 4
    return (grady_count(radius, rate, K_IC_RANGE[1]), grady_count(radius, rate, K_IC_RANGE[0]),
            mott_count(radius, rate, MOTT_STRESS_RANGE[1], MOTT_GAMMA_RANGE[0]),
            mott_count(radius, rate, MOTT_STRESS_RANGE[0], MOTT_GAMMA_RANGE[1]))


def _stats(values):
    a = np.array([v for v in values if v is not None and not math.isnan(v)], dtype=float)
    if a.size == 0:
        return math.nan, math.nan, math.nan, math.nan
    return float(a.mean()), float(a.std(ddof=1)) if a.size > 1 else 0.0, float(a.min()), float(a.max())


def _fmt(mean, std, lo, hi, n):
    if math.isnan(mean):
        return "-"
    digits = 3 if abs(mean) < 1 else (1 if abs(mean) < 100 else 0)
    if n <= 1 and float(mean).is_integer():
        return f"{mean:.0f}"
    if n <= 1:
        return f"{mean:.{digits}f}"
    return f"{mean:.{digits}f} ± {std:.{digits}f} [{lo:.{digits}f}, {hi:.{digits}f}]"


def _replace(path, write):
    tmp = path + ".tmp" + os.path.splitext(path)[1]
    write(tmp)
    os.replace(tmp, path)


def _plot_masses(groups, rings, path):
    fig, axes = plt.subplots(1, len(rings), figsize=(6 * len(rings), 4.5), squeeze=False)
    for ax, ring in zip(axes[0], rings):
        for k, (label, results) in enumerate(groups[ring]):
            colour = plt.cm.tab10(k % 10)
            sets = [r["masses"] for r in results if r["masses"].size]
            if not sets:
                continue
            if len(results) == 1:
                m = sets[0]
                ax.step(m * 1e3, np.arange(1, m.size + 1), where="post", color=colour,
                        label=f"{label} ({m.size})")
                continue
            lo = min(s.min() for s in sets)
            hi = max(s.max() for s in sets)
            grid = np.geomspace(lo, hi, 300)
            n = np.array([[np.count_nonzero(s >= g) for g in grid] for s in
                          [r["masses"] for r in results]])
            ax.plot(grid * 1e3, n.mean(axis=0), color=colour,
                    label=f"{label} (mean of {len(results)} seeds)")
            ax.fill_between(grid * 1e3, n.min(axis=0), n.max(axis=0), color=colour, alpha=0.2,
                            step=None)
        ax.set_xscale("log")
        ax.set_xlabel("fragment mass m [g]")
        ax.set_ylabel("N (mass >= m)")
        ax.set_title(ring, fontsize=10)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    _replace(path, lambda p: fig.savefig(p, dpi=110))
    plt.close(fig)


def _plot_cracks(groups, rings, path, ncols_max=5):
    rows = []  # (ring, label, result)
    for ring in rings:
        row = [(ring, label, results[0] if results else None) for label, results in groups[ring]]
        for start in range(0, len(row), ncols_max):
            rows.append(row[start:start + ncols_max])
    ncols = max(len(r) for r in rows)
    fig, axes = plt.subplots(len(rows), ncols, figsize=(3.4 * ncols, 3.6 * len(rows)),
                             squeeze=False)
    sc = None
    for axrow, row in zip(axes, rows):
        for ax in axrow[len(row):]:
            ax.axis("off")
        for ax, (ring, label, result) in zip(axrow, row):
            if result is None or result["snapshot"] is None:
                ax.set_title(f"{ring} {label}: no snapshot", fontsize=8)
                ax.axis("off")
                continue
            time, d = plot_snapshot.read(result["snapshot"], 0)
            sc = plot_snapshot.draw(ax, d["position"], d["damage"], "damage", size=2, vmax=1.0)
            ax.set_title(f"{ring} {label}\n{result['n_fragments']} fragments, "
                         f"t = {time * 1e6:.0f} us", fontsize=8)
            ax.tick_params(labelsize=7)
            if ax is not axrow[0]:
                ax.set_ylabel("")
    if sc is not None:
        fig.colorbar(sc, ax=axes, shrink=0.6, label="damage (seed 1, along the axis)")
    _replace(path, lambda p: fig.savefig(p, dpi=100))
    plt.close(fig)


def write_report(study, out_dir, runs):
    report = os.path.join(out_dir, "report")
    os.makedirs(report, exist_ok=True)
    rings, groups = [], {}
    for run in runs:
        if run["ring"] not in groups:
            rings.append(run["ring"])
            groups[run["ring"]] = []
        if not groups[run["ring"]] or groups[run["ring"]][-1][0] != run["variant"]:
            groups[run["ring"]].append((run["variant"], []))
        result = load_run(run["dir"])
        if result is not None:
            groups[run["ring"]][-1][1].append(result)

    header = ["ring", "variant", "seeds"]
    for q, _, _ in QUANTITIES:
        header += [f"{q}_mean", f"{q}_std", f"{q}_min", f"{q}_max"]
    header += ["strain_rate_failure_per_s", "radius_failure_m", "grady_n_low", "grady_n_high",
               "mott_n_low", "mott_n_high", "separation_us", "strain_rate_separation_per_s",
               "grady_sep_n_low", "grady_sep_n_high", "mott_sep_n_low", "mott_sep_n_high"]
    rows, md_rows, md_band = [], [], []
    for ring in rings:
        for label, results in groups[ring]:
            n = len(results)
            row = {"ring": ring, "variant": label, "seeds": n}
            cells = [ring, label, str(n)]
            for q, _, _ in QUANTITIES:
                s = _stats([r[q] for r in results])
                row.update({f"{q}_mean": s[0], f"{q}_std": s[1], f"{q}_min": s[2],
                            f"{q}_max": s[3]})
                cells.append(_fmt(*s, n))
            rate_f = _stats([r["strain_rate_failure"] for r in results])[0]
            r_f = _stats([r["radius_failure"] for r in results])[0]
            t_s = _stats([r["separation_us"] for r in results])[0]
            rate_s = _stats([r["strain_rate_separation"] for r in results])[0]
            r_s = _stats([r["radius_separation"] for r in results])[0]
            band_f, band_s = _band(r_f, rate_f), _band(r_s, rate_s)
            row.update({"strain_rate_failure_per_s": rate_f, "radius_failure_m": r_f,
                        "grady_n_low": band_f[0], "grady_n_high": band_f[1],
                        "mott_n_low": band_f[2], "mott_n_high": band_f[3],
                        "separation_us": t_s, "strain_rate_separation_per_s": rate_s,
                        "grady_sep_n_low": band_s[0], "grady_sep_n_high": band_s[1],
                        "mott_sep_n_low": band_s[2], "mott_sep_n_high": band_s[3]})
            rows.append(row)
            md_rows.append("| " + " | ".join(cells) + " |")

            def rng(lo, hi):
                return "-" if math.isnan(lo) else f"{lo:.0f}-{hi:.0f}"
            md_band.append(
                f"| {ring} | {label} | {cells[3]} | "
                + ("-" if math.isnan(rate_f) else f"{rate_f:.3g}") + f" | {rng(*band_f[:2])} | "
                f"{rng(*band_f[2:])} | " + ("-" if math.isnan(t_s) else f"{t_s:.0f}") + " | "
                + ("-" if math.isnan(rate_s) else f"{rate_s:.3g}") + f" | {rng(*band_s[:2])} | "
                f"{rng(*band_s[2:])} |")

    def write_csv(p):
        with open(p, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=header)
            w.writeheader()
            for row in rows:
                w.writerow({k: ("" if isinstance(v, float) and math.isnan(v) else
                                (f"{v:.6g}" if isinstance(v, float) else v))
                            for k, v in row.items()})
    _replace(os.path.join(report, "table.csv"), write_csv)

    seeds = study["seeds"]
    lines = [f"# Study {study['name']} (Section {study.get('section', '?')})", "",
             study.get("description", ""), "",
             f"dx = {study['dx'] * 1e3:g} mm, end time = {study['end_time'] * 1e6:g} us, "
             f"{seeds} seed(s) per variant (steel/seed = 1..{seeds}). "
             + ("Cells: mean ± sample std [min, max] over the seeds." if seeds > 1 else
                "One seed: the seed scatter is not measured (run with --seeds N)."), "",
             "| ring | variant | seeds | " + " | ".join(h for _, h, _ in QUANTITIES) + " |",
             "|" + "---|" * (3 + len(QUANTITIES)), *md_rows, "",
             "Dust: failed particles and single-particle groups, as a fraction of the ring mass. "
             "Median: of the fragments in fragments.csv (seed mean). Lattice-symmetric: the "
             "fraction of the fragments of >= 1 g with a partner of the same mass (2 %) within "
             "3 mm of a place related by a symmetry of the cubic lattice "
             "(compare/lattice_symmetry.py).", "",
             "## Fragment count against the Grady and Mott estimates", "",
             "| ring | variant | fragments | eps_dot at first failure [1/s] | Grady N | Mott N | "
             "first separation [us] | eps_dot there [1/s] | Grady N | Mott N |",
             "|" + "---|" * 10, *md_band, "", GRADY_MOTT_NOTE, "",
             "Figures: fragment_masses.png (N(>= m), one curve per variant"
             + (", mean and min-max band over the seeds" if seeds > 1 else "") + "), "
             "crack_patterns.png (damage at the final snapshot, seen along the axis, seed 1)."]
    _replace(os.path.join(report, "table.md"),
             lambda p: open(p, "w").write("\n".join(lines) + "\n"))
    _plot_masses(groups, rings, os.path.join(report, "fragment_masses.png"))
    _plot_cracks(groups, rings, os.path.join(report, "crack_patterns.png"))
    return report
