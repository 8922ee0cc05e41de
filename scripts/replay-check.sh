#!/usr/bin/env bash
# The cross-check on the production run's own loading (issue 12, items 3-4): the ring on its
# charge (SPH, cases/ring_RING.prm) records the products' force on the ring, as a specific force
# per cell of the ring's initial section (ring_load.csv, docs/sph.md "Recorded ring load") and as
# a bore pressure per axial bin (bore_pressure.csv, with end_pressure_{lower,upper}.csv); the ring
# alone (cases/ring_RING_pressure.prm) is then driven by the recorded ring load in both solvers
# (`bore/loading = recorded load`), and, as the variant the issue first asked for, by the bore
# table in the FE; compare/ringfrag-compare and compare/tracer_compare.py set them side by side,
# the charge run as the reference.
#   bash scripts/replay-check.sh [SIZE_M] [RINGS] [END_S] [DAMAGE] [FE_SIZES]
#   defaults: 1.5e-3 "1x1 2x1" 30e-6 none SIZE_M  (DAMAGE: none, or the case's own model with
#   "case"; FE_SIZES: the FE element sizes to replay on, e.g. "1.5e-3 1.0e-3 0.75e-3")
# Writes out/replay_check/h<SIZE>_t<END>_<DAMAGE>/<ring>/{charge,sph,fem_h<S>...,fem_table,compare}
# (compare/: expansion and hoop-stress plots and metrics, tracers.png and tracers.md). About 3 min
# per ring at 1.5 mm to 30 us on 2 cores.
# Environment: RINGFRAG_SKIP_BUILD=1 uses build/bin as it is (no cmake --build, e.g. in a worktree
# whose build/ is not its own); RINGFRAG_THREADS (SPH threads, default 2) and RINGFRAG_RANKS (FE
# MPI ranks, default 2); RINGFRAG_SKIP_TABLE=1 leaves out the bore-and-end-table FE variant;
# RINGFRAG_FE_INTEGRATION, the FE replays' element (`fem/integration`, default "full", 8 points):
# "one point" for FE sizes below 1 mm with damage off. There the 8-point element localises the
# upper bore corner's shear at one Gauss point (adiabatic softening) and inverts (the 2:1 ring at
# 0.75 mm); the uniform-strain element cannot localise below an element and does not
# (docs/fem_replay_check.md, "The 2:1 ring at 0.75 mm"). With damage on it is not yet checked.
set -euo pipefail
cd "$(dirname "$0")/.."
size="${1:-1.5e-3}"
rings="${2:-1x1 2x1}"
end="${3:-30e-6}"
damage="${4:-none}"
fe_sizes="${5:-$size}"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
[ "${RINGFRAG_SKIP_BUILD:-0}" = 1 ] ||
  cmake --build build -j"$(nproc)" --target ringfrag-sph ringfrag-fem >/dev/null
threads="${RINGFRAG_THREADS:-2}"
ranks="${RINGFRAG_RANKS:-2}"
out=${RINGFRAG_REPLAY_OUT:-out/replay_check/h${size}_t${end}_${damage}}
options=(--end-time "$end")
[ "$damage" = case ] || options+=(--set "steel/damage=$damage")
integration="${RINGFRAG_FE_INTEGRATION:-full}"
for ring in $rings; do
  dir=$out/$ring
  mkdir -p "$dir"
  echo "== ring $ring: SPH on its charge (recording), size $size m, damage $damage"
  # A completed recording is reused (an interrupted run also writes a summary: not that one).
  grep -q '"status": "completed"' "$dir/charge/summary.json" 2>/dev/null ||
    build/bin/ringfrag-sph "cases/ring_${ring}.prm" --dx "$size" --threads "$threads" --no-plot \
      "${options[@]}" -o "$dir/charge" | tail -1
  recorded=$PWD/$dir/charge
  load=("${options[@]}" --set "bore/loading=recorded load" --set "bore/load file=$recorded/ring_load.csv")
  table=("${options[@]}" --set bore/loading=table --set "bore/table file=$recorded/bore_pressure.csv"
    --set "bore/end loading=table" --set "bore/end table lower=$recorded/end_pressure_lower.csv"
    --set "bore/end table upper=$recorded/end_pressure_upper.csv")
  echo "== ring $ring: the ring alone on the recorded ring load: SPH, FE (h = $fe_sizes, $integration)"
  build/bin/ringfrag-sph "cases/ring_${ring}_pressure.prm" --dx "$size" --threads "$threads" --no-plot \
    "${load[@]}" -o "$dir/sph" | tail -1
  runs=("$dir/charge" "$dir/sph") labels=(--label "SPH, charge" --label "SPH, replay")
  for h in $fe_sizes; do
    mpirun --oversubscribe -np "$ranks" build/bin/ringfrag-fem "cases/ring_${ring}_pressure.prm" \
      --h "$h" "${load[@]}" --set "fem/integration=$integration" -o "$dir/fem_h$h" |
      tail -2 | head -1
    runs+=("$dir/fem_h$h") labels+=(--label "FE h=$h, replay")
  done
  if [ "${RINGFRAG_SKIP_TABLE:-0}" != 1 ]; then
    echo "== ring $ring: FE on the bore and end tables (the variant), h = $size"
    mpirun --oversubscribe -np "$ranks" build/bin/ringfrag-fem "cases/ring_${ring}_pressure.prm" \
      --h "$size" "${table[@]}" -o "$dir/fem_table" | tail -2 | head -1
    runs+=("$dir/fem_table") labels+=(--label "FE, bore and end tables")
  fi
  /usr/bin/python3 compare/ringfrag-compare "${runs[@]}" "${labels[@]}" -o "$dir/compare" |
    grep -v '^$'
  /usr/bin/python3 compare/tracer_compare.py "${runs[@]}" "${labels[@]}" -o "$dir/compare"
done
