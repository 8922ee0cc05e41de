#!/usr/bin/env python3
"""Checkpoint and restart of a distributed SPH run (issue 6, docs/checkpoint.md) on 2 MPI ranks.

    check_restart.py EXE SOURCE_DIR WORK_DIR

Independent value: the uninterrupted 2-rank run. A restart on the same rank count continues
from the same per-rank state (particles, remote ghosts and their lists, neighbour candidates,
load-balance weights, Zoltan's RCB cuts) with the same order of operations, so every output
must be byte-identical: history.csv, fragments.csv, fragment_count.csv, bore_pressure.csv and
summary.json's physics numbers. The exchange counters of summary.json (repartitions,
migrated particles, bytes sent, remote ghosts, last imbalance) must be identical too: they
differ as soon as one cut, one migration or one ghost list differs, so they show that the
restored cuts are the uninterrupted run's (the physics alone would not: it does not depend on
the partition). The reference run writes no checkpoints, so this also shows that writing one
changes nothing.

The scene is the 1:1 ring (cases/ring_1x1.prm) at dx = 3 mm (3,972 particles) to 10.5 us
(failure from 9.6 us, so the material history, failed flags and fragments are live) with "load
imbalance limit = 1", which repartitions at every candidate rebuild where the two ranks' loads
are not exactly even, one thread per rank, periodic checkpoints every 2.5 us. Its charge is
longer than the ring is wide, so the RCB cut is across the axis; the charge's extensions differ
(45 and 32 mm), so the products flow across the cut (migration) and the loads drift (about 30
repartitions in the run). With the charge cut to 12 mm on both sides (the serial check's ring)
the cut is a plane of symmetry: nothing migrates and nothing is repartitioned.
1. the ranks are killed with SIGKILL as soon as the first checkpoint exists (a crashed node);
2. restarted from it in the same directory, the run is stopped by SIGTERM sent to the last rank
   only after two more periodic checkpoints: both ranks must agree to write a checkpoint at the
   next step boundary (a later step), exit with 128 + 15 and write status "interrupted";
   repartitions and migrations happened before that checkpoint (its summary counts them);
3. restarted from the signal's checkpoint it runs to the end (more repartitions and
   migrations after the checkpoint), which is compared.
Refusals (exit status 2, the cause named): the 2-rank checkpoint on 1 rank; another case on 2
ranks; a damaged section of rank 1 only (rank 1 finds it, rank 0 must stop too instead of
waiting for it).
"""
import json
import shutil
import signal
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "sph"))
from restart_check import (MPI_ENV, checkpoint_steps, children, compare,  # noqa: E402
                           refused, run, start_and_stop)
from sph_check import finish, mpi_command  # noqa: E402

RANKS = 2
ARGS = ["--dx", "3e-3", "--end-time", "10.5e-6", "--set", "load imbalance limit=1"]
EVERY = ["--set", "checkpoint interval=2.5e-6"]
OUTPUTS = ["history.csv", "fragments.csv", "fragment_count.csv", "bore_pressure.csv"]
PHYSICS = ["n_fragments", "largest_fragment_kg", "ring_mass_kg", "dust_mass_kg",
           "first_failure_time_s", "end_time_s", "n_particles", "n_steps", "energy_error_rel",
           "final_max_pressure_pa", "neighbour_builds", "ranks"]
EXCHANGE = ["bytes_sent", "remote_ghosts", "migrated", "redistributions", "refreshes",
            "repartitions", "last_imbalance"]


def command(exe, source, out, ranks, *extra):
    return [*mpi_command(ranks), exe, str(source / "cases" / "ring_1x1.prm"), "-o", str(out),
            "--no-plot", "--threads", "1", *ARGS, *extra]


def summary(directory):
    return json.loads((directory / "summary.json").read_text())


