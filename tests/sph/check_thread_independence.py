#!/usr/bin/env python3
"""Results do not depend on the thread count.

    check_thread_independence.py EXE SOURCE_DIR WORK_DIR

The solver gathers per particle over neighbour lists in a fixed order (sph/neighbour_search.hpp),
so a run with --threads 1 and one with --threads 2 must write bitwise identical history.csv
(and fragments.csv, fragment_count.csv, failures.csv, profile.csv where written). Runs the Sod
case (cases/verify_sod.prm, its default dx), a short ring (cases/ring_1x1.prm --dx 3e-3
--end-time 3e-6) and the same ring broken into pieces: at dx = 3 mm with its charge extensions
cut to 12 mm (as tests/sph_parallel/check_ranks.py, which asserts the same across MPI ranks; the
full 45 / 32 mm charge runs away at this coarse dx, docs/sph.md "Particle layouts") to 100 us,
with a brittler LEf (steel/damage/S = 10 MPa, a third of the calibrated value; with it the ring
has 9 fragments at 100 us; with the calibrated S the 3-mm ring holds together to 150 us since the
rings' viscosity reconstruction, docs/sph.md "The viscosity in plastic flow"); that run must give
at least 2 fragments, so that the fragment list is tested and not one piece. On a difference, prints the first differing line of
each file and fails.
"""
import subprocess
import sys
from pathlib import Path

RUNS = {
    "sod": ("verify_sod.prm", []),
    "ring": ("ring_1x1.prm", ["--dx", "3e-3", "--end-time", "3e-6"]),
    "ring_fragments": ("ring_1x1.prm", ["--dx", "3e-3", "--end-time", "100e-6",
                                        "--set", "ring/charge extension left=12e-3",
                                        "--set", "ring/charge extension right=12e-3",
                                        "--set", "steel/damage/S=1e7"]),
}
# Runs whose fragments.csv must hold at least this many fragments (else the check tests nothing).
MIN_FRAGMENTS = {"ring_fragments": 2}
COMPARED = ["history.csv", "fragments.csv", "fragment_count.csv", "failures.csv", "profile.csv"]


def run(exe, case, out, threads, args):
    cmd = [exe, str(case), "-o", str(out), "--no-plot", "--threads", str(threads), *args]
    result = subprocess.run(cmd, capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit(f"FAIL: {' '.join(cmd)} exited with {result.returncode}:\n{result.stderr[-2000:]}")


def first_difference(a, b):
    la, lb = a.read_text().splitlines(), b.read_text().splitlines()
    for i, (x, y) in enumerate(zip(la, lb)):
        if x != y:
            return f"line {i + 1}:\n      1 thread:  {x}\n      2 threads: {y}"
    if len(la) != len(lb):
        return f"line counts differ: {len(la)} vs {len(lb)}"
    return None


def main():
    exe, source, work = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3])
    work.mkdir(parents=True, exist_ok=True)
    failures = []
    for name, (case, args) in RUNS.items():
        outs = {}
        for threads in (1, 2):
            outs[threads] = work / f"{name}_threads{threads}"
            run(exe, source / "cases" / case, outs[threads], threads, args)
        if name in MIN_FRAGMENTS:
            rows = len((outs[1] / "fragments.csv").read_text().splitlines()) - 1
            print(f"{name}: {rows} fragments")
            if rows < MIN_FRAGMENTS[name]:
                failures.append(f"{name}: {rows} fragment(s), fewer than {MIN_FRAGMENTS[name]}: "
                                "the fragment list is not tested")
        for f in COMPARED:
            a, b = outs[1] / f, outs[2] / f
            if not a.exists() and not b.exists():
                continue
            if a.exists() != b.exists():
                failures.append(f"{name}: {f} written by one run only")
                continue
            if a.read_bytes() == b.read_bytes():
                print(f"{name}: {f} identical ({len(a.read_text().splitlines())} lines)")
                continue
            difference = first_difference(a, b)
            print(f"{name}: {f} DIFFERS, first at {difference}")
            failures.append(f"{name}: {f} differs between 1 and 2 threads")
    if failures:
        sys.exit("FAIL (thread-dependent results, a solver bug): " + "; ".join(failures))
    print("PASS: 1 and 2 threads give bitwise identical outputs")


if __name__ == "__main__":
    main()
