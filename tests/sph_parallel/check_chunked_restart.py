#!/usr/bin/env python3
"""Checkpoints written in parallel in many pieces (docs/checkpoint.md, "Write path"), 2 ranks.

    check_chunked_restart.py EXE SOURCE_DIR WORK_DIR

Every rank writes its own section with MPI_File_write_at_all in calls of at most the chunk
limit; RINGFRAG_CHECKPOINT_CHUNK_BYTES=4096 (the test hook) makes each section of about 2.3 MB
take some 550 calls at as many offsets, the path a section over the default 1 GiB limit takes.
Independent values: the uninterrupted 2-rank run without checkpoints, and the file's bytes.

The scene is tests/sph_parallel/check_restart.py's (1:1 ring at dx = 3 mm to 10.5 us on 2 ranks,
one thread each, "load imbalance limit = 1"), checkpoints every 2.5 us (at 2.5, 5, 7.5, 10 us):
1. the chunked run, over a stale 8 MB checkpoint.bin.tmp (a write killed half-way): its
   outputs are the uninterrupted run's (writing checkpoints changes nothing);
2. checkpoint.bin and checkpoint.previous.bin, read here: the file type, each file exactly as
   long as its header and the sections the header lists (nothing of the stale temporary left),
   each section's FNV-1a 64 (computed here) its header checksum;
3. restarted from each of the two (still with 4,096-byte calls: the restart from the previous
   one writes the 10 us checkpoint again) to the end: history, fragments, fragment count, bore
   pressure, failures, tracers, ring load and end pressures, summary physics and the exchange
   counters byte for byte the uninterrupted run's.
"""
import os
import struct
import sys
from pathlib import Path

# After this folder (sys.path[0]): tests/sph has a check_restart.py of its own.
sys.path.insert(1, str(Path(__file__).resolve().parent.parent / "sph"))
from restart_check import MPI_ENV, checkpoint_steps, compare, run  # noqa: E402
from sph_check import finish  # noqa: E402
from check_restart import (EVERY, EXCHANGE, OUTPUTS, PHYSICS, RANKS, command,  # noqa: E402
                           reference_run, summary)

CHUNK = 4096
# restart_2_ranks' outputs and the ring's other text outputs
FILES = OUTPUTS + ["failures.csv", "tracers.csv", "ring_load.csv", "end_pressure_lower.csv",
                   "end_pressure_upper.csv"]
CHUNKED_ENV = dict(MPI_ENV, RINGFRAG_CHECKPOINT_CHUNK_BYTES=str(CHUNK))


def fnv1a64(data):
    h = 14695981039346656037
    for byte in data:
        h = ((h ^ byte) * 1099511628211) & 0xFFFFFFFFFFFFFFFF
    return h


def check_file(path, failures):
    """The layout of run_support/checkpoint_file.hpp: magic, uint32 version, uint64 header
    length, the header (ending with the vectors of section lengths and checksums: a uint64
    count, then the values), the sections in rank order."""
    data = path.read_bytes()
    if data[:12] != b"RINGFRAGCKPT":
        failures.append(f"{path.name}: not a checkpoint")
        return
    (header_length,) = struct.unpack_from("<Q", data, 16)
    header_end = 24 + header_length
    tail = struct.unpack_from(f"<{2 * (RANKS + 1)}Q", data, header_end - 16 * (RANKS + 1))
    sizes, checksums = tail[1:RANKS + 1], tail[RANKS + 2:]
    if tail[0] != RANKS or tail[RANKS + 1] != RANKS:
        failures.append(f"{path.name}: header lists {tail[0]} sections, expected {RANKS}")
        return
    if len(data) != header_end + sum(sizes):
        failures.append(f"{path.name}: {len(data)} bytes, header and sections {header_end} + "
                        f"{sum(sizes)}")
    offset = header_end
    for rank, (size, checksum) in enumerate(zip(sizes, checksums)):
        if fnv1a64(data[offset:offset + size]) != checksum:
            failures.append(f"{path.name}: rank {rank}'s section does not match its checksum")
        offset += size
    calls = [-(-size // CHUNK) for size in sizes]
    print(f"{path.name}: {len(data)} bytes, sections {list(sizes)} match their checksums; "
          f"written in {calls} calls of at most {CHUNK} bytes")
    if min(calls) < 100:
        failures.append(f"{path.name}: sections {sizes} too small for many chunks")


def main():
    exe, source, work, reference, ref = reference_run(sys.argv)
    failures = []

    chunked = work / "chunked"
    chunked.mkdir()
    (chunked / "checkpoint.bin.tmp").write_bytes(os.urandom(8 << 20))
    log = run(command(exe, source, chunked, RANKS, *EVERY), env=CHUNKED_ENV).stderr
    print(f"chunked run: checkpoints at steps {checkpoint_steps(log)}")
    compare(reference, chunked, FILES, ["n_steps", "energy_error_rel", "n_fragments"],
            "run writing chunked checkpoints", failures)
    if (chunked / "checkpoint.bin.tmp").exists():
        failures.append("the stale checkpoint.bin.tmp is still there")
    last, previous = chunked / "checkpoint.bin", chunked / "checkpoint.previous.bin"
    for path in (last, previous):
        check_file(path, failures)

    for name, checkpoint in (("last", last), ("previous", previous)):
        restarted = work / f"from_{name}"
        run(command(exe, source, restarted, RANKS, *EVERY, "--restart", str(checkpoint)),
            env=CHUNKED_ENV)
        compare(reference, restarted, FILES, PHYSICS, f"restart from the {name} checkpoint",
                failures)
        final = summary(restarted)
        differing = [k for k in EXCHANGE if ref["exchange"][k] != final["exchange"][k]]
        if differing:
            failures.append(f"restart from the {name} checkpoint: exchange counters {differing} "
                            f"differ from the uninterrupted run's")
    return finish(failures)


if __name__ == "__main__":
    sys.exit(main())
