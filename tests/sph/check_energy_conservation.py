#!/usr/bin/env python3
"""Total energy conservation of the compatible energy equation (docs/sph.md, "The compatible
energy equation"; issue 17).

Independent value: the conservation law. The pair forces are equal and opposite, and each
particle's internal energy is charged with its share of the work those forces did over the two
half kicks that applied them, at the velocities of those kicks; the loads' and the hourglass
control's work are booked from the same half kicks. So kinetic + internal energy - external work
+ removed energy must stay at its initial value to round-off: summary.json's energy_error_rel
(drift relative to the larger of the initial total and the largest kinetic energy) below 1e-10,
against 0.3-1.5 % of the trapezoidal energy equation in the same runs. Runs that exercise every
term: two fluids with a shock, the programmed burn and a density ratio of 4.5 (Gurney, Eq. 1 and
the volume form with pressure traction), wall ghosts (Sod), the total-Lagrangian steel on its
charge with damage and failures (ring, 1 and 2 MPI ranks), and surface loads on the steel alone
(pressure ring, with failures). The rings' trapezoidal runs take Monaghan's viscosity: their
steel's viscosity reconstruction needs the compatible equation (the solver refuses the pair).

usage: check_energy_conservation.py EXE SOURCE_DIR WORK_DIR
"""
import sys
from pathlib import Path

from sph_check import finish, run

BOUND = 1e-10

RING = ["--dx", "3e-3", "--end-time", "10.5e-6", "--set", "ring/charge extension left=12e-3",
        "--set", "ring/charge extension right=12e-3"]

RUNS = [
    ("gurney", "verify_gurney.prm", ["--dx", "2e-3"], 1),
    ("gurney_volume_pressure", "verify_gurney.prm",
     ["--dx", "2e-3", "--set", "interface pair form=volume", "--set",
      "interface traction=pressure"], 1),
    ("sod", "verify_sod.prm", ["--dx", "2.5e-3"], 1),
    ("ring", "ring_1x1.prm", RING, 1),
    ("ring_2_ranks", "ring_1x1.prm", RING, 2),
    ("ring_pressure", "ring_1x1_pressure.prm", ["--dx", "3e-3", "--end-time", "20e-6"], 1),
]


def main():
    exe, source, work = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3])
    work.mkdir(parents=True, exist_ok=True)
    failures = []
    for name, case, args, ranks in RUNS:
        compatible = run(exe, source / "cases" / case, work / name, *args, ranks=ranks)
        monaghan = ["--set", "steel/sph/viscosity reconstruction=none"] if "ring" in case else []
        trapezoidal = run(exe, source / "cases" / case, work / (name + "_trapezoidal"), *args,
                          "--set", "energy equation=trapezoidal", *monaghan, ranks=ranks)
        error = compatible["energy_error_rel"]
        print(f"{name}: energy error {error:.2e} (trapezoidal {trapezoidal['energy_error_rel']:.2e})"
              f", {ranks} rank(s)")
        if not error < BOUND:
            failures.append(f"{name}: energy error {error:.3e} >= {BOUND:g}")
    return finish(failures)


if __name__ == "__main__":
    sys.exit(main())
