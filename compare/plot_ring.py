#!/usr/bin/env python3
"""Expansion history and fragment masses of one or more ring runs, in one figure.

usage: plot_ring.py RUN_DIR [RUN_DIR ...] [-o OUT.png] [--labels a,b] [--gurney MPS]

Each RUN_DIR holds history.csv (time_s, ring_mean_radius_m, ring_mean_radial_velocity_mps,
ring_hoop_stress_mid_pa, ring_max_damage, failed_mass_fraction, kinetic_energy_j,
internal_energy_j, total_energy_j) and fragments.csv (fragment_id, mass_kg, n_particles, x_m, y_m,
z_m, vx_mps, vy_mps, vz_mps; may have no rows). Panels: (a) mean radial velocity, with the Gurney
velocity as a dashed line if given; (b) mean radius; (c) mid-wall hoop stress, maximum damage and
failed mass fraction; (d) energies and the relative drift of the total; (e) cumulative fragment
number N(>= m) on a log mass axis; (f) a table of end-of-run numbers, with the lattice-symmetry
measure (compare/lattice_symmetry.py: the fragments of >= 1 g with a partner of the same mass
at a place related by a symmetry of the cubic lattice, and the mean of random placements of the
same masses), also printed for each run. One colour per run; the line
style tells the quantity where a panel shows several. With one run the default output is
RUN_DIR/ring.png; with several, -o is required. The PNG is written atomically (temporary + rename).

Other scripts import read_history, read_fragments and cumulative_distribution from here.
"""
import argparse
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import lattice_symmetry  # noqa: E402

HISTORY_COLUMNS = ["time_s", "ring_mean_radius_m", "ring_mean_radial_velocity_mps",
                   "ring_hoop_stress_mid_pa", "ring_max_damage", "failed_mass_fraction",
                   "kinetic_energy_j", "internal_energy_j", "total_energy_j"]
FRAGMENT_COLUMNS = ["fragment_id", "mass_kg", "n_particles", "x_m", "y_m", "z_m", "vx_mps",
                    "vy_mps", "vz_mps"]


def _read_columns(path, required):
    """CSV (lines starting with '#' are comments) -> {column: float array}; checks the header."""
    try:
        with open(path, newline="") as f:
            lines = [line for line in f if line.strip() and not line.lstrip().startswith("#")]
    except OSError as e:
        raise SystemExit(f"plot_ring: cannot read '{path}': {e.strerror}")
    if not lines:
        raise SystemExit(f"plot_ring: '{path}' has no header line; expected columns "
                         + ", ".join(required))
    reader = csv.reader(lines)
    header = [name.strip() for name in next(reader)]
    missing = [name for name in required if name not in header]
    if missing:
        raise SystemExit(f"plot_ring: '{path}' lacks column(s) {', '.join(missing)}; "
                         f"it has {', '.join(header)}")
    rows = [row for row in reader if row]
    try:
        values = np.array(rows, dtype=float).reshape(len(rows), len(header))
    except ValueError:
        raise SystemExit(f"plot_ring: '{path}' has a non-numeric value or a short row")
    return {name: values[:, i] for i, name in enumerate(header)}


def read_history(run_dir):
    """RUN_DIR/history.csv as {column: array} (SI units, as written)."""
    history = _read_columns(os.path.join(run_dir, "history.csv"), HISTORY_COLUMNS)
    if len(history["time_s"]) == 0:
        raise SystemExit(f"plot_ring: '{os.path.join(run_dir, 'history.csv')}' has no rows")
    return history


def read_fragments(run_dir):
    """RUN_DIR/fragments.csv as {column: array}; arrays are empty when no fragment formed."""
    return _read_columns(os.path.join(run_dir, "fragments.csv"), FRAGMENT_COLUMNS)


def cumulative_distribution(masses):
    """(masses sorted heaviest first, N(>= m) at each): N is 1, 2, ..., len(masses).

    This is the usual fragment mass distribution (Mott, Grady): plotted against m it falls from
    len(masses) at the lightest fragment to 1 at the heaviest.
    """
    ordered = np.sort(np.asarray(masses, dtype=float))[::-1]
    return ordered, np.arange(1, len(ordered) + 1)


def energy_drift(history):
    """(E_tot - E_tot(0)) / max|E_tot|: relative to the largest total, because the total at t = 0
    can be zero (a ring whose energy all comes from the explosive's programmed burn)."""
    total = history["total_energy_j"]
    scale = np.max(np.abs(total))
    return (total - total[0]) / scale if scale > 0 else np.zeros_like(total)


