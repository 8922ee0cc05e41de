#!/usr/bin/env python3
"""The plot steps start their scripts without a shell (run_support/child_process.hpp).

Runs ringfrag-material --plot with an output directory and a title that would run `touch FILE`
if they went through a shell, and ringfrag-sph on a short ring with plots on into such a
directory; checks that FILE was not created and that the plots were (the names reached the
scripts as single arguments).

usage: check_no_shell.py RINGFRAG_MATERIAL RINGFRAG_SPH SOURCE_DIR WORK_DIR
"""
import pathlib
import shutil
import subprocess
import sys

material, sph, source, work = sys.argv[1], sys.argv[2], pathlib.Path(sys.argv[3]), pathlib.Path(sys.argv[4])
shutil.rmtree(work, ignore_errors=True)
work.mkdir(parents=True)
marker = work / "INJECTED"
hostile = str(work / f"out';touch {marker};'")
subprocess.run([material, "--max-strain", "0.05", "--plot", "-o", hostile + "_mp",
                "--title", f"x'; touch {marker}; echo '"], check=True)
assert not marker.exists(), "ringfrag-material ran its plot through a shell"
assert (pathlib.Path(hostile + "_mp") / "stress_strain.png").exists(), "no stress_strain.png"
subprocess.run([sph, str(source / "cases" / "ring_1x1.prm"), "--dx", "3e-3", "--end-time", "1e-6",
                "--threads", "1", "-o", hostile + "_sph"], check=True)
assert not marker.exists(), "ringfrag-sph ran its plot through a shell"
assert (pathlib.Path(hostile + "_sph") / "ring.png").exists(), "no ring.png"
print("no shell: OK")