def reference_run(argv):
    """The command line's EXE, SOURCE_DIR and WORK_DIR (emptied), and the uninterrupted 2-rank
    run without checkpoints in WORK_DIR/reference with its summary."""
    exe, source, work = argv[1], Path(argv[2]), Path(argv[3])
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    reference = work / "reference"
    run(command(exe, source, reference, RANKS), env=MPI_ENV)
    return exe, source, work, reference, summary(reference)


def main():
    exe, source, work, reference, ref = reference_run(sys.argv)
    failures = []

    chain = work / "chain"
    code = start_and_stop(command(exe, source, chain, RANKS, *EVERY), work / "chain_1.log",
                          signal.SIGKILL, 1, MPI_ENV, children)
    print(f"killed: exit {code}, checkpoints at steps "
          f"{checkpoint_steps((work / 'chain_1.log').read_text())}")
    if code == 0 or (chain / "summary.json").exists():
        failures.append(f"the killed run was not killed mid-way (exit {code})")
    restart = ["--restart", str(chain / "checkpoint.bin")]
    log = work / "chain_2.log"
    code = start_and_stop(command(exe, source, chain, RANKS, *EVERY, *restart), log,
                          signal.SIGTERM, 2, MPI_ENV, lambda pid: children(pid)[-1:])
    steps = checkpoint_steps(log.read_text())
    interrupted = summary(chain)
    print(f"restarted, then SIGTERM to the last rank: exit {code}, status "
          f"{interrupted.get('status')}, checkpoints at steps {steps}, exchange so far "
          f"{interrupted['exchange']}")
    if code != 128 + signal.SIGTERM or interrupted.get("status") != "interrupted":
        failures.append(f"SIGTERM: exit {code}, status {interrupted.get('status')}; expected "
                        f"143, interrupted")
    if len(steps) < 3 or steps[-1] <= steps[1]:
        failures.append(f"SIGTERM: no checkpoint after the periodic ones (steps {steps})")
    run(command(exe, source, chain, RANKS, *EVERY, *restart), env=MPI_ENV)
    compare(reference, chain, OUTPUTS, PHYSICS, "2 ranks: SIGKILL, restart, SIGTERM, restart",
            failures)
    final = summary(chain)
    for key in EXCHANGE:
        if ref["exchange"][key] != final["exchange"][key]:
            failures.append(f"exchange {key}: {ref['exchange'][key]} uninterrupted, "
                            f"{final['exchange'][key]} restarted (other cuts or ghost lists)")
    print(f"exchange counters as uninterrupted: {final['exchange']}")
    for key in ("repartitions", "migrated"):
        before, after = interrupted["exchange"][key], final["exchange"][key]
        if not 0 < before < after:
            failures.append(f"{key}: {before} before the signal's checkpoint, {after} at the "
                            f"end; the check needs some on both sides")

    checkpoint = chain / "checkpoint.bin"
    probe = work / "refused"
    refused(command(exe, source, probe, 1, "--restart", str(checkpoint)),
            r"was written by 2 MPI rank\(s\); restart it on 2, not 1", "1 rank", failures,
            MPI_ENV)
    refused(command(exe, source, probe, RANKS, "--set", "steel/damage=none", "--restart",
                    str(checkpoint)),
            r"is of another case.*'steel/damage'", "another case", failures, MPI_ENV)
    damaged = work / "damaged.bin"
    data = bytearray(checkpoint.read_bytes())
    data[-1000] ^= 0xFF  # in the last section: rank 1's
    damaged.write_bytes(data)
    refused(command(exe, source, probe, RANKS, "--restart", str(damaged)),
            r"is damaged: the checksum of rank 1's section", "damaged section of rank 1",
            failures, MPI_ENV)

    size = checkpoint.stat().st_size
    n = ref["n_particles"]
    print(f"2-rank checkpoint: {size} bytes for {n} particles, {size / n:.0f} bytes per particle")
    return finish(failures)


if __name__ == "__main__":
    sys.exit(main())