def default_label(run_dir):
    """The folder name; for out/<scene>/sph or .../fem, '<scene>/sph' says more than 'sph'."""
    path = os.path.normpath(os.path.abspath(run_dir))
    name = os.path.basename(path)
    if name in ("sph", "fem"):
        return os.path.basename(os.path.dirname(path)) + "/" + name
    return name


def _style_legend(ax, entries):
    """Which line style is which quantity, in one row between the title and the axes, where it
    hides no curve."""
    handles = [Line2D([], [], color="0.3", linestyle=style, label=label) for label, style in entries]
    ax.legend(handles=handles, loc="lower center", bbox_to_anchor=(0.5, 1.0), ncol=len(handles),
              fontsize=8, frameon=False, handlelength=2.2, columnspacing=1.0)


def plot_velocity(ax, runs, gurney):
    for run in runs:
        h = run["history"]
        ax.plot(h["time_s"] * 1e6, h["ring_mean_radial_velocity_mps"], color=run["color"],
                label=run["label"])
    if gurney is not None:
        ax.axhline(gurney, color="k", linestyle="--", linewidth=1, label=f"Gurney {gurney:.0f} m/s")
    ax.set(title="(a) mean radial velocity", xlabel="time [µs]", ylabel="velocity [m/s]")
    ax.legend(fontsize=8, loc="lower right")


def plot_radius(ax, runs):
    for run in runs:
        h = run["history"]
        ax.plot(h["time_s"] * 1e6, h["ring_mean_radius_m"] * 1e3, color=run["color"])
    ax.set(title="(b) mean radius", xlabel="time [µs]", ylabel="radius [mm]")


def plot_stress_and_damage(ax, runs):
    right = ax.twinx()
    for run in runs:
        h, color = run["history"], run["color"]
        ax.plot(h["time_s"] * 1e6, h["ring_hoop_stress_mid_pa"] / 1e6, color=color)
        right.plot(h["time_s"] * 1e6, h["ring_max_damage"], color=color, linestyle="--")
        right.plot(h["time_s"] * 1e6, h["failed_mass_fraction"], color=color, linestyle=":")
    ax.set_title("(c) hoop stress and damage", pad=22)
    ax.set(xlabel="time [µs]", ylabel="mid-wall hoop stress [MPa]")
    right.set_ylabel("damage, failed mass fraction [-]")
    right.set_ylim(-0.02, 1.02)
    _style_legend(ax, [("hoop stress", "-"), ("max damage (right)", "--"),
                       ("failed fraction (right)", ":")])


def plot_energies(ax, runs):
    right = ax.twinx()
    for run in runs:
        h, color = run["history"], run["color"]
        t = h["time_s"] * 1e6
        ax.plot(t, h["kinetic_energy_j"] / 1e3, color=color)
        ax.plot(t, h["internal_energy_j"] / 1e3, color=color, linestyle="--")
        ax.plot(t, h["total_energy_j"] / 1e3, color=color, linestyle=":")
        right.plot(t, energy_drift(h) * 100, color=color, linestyle="-.", linewidth=1)
    ax.set_title("(d) energies", pad=22)
    ax.set(xlabel="time [µs]", ylabel="energy [kJ]")
    right.set_ylabel("total-energy drift [% of max |E_tot|]")
    _style_legend(ax, [("kinetic", "-"), ("internal", "--"), ("total", ":"),
                       ("total drift (right)", "-.")])


def plot_fragment_masses(ax, runs):
    any_fragment = False
    for run in runs:
        masses, counts = cumulative_distribution(run["fragments"]["mass_kg"])
        if len(masses) == 0:
            ax.plot([], [], color=run["color"], label=f"{run['label']}: no fragments")
            continue
        any_fragment = True
        # Leading (heaviest, 0): the curve rises from zero at the heaviest fragment.
        ax.step(np.concatenate([masses[:1], masses]) * 1e3, np.concatenate([[0], counts]),
                where="post", color=run["color"], label=f"{run['label']}: {len(masses)} fragments")
    if any_fragment:
        ax.set_xscale("log")
    ax.set_ylim(bottom=0)
    ax.yaxis.set_major_locator(MaxNLocator(integer=True))
    ax.set(title="(e) fragment masses", xlabel="fragment mass m [g]",
           ylabel="number of fragments with mass ≥ m")
    ax.legend(fontsize=8, loc="upper right")


