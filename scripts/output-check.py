#!/usr/bin/env python3
"""Runs a fixed set of SPH and FE cases into a directory, or compares two such directories.

    /usr/bin/python3 scripts/output-check.py run DIR [--quick]
    /usr/bin/python3 scripts/output-check.py compare BEFORE AFTER

For a refactoring that must not change the numbers (README, "How to add a scene / a model"):
run it before and after, then compare. history.csv, fragments.csv, fragment_count.csv,
bore_pressure.csv and profile.csv must be byte-identical; summary.json must have the same
value for every key of BEFORE except the measured speed, memory and wall-time entries. Keys
that only AFTER has (fields added) are listed, not failed.
"""
import json
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
BIN = pathlib.Path(__import__("os").environ.get("RINGFRAG_BIN", ROOT / "build" / "bin"))
# (solver, case, extra arguments)
CASES = [
    ("sph", "verify_sod", []),
    ("sph", "verify_plate_impact", []),
    ("sph", "verify_detonation", []),
    ("sph", "verify_gurney", []),
    ("sph", "verify_oscillating_plate", []),
    ("sph", "taylor_bar", []),
    ("sph", "ring_1x1", []),
    ("sph", "ring_1x1_pressure", ["--end-time", "20e-6"]),
    ("fem", "verify_lame", []),
    ("fem", "verify_plastic_collapse", []),
    ("fem", "taylor_bar", []),
    ("fem", "ring_1x1_pressure", ["--end-time", "10e-6"]),
]
QUICK = {"ring_1x1": ["--end-time", "30e-6"]}
FILES = ["history.csv", "fragments.csv", "fragment_count.csv", "bore_pressure.csv", "profile.csv"]
MEASURED = {"wall_time_s", "particle_steps_per_s", "peak_memory_bytes_per_particle", "profile_s",
            "exchange", "element_steps_per_s", "profile", "threads", "setup_wall_time_s",
            "stepping_element_steps_per_s"}


def run(out, quick):
    for solver, case, extra in CASES:
        if quick and case in QUICK:
            extra = QUICK[case]
        d = out / f"{case}_{solver}"
        cmd = [str(BIN / f"ringfrag-{solver}"), str(ROOT / "cases" / f"{case}.prm"), "-o", str(d)]
        cmd += extra + (["--no-plot", "--threads", "2"] if solver == "sph" else [])
        print(" ".join(cmd), flush=True)
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


def compare(before, after):
    bad = 0
    for d in sorted(p for p in before.iterdir() if p.is_dir()):
        if not (after / d.name).is_dir():
            print(f"not in {after}: {d.name}")
            continue
        for name in FILES:
            b, a = d / name, after / d.name / name
            if b.exists() and (not a.exists() or a.read_bytes() != b.read_bytes()):
                print(f"DIFFERS: {d.name}/{name}")
                bad += 1
        b, a = d / "summary.json", after / d.name / "summary.json"
        if b.exists():
            jb, ja = json.loads(b.read_text()), json.loads(a.read_text())
            for k, v in jb.items():
                if k not in MEASURED and ja.get(k, "<absent>") != v:
                    print(f"DIFFERS: {d.name}/summary.json {k}: {v} -> {ja.get(k, '<absent>')}")
                    bad += 1
            added = sorted(set(ja) - set(jb))
            if added:
                print(f"added in {d.name}/summary.json: {', '.join(added)}")
    print("identical" if bad == 0 else f"{bad} differences")
    return 1 if bad else 0


if __name__ == "__main__":
    if len(sys.argv) >= 3 and sys.argv[1] == "run":
        run(pathlib.Path(sys.argv[2]), "--quick" in sys.argv)
    elif len(sys.argv) == 4 and sys.argv[1] == "compare":
        sys.exit(compare(pathlib.Path(sys.argv[2]), pathlib.Path(sys.argv[3])))
    else:
        sys.exit(__doc__)
