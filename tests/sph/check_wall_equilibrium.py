#!/usr/bin/env python3
"""The ring's wall is in radial equilibrium: no layer-to-layer stress mode (docs/sph.md, "Density
diffusion").

    check_wall_equilibrium.py EXE SOURCE_DIR WORK_DIR

Runs cases/ring_1x1.prm (on its charge) at dx = 1.5 mm with `steel/damage=none` to 30 us,
snapshots every 5 us, and reads the radial stress sigma_rr of the steel particles of the inner
axial layers (not the end faces), median per radial layer of the cylindrical layout (by the
particle's initial radius; compare/wall_profile.py), at 20, 25 and 30 us, when the push is over
and the wall flies free.

Independent estimate (hand calculation): radial equilibrium of the wall, d sigma_rr / dr = f(r)
= (sigma_tt - sigma_rr) / r + rho a_r, with sigma_rr = -p_products at the bore (compressive,
about -0.1 to -0.3 GPa at 20-30 us) and 0 at the outer surface. The wall's own radial momentum
balance makes the mean of f over the wall ~0 (rho a_r ~ -mean(sigma_tt) / r), so f is the
hoop stress' departure from its mean over r: in plastic flow sigma_tt is the flow stress, which
varies by much less than +-0.5 GPa across the wall (the material-point driver gives Y = 1.44-1.58
GPa at the ring's plastic strains and rates of 30-60 us, docs/fem_replay_check.md). So |f| <=
0.5e9 / 0.0345 = 1.5e10 Pa/m, and sigma_rr departs from the line between its two end values by
at most 1.5e10 x 9.5e-3 / 2 = 0.07 GPa. Criteria:
  - every interior layer (neither surface layer) has |sigma_rr| <= 0.3 GPa (the bound above,
    0.07 GPa, plus the products' pressure, and 0.2 GPa for the noise of a median of particles);
  - the layer-to-layer mode, |sigma_rr[k-1] - 2 sigma_rr[k] + sigma_rr[k+1]| / 4 at the interior
    layers (the amplitude of a pattern alternating from layer to layer), is at most 0.15 GPa: a
    smooth profile has about 0.
Before the density diffusion (`steel/sph/density diffusion = 0`) this run gave, at 30 us,
sigma_rr = +0.60 +1.45 -1.31 +0.75 -0.46 +0.50 GPa from the bore out (mode 1.20 GPa; this
check fails), and in the damaged ring the second layer failed by that tension.
"""
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import sph_check  # noqa: E402

ARGS = ["--dx", "1.5e-3", "--end-time", "30e-6", "--set", "steel/damage=none",
        "--set", "snapshot interval=5e-6"]
TIMES_US = (20.0, 25.0, 30.0)
INTERIOR_BOUND = 0.3e9  # Pa
MODE_BOUND = 0.15e9  # Pa


def main():
    exe, source, work = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3])
    work.mkdir(parents=True, exist_ok=True)
    out = work / "ring"
    summary = sph_check.run(exe, source / "cases" / "ring_1x1.prm", out, *ARGS)
    sys.path.insert(0, str(source / "compare"))
    import wall_profile  # the layer medians (compare/wall_profile.py)

    failures = []
    if summary.get("status") != "completed":
        failures.append(f"status {summary.get('status')}")
    profiles = wall_profile.profiles(out, TIMES_US)  # {snapshot time [us]: (depth, medians)}
    if len(profiles) != len(TIMES_US):
        failures.append(f"snapshots at {sorted(profiles)} us, not one at each of {TIMES_US} us")
    for t, (_, rows) in profiles.items():
        profile = rows[:, 0] * 1e9  # sigma_rr [Pa]
        mode = np.abs(profile[:-2] - 2 * profile[1:-1] + profile[2:]) / 4
        interior = np.abs(profile[1:-1])
        print(f"t = {t:.1f} us: sigma_rr per layer (bore -> outer) "
              + " ".join(f"{p / 1e9:+.2f}" for p in profile)
              + f" GPa; interior max |.| {interior.max() / 1e9:.2f}, mode {mode.max() / 1e9:.2f} GPa")
        if interior.max() > INTERIOR_BOUND:
            failures.append(f"t = {t:.1f} us: interior |sigma_rr| {interior.max() / 1e9:.2f} GPa > "
                            f"{INTERIOR_BOUND / 1e9} GPa (radial equilibrium: <= 0.07 GPa)")
        if mode.max() > MODE_BOUND:
            failures.append(f"t = {t:.1f} us: layer-to-layer mode {mode.max() / 1e9:.2f} GPa > "
                            f"{MODE_BOUND / 1e9} GPa")
    return sph_check.finish(failures)


if __name__ == "__main__":
    sys.exit(main())