def symmetry_of(fragments):
    """lattice_symmetry's measure and random reference of a run's fragments (a dict)."""
    masses = fragments["mass_kg"]
    centres = np.column_stack([fragments["x_m"], fragments["y_m"], fragments["z_m"]])
    fraction, paired, considered = lattice_symmetry.paired_fraction(masses, centres)
    mean, p95 = lattice_symmetry.random_reference(masses, centres)
    return dict(fraction=fraction, paired=paired, considered=considered, random_mean=mean,
                random_p95=p95)


def summary_rows(run):
    h, masses = run["history"], run["fragments"]["mass_kg"]
    heaviest = f"{np.max(masses) * 1e3:.3g}" if len(masses) else "-"
    sym = run.get("symmetry") or symmetry_of(run["fragments"])
    return [f"{h['time_s'][-1] * 1e6:.4g}", f"{h['ring_mean_radial_velocity_mps'][-1]:.4g}",
            f"{h['ring_mean_radius_m'][-1] * 1e3:.4g}", f"{np.max(h['ring_max_damage']):.3g}",
            f"{h['failed_mass_fraction'][-1]:.3g}", f"{len(masses)}", heaviest,
            f"{sym['paired']}/{sym['considered']} (random {sym['random_mean']:.2f})",
            f"{np.max(np.abs(energy_drift(h))) * 100:.3g}"]


def plot_summary(ax, runs):
    ax.axis("off")
    names = ["end time [µs]", "final radial velocity [m/s]", "final mean radius [mm]",
             "max damage [-]", "failed mass fraction [-]", "fragments", "heaviest fragment [g]",
             "lattice-symmetric (>= 1 g)", "max |energy drift| [%]"]
    columns = [summary_rows(run) for run in runs]
    table = ax.table(cellText=[list(row) for row in zip(*columns)], rowLabels=names,
                     colLabels=[run["label"] for run in runs], loc="center", cellLoc="right")
    table.auto_set_font_size(False)
    table.set_fontsize(8)
    table.scale(1.0, 1.3)
    for (row, col), cell in table.get_celld().items():
        if row == 0 and col >= 0:
            cell.get_text().set_color(runs[col]["color"])
    ax.set_title("(f) end of run")


def plot_runs(runs, output, gurney=None):
    """Draws the six panels for `runs` (dicts with label, color, history, fragments) to output."""
    fig, axes = plt.subplots(2, 3, figsize=(16, 9))
    plot_velocity(axes[0, 0], runs, gurney)
    plot_radius(axes[0, 1], runs)
    plot_stress_and_damage(axes[0, 2], runs)
    plot_energies(axes[1, 0], runs)
    plot_fragment_masses(axes[1, 1], runs)
    plot_summary(axes[1, 2], runs)
    for ax in axes.flat[:5]:
        ax.grid(True, alpha=0.3)
    fig.suptitle("Ring expansion: " + ", ".join(run["label"] for run in runs))
    fig.tight_layout()
    # Temporary name + rename: a viewer or a killed script never sees half a PNG.
    temporary = output + ".tmp"
    fig.savefig(temporary, format="png", dpi=110)
    plt.close(fig)
    os.replace(temporary, output)


def parse_arguments(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("runs", nargs="+", metavar="RUN_DIR")
    parser.add_argument("-o", "--output", help="PNG to write (default RUN_DIR/ring.png, one run)")
    parser.add_argument("--labels", help="comma-separated legend labels, one per RUN_DIR")
    parser.add_argument("--gurney", type=float, metavar="MPS",
                        help="Gurney velocity [m/s], drawn as a dashed line in panel (a)")
    args = parser.parse_args(argv)
    if args.output is None:
        if len(args.runs) > 1:
            parser.error("with several RUN_DIRs, give the output file with -o OUT.png")
        args.output = os.path.join(args.runs[0], "ring.png")
    if args.labels is None:
        args.labels = [default_label(run) for run in args.runs]
    else:
        args.labels = args.labels.split(",")
        if len(args.labels) != len(args.runs):
            parser.error(f"--labels has {len(args.labels)} label(s) for {len(args.runs)} RUN_DIR(s)")
    return args


def main(argv=None):
    args = parse_arguments(sys.argv[1:] if argv is None else argv)
    cycle = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    runs = [dict(label=label, color=cycle[i % len(cycle)], history=read_history(run_dir),
                 fragments=read_fragments(run_dir))
            for i, (run_dir, label) in enumerate(zip(args.runs, args.labels))]
    for run in runs:
        run["symmetry"] = symmetry_of(run["fragments"])
        print(f"plot_ring: {run['label']}: {lattice_symmetry.describe(run['symmetry'])}")
    plot_runs(runs, args.output, args.gurney)
    print(f"plot_ring: wrote {args.output}")


if __name__ == "__main__":
    main()
