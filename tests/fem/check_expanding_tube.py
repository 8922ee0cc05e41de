#!/usr/bin/env python3
"""Large-deformation check (issue 12, item 2): cases/verify_expanding_tube.prm, the plane-strain
slice of the ring's tube, perfectly plastic (sigma_y = 880 MPa), its bore driven outwards at
20 m/s until it has doubled.

Independent value: the quasi-static pressure of a rigid-perfectly-plastic, incompressible von
Mises tube in plane strain, p = (2 / sqrt 3) sigma_y ln(b / a) with the current radii (Hill, The
Mathematical Theory of Plasticity, 1950, ch. V), a = a0 + v (t - t_ramp / 2) from the prescribed
motion and b^2 = b0^2 + a^2 - a0^2 from volume conservation. Checked: the FE's bore reaction
pressure (history.csv bore_pressure_pa, averaged over +-10 us against the elastic ringing) within
2 % of p at bore strains of 10, 25, 50, 75 and 100 %; the outer radius within 0.5 % of b; no
element eroded or inverted; energy error below 1 %.
usage: check_expanding_tube.py EXE SOURCE_DIR WORK_DIR [--h METRES]
"""
import math
import sys
from pathlib import Path

import numpy as np

from fem_check import finish, run

A0, B0, SIGMA_Y, SPEED, RAMP = 19.05e-3, 28.6e-3, 880e6, 20.0, 20e-6


def main():
    exe, source, work = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3])
    extra = sys.argv[4:]
    work.mkdir(parents=True, exist_ok=True)
    summary = run(exe, source / "cases" / "verify_expanding_tube.prm", work / "tube", *extra)
    h = np.genfromtxt(work / "tube" / "history.csv", delimiter=",", names=True)
    t = h["time_s"]
    a = A0 + np.where(t < RAMP, 0.5 * SPEED * t * t / RAMP, SPEED * (t - 0.5 * RAMP))
    b = np.sqrt(B0**2 + a**2 - A0**2)
    p_exact = 2 / math.sqrt(3) * SIGMA_Y * np.log(b / a)
    failures = []
    for strain in (0.10, 0.25, 0.50, 0.75, 1.00):
        window = np.abs(t - (0.5 * RAMP + strain * A0 / SPEED)) <= 10e-6
        p_fe, p_ref = h["bore_pressure_pa"][window].mean(), p_exact[window].mean()
        outer, b_ref = h["ring_outer_radius_m"][window].mean(), b[window].mean()
        print(f"bore strain {strain:4.2f}: p FE {p_fe / 1e6:7.2f} MPa, Hill {p_ref / 1e6:7.2f} MPa "
              f"({100 * (p_fe / p_ref - 1):+.2f} %); outer radius {outer * 1e3:.3f} mm, "
              f"b {b_ref * 1e3:.3f} mm")
        if abs(p_fe / p_ref - 1) > 0.02:
            failures.append(f"pressure at bore strain {strain}: {p_fe:.4g} Pa vs {p_ref:.4g} Pa")
        if abs(outer / b_ref - 1) > 0.005:
            failures.append(f"outer radius at bore strain {strain}: {outer:.5g} m vs {b_ref:.5g} m")
    if t[-1] < 0.5 * RAMP + A0 / SPEED - 10e-6:
        failures.append(f"the run ended at {t[-1]} s, before the bore doubled")
    if summary["n_eroded"] != 0:
        failures.append(f"{summary['n_eroded']} elements eroded (inverted)")
    if summary["energy_error_rel"] > 0.01:
        failures.append(f"energy error {summary['energy_error_rel']:.3g} > 1 %")
    return finish(failures)


if __name__ == "__main__":
    sys.exit(main())
