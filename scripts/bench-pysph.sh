#!/bin/bash
# ringfrag-sph against PySPH (issue 14): the same machine, one thread each, PySPH's own
# solid-mechanics examples against our nearest scenes; prints a markdown table of particle-steps
# per second and neighbour-pair interactions per second, and the ratios ours / PySPH.
#
#   bash scripts/bench-pysph.sh [OUT_DIR]      # default /tmp/bench-pysph; ~2.5 min on 2 vCPUs
#
# Installs nothing. Needs: build/bin/ringfrag-sph (Release), python3-pysph (Debian 12: 1.0~b1,
# `apt-get install -y python3-pysph`), python3-scipy and python3-h5py (the pair counts).
# Not part of the test suite: the figures depend on the machine and its load.
#
# The pairs (PySPH 1.0~b1 ships five solid-mechanics examples; only impact3d.py is 3D):
#   3D  ours `taylor bar` (cases/taylor_bar.prm: steel cylinder on a rigid wall at 208 m/s)
#       vs PySPH impact3d.py (steel sphere into an aluminium plate at 3.1 km/s). The nearest we
#       have: 3D, one elastic-plastic body hitting something, Mie-Gruneisen (ours) / stiffened
#       gas (PySPH), artificial stress 0.3 in both. dx = D/24 gives ours 35,840 particles
#       against PySPH's 36,962. Kernels differ (ours cubic spline, h = 1.2 dx, support 2.4 dx;
#       PySPH Gaussian, h = 1.3 dx, support 3h = 3.9 dx): PySPH has ~3.4x the neighbours per
#       particle, which is why the pair-interaction rate is the fairer of the two figures here.
#       A second row runs ours with h = 1.95 dx, the same support as PySPH's (3.9 dx).
#   2D  ours `rubber rings` (cases/hard_rubber_rings.prm) vs PySPH rings.py: the same problem
#       (Gray, Monaghan & Swift 2001 colliding rings, ri = 3 cm, ro = 4 cm, 2 mm gap, 0.059 c0,
#       nu = 0.3975, artificial stress 0.3). Matched: dx = 0.5 mm (ours 1 mm in the case file)
#       and h = 1.5 dx (ours 1.2) as in rings.py, cubic spline in both: 17,608 / 17,592
#       particles. (PySPH uses E = 1e7, rho0 = 1 with metres, c0 = 100x ours: its dt = 1e-8 s,
#       ours ~2.2 us by CFL; the same number of steps is the same work.)
#   2D  ours `oscillating plate` (cases/verify_oscillating_plate.prm) vs PySPH
#       oscillating_plate.py: the same cantilever (L = 0.2 m, H = 0.02 m, E = 2 MPa, nu = 0.3975,
#       rho0 = 1000). Matched: dx = 2 mm (both), h = 1.3 dx (ours 1.2 in the case file),
#       V_f = 0.05 (ours 0.01). Small (1,040 / 1,593 particles: PySPH's count includes its
#       clamp walls, ours its 4 clamp columns): this row measures per-step overhead as much as
#       pair work.
# Steps: a fixed count for PySPH (--max-steps; its examples use a fixed dt), a fixed end time for
# ours (CFL time step) chosen to give about the same count; each code's own count is reported
# and used. The end times are far below the scenes' own: this times the stepping, not the
# physics (the rings do not yet touch; the bar and the sphere have just struck).
#
# Timing: PySPH "Run took" (its solver loop: steps plus the initial acceleration evaluation;
# excludes Python start-up, particle creation and the Cython compilation). Each example is run
# once beforehand with --max-steps 1 so that its Cython kernels are compiled (~10-20 s, cached in
# ~/.pysph/source) before the timed run. Ours: summary.json wall_time_s, the run's own clock
# from the start of its set-up (scene, particle layout, first neighbour search, first snapshot)
# to the end: it includes set-up that PySPH's figure leaves out, which counts against ours.
# Snapshots and history only at the start and end (intervals of 1 s), --no-plot.
# Threads: ours --threads 1; PySPH runs serial by default (no --openmp); OMP_NUM_THREADS=1 too.
# Pairs: ordered pairs within the kernel support on the initial positions, counted the same way
# for both codes (scripts/bench_pysph_pairs.py); pair interactions/s = pairs x steps / wall.
# PySPH's predictor-corrector (EPEC) evaluates all pair sums twice per step, ours (leapfrog)
# once: the "evals/step" column; the pair rate below counts each step's pairs once.
set -euo pipefail

here=$(cd "$(dirname "$0")/.." && pwd)
ours_bin=$here/build/bin/ringfrag-sph
pairs=$here/scripts/bench_pysph_pairs.py
out=${1:-/tmp/bench-pysph}
py=/usr/bin/python3

if ! $py -c "import pysph" 2>/dev/null; then
  echo "bench-pysph.sh: PySPH is missing; install it from Debian: apt-get install -y python3-pysph" >&2
  exit 1
fi
if [[ ! -x $ours_bin ]]; then
  echo "bench-pysph.sh: $ours_bin missing; build it: cmake -S . -B build -DCMAKE_BUILD_TYPE=Release && cmake --build build -j2 --target ringfrag-sph" >&2
  exit 1
fi
examples=$($py -c "import pysph.examples.solid_mech as m; print(m.__path__[0])")
export OMP_NUM_THREADS=1
mkdir -p "$out"
rows=()

