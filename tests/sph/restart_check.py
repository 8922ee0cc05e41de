"""Helpers shared by the restart checks of both solvers (tests/sph/check_restart.py,
tests/fem/check_restart.py)."""
import json
import os
import re
import subprocess
import sys
import time
from pathlib import Path

# mpirun may start more ranks than there are cores (the tests share 2 vCPUs).
MPI_ENV = dict(os.environ, OMPI_MCA_rmaps_base_oversubscribe="1")


def run(cmd, expect=0, env=None):
    """Runs `cmd`; exits the check with its output unless it ends with status `expect`."""
    result = subprocess.run(cmd, capture_output=True, text=True, env=env)
    if result.returncode != expect:
        sys.exit(f"FAIL: {' '.join(cmd)} exited with {result.returncode}, expected {expect}:\n"
                 f"{result.stdout[-1500:]}\n{result.stderr[-1500:]}")
    return result


def children(pid):
    """Process ids of the children of `pid` (mpirun's ranks)."""
    found = []
    for task in Path(f"/proc/{pid}/task").iterdir():
        found += [int(c) for c in (task / "children").read_text().split()]
    return found


def checkpoint_steps(log):
    """Steps of the "checkpoint at t = T s, step N" lines in a run's log."""
    return [int(s) for s in re.findall(r"checkpoint at t = \S+ s, step (\d+)", log)]


def compare(reference, restarted, files, physics, label, failures, content=None):
    """Files byte for byte (through `content` if given) and summary.json's `physics` keys."""
    read = content or (lambda path: path.read_bytes())
    for name in files:
        a, b = reference / name, restarted / name
        if not a.exists() and not b.exists():
            continue
        if not b.exists() or read(a) != read(b):
            failures.append(f"{label}: {name} differs from the uninterrupted run")
        else:
            print(f"{label}: {name} identical")
    sa = json.loads((reference / "summary.json").read_text())
    sb = json.loads((restarted / "summary.json").read_text())
    for key in physics:
        if sa.get(key) != sb.get(key):
            failures.append(f"{label}: summary {key} {sa.get(key)} vs {sb.get(key)} restarted")
    if sb.get("status") != "completed":
        failures.append(f"{label}: restarted run's status is {sb.get('status')}")


def refused(cmd, pattern, label, failures, env=None):
    """`cmd` must exit with status 2 (bad input) and print a message matching `pattern`."""
    result = subprocess.run(cmd, capture_output=True, text=True, env=env)
    text = result.stdout + result.stderr
    match = re.search(pattern, text)
    if result.returncode != 2 or not match:
        failures.append(f"{label}: exit {result.returncode}, output {text[-400:]!r}; expected "
                        f"exit 2 and /{pattern}/")
    else:
        print(f"{label}: refused: {match.group(0)}")


def start_and_stop(cmd, log_file, stop, after, env=None, targets=None):
    """Starts `cmd` (stdout and stderr into `log_file`), waits until it has logged `after`
    checkpoints, sends signal `stop` to the processes `targets(pid)` names (default: the
    started process itself) and returns its exit status."""
    with open(log_file, "w") as log:
        process = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, env=env)
        deadline = time.time() + 300
        while len(checkpoint_steps(log_file.read_text())) < after:
            if process.poll() is not None or time.time() > deadline:
                process.kill()
                sys.exit(f"FAIL: {' '.join(cmd)} ended (or hung) before checkpoint {after}:\n"
                         f"{log_file.read_text()[-1500:]}")
            time.sleep(0.02)
        for pid in (targets(process.pid) if targets else None) or [process.pid]:
            os.kill(pid, stop)
        return process.wait(timeout=300)