# run_pysph NAME EXAMPLE STEPS SUPPORT_OVER_H -> sets p_n p_steps p_evals p_wall p_pairs
run_pysph() {
  local name=$1 example=$examples/$2.py steps=$3 support=$4 dir=$out/pysph_$1
  rm -rf "$dir"
  # compile (or find in the cache) the example's Cython kernels; not timed
  $py "$example" --disable-output --max-steps 1 -d "$dir" > "$dir.compile.log" 2>&1
  $py "$example" --disable-output --max-steps "$steps" -d "$dir" > "$dir.log" 2>&1
  p_wall=$(sed -n 's/.*Run took: \([0-9.e+-]*\) secs.*/\1/p' "$dir.log")
  # profile_info.csv: calls of each timed function; stage2 once per step
  p_steps=$(awk -F, '$3 == "Integrator.stage2" {print $4}' "$dir/profile_info.csv")
  p_evals=$(awk -F, '$3 == "acceleration_eval_0" {print $4}' "$dir/profile_info.csv")
  read -r p_n p_pairs < <($py "$pairs" pysph "$example" "$support" 2>/dev/null | tail -1)
}

# run_ours NAME CASE H END_TIME [--set ...] -> sets o_n o_steps o_wall o_pairs
run_ours() {
  local name=$1 case=$here/cases/$2 h=$3 end=$4 dir=$out/ours_$1
  shift 4
  rm -rf "$dir"
  "$ours_bin" "$case" -o "$dir" --threads 1 --no-plot --end-time "$end" \
    --set "snapshot interval=1" --set "history interval=1" "$@" > "$dir.log" 2>&1
  read -r o_n o_steps o_wall < <($py -c "import json, sys; s = json.load(open(sys.argv[1]))
print(s['n_particles'], s['n_steps'], s['wall_time_s'])" "$dir/summary.json")
  read -r o_n_snapshot o_pairs < <($py "$pairs" ours "$dir/snapshots/snapshot_00000.h5" 2 "$h")
  [[ $o_n_snapshot == "$o_n" ]] || { echo "bench-pysph.sh: $name: snapshot has $o_n_snapshot of $o_n particles" >&2; exit 1; }
}

# row LABEL DIM -> appends a table row from the last run_ours and run_pysph
row() {
  rows+=("$($py - "$1" "$2" "$o_n" "$o_steps" "$o_wall" "$o_pairs" \
    "$p_n" "$p_steps" "$p_evals" "$p_wall" "$p_pairs" <<'EOF'
import sys
label, dim = sys.argv[1:3]
on, osteps, owall, opairs, pn, psteps, pevals, pwall, ppairs = map(float, sys.argv[3:])
ops, pps = on * osteps / owall, pn * psteps / pwall          # particle-steps/s
oint, pint = opairs * osteps / owall, ppairs * psteps / pwall  # pair interactions/s
print(f"| {label} | {dim} | {on:,.0f} / {pn:,.0f} | {opairs / on:.1f} / {ppairs / pn:.1f} "
      f"| {osteps:.0f} / {psteps:.0f} | 1 / {pevals / psteps:.0f} | {owall:.2f} / {pwall:.2f} "
      f"| {ops:.3g} / {pps:.3g} | **{ops / pps:.2f}** | {oint:.3g} / {pint:.3g} "
      f"| **{oint / pint:.2f}** |")
EOF
)")
}

echo "bench-pysph.sh: $(date '+%Y-%m-%d %H:%M'), load before: $(uptime | sed 's/.*load average: //')" >&2

# 3D: ours Taylor bar at D/24 (h = 1.2 dx: the case file's factor), ~200 steps of ~9 ns;
# PySPH impact3d 40 steps of 1 ns (~1.4 s each: its 174 neighbours per particle, twice a step)
run_ours taylor_bar taylor_bar.prm "$($py -c 'print(1.2 * 0.3175e-3)')" 1.75e-6 --dx 0.3175e-3
run_pysph impact3d impact3d 40 3   # Gaussian: support 3 h
row "taylor bar vs impact3d.py" 3D
# The same bar with h = 1.95 dx: support 3.9 dx, impact3d's (3 x 1.3 dx), so that both codes
# loop over about as many neighbours (ours 215 per particle in the compact bar, PySPH 174 in its
# 5-layer plate); compared with the same impact3d run (~128 steps: dt grows with h)
run_ours taylor_bar_h195 taylor_bar.prm "$($py -c 'print(1.95 * 0.3175e-3)')" 1.75e-6 \
  --dx 0.3175e-3 --set "smoothing length factor=1.95"
row "taylor bar, h = 1.95 dx, vs impact3d.py" 3D

# 2D rings: dx = 0.5 mm and h = 1.5 dx like rings.py, ~200 steps each
run_ours rubber_rings hard_rubber_rings.prm 0.75e-3 4.4e-4 --dx 0.5e-3 \
  --set "smoothing length factor=1.5"
run_pysph rings rings 200 2        # cubic spline: support 2 h
row "rubber rings vs rings.py" 2D

# 2D plate: dx = 2 mm (both), h = 1.3 dx and V_f = 0.05 like oscillating_plate.py, ~2000 steps
run_ours oscillating_plate verify_oscillating_plate.prm 2.6e-3 0.0215 \
  --set "smoothing length factor=1.3" --set "oscillating plate/velocity factor=0.05"
run_pysph oscillating_plate oscillating_plate 2000 2
row "oscillating plate vs oscillating_plate.py" 2D

echo "bench-pysph.sh: load after: $(uptime | sed 's/.*load average: //')" >&2
echo "| scene pair (ours vs PySPH) | dim | particles | neighbours / particle | steps | evals / step | wall [s] | particle-steps/s | ratio | pair interactions/s | ratio |"
echo "|---|---|---|---|---|---|---|---|---|---|---|"
printf '%s\n' "${rows[@]}"
echo
echo "Cells: ours / PySPH; ratio: ours / PySPH. One thread each; outputs in $out."
