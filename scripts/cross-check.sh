#!/usr/bin/env bash
# The SPH / FE cross-check. First the check that matters (issue 12): the 1:1 and 2:1 rings on
# the loading their production run (the ring on its charge) applied, recorded and replayed in
# both solvers, damage off and with the case's damage (scripts/replay-check.sh, tables by
# compare/replay_summary.py; docs/fem_replay_check.md). Then the variant of issue 4: each ring
# under the analytic bore loading (a) (cases/ring_*_pressure.prm) run by both solvers at one
# resolution, compared by compare/ringfrag-compare (FE as the reference); then, for the 1:1 and
# 2:1 rings, the SPH run with the explosive modelled against FE loading (a) and Gurney. Writes
# out/cross_check/, out/replay_check/ and docs/fem_cross_check.md with its figures.
#   bash scripts/cross-check.sh [SIZE_M] [RINGS] [END_S]   defaults: 1.5e-3 "1x1 2x1 3x1 10x1" 30e-6
# SIZE_M is the SPH dx and the FE element size; END_S the end time of the loading-(a) runs
# (an END_S other than 30 us skips the explosive runs, which need 30 us). About 20 minutes at
# 1.5 mm on 2 cores.
# A run whose summary.json is newer than its solver binary and its case file is not repeated.
set -euo pipefail
cd "$(dirname "$0")/.."
size="${1:-1.5e-3}"
rings="${2:-1x1 2x1 3x1 10x1}"
end="${3:-30e-6}"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
cmake --build build -j"$(nproc)" --target ringfrag-sph ringfrag-fem >/dev/null
for damage in none case; do
  bash scripts/replay-check.sh "$size" "1x1 2x1" "$end" "$damage"
  /usr/bin/python3 compare/replay_summary.py "out/replay_check/h${size}_t${end}_${damage}"
done
out=out/cross_check/h${size}_t${end}  # one folder per size and end, so cached runs match
mkdir -p "$out"
# fresh DIR BINARY CASE: true when DIR/summary.json is newer than the binary and the case file.
fresh() { [ "$1/summary.json" -nt "$2" ] && [ "$1/summary.json" -nt "$3" ]; }
for ring in $rings; do
  case=cases/ring_${ring}_pressure.prm
  echo "== ring $ring: SPH and FE under loading (a), size $size m"
  fresh "$out/$ring/sph" build/bin/ringfrag-sph "$case" ||
    build/bin/ringfrag-sph "$case" --dx "$size" --end-time "$end" --threads 2 --no-plot \
      -o "$out/$ring/sph" | tail -1
  fresh "$out/$ring/fem" build/bin/ringfrag-fem "$case" ||
    mpirun --oversubscribe -np 2 build/bin/ringfrag-fem "$case" --h "$size" --end-time "$end" \
      -o "$out/$ring/fem" |
    tail -2 | head -1
  /usr/bin/python3 compare/ringfrag-compare "$out/$ring/fem" "$out/$ring/sph" --label FE --label SPH \
    -o "$out/$ring/compare" >/dev/null
done
for ring in 1x1 2x1; do
  [ "$end" = 30e-6 ] || break
  case " $rings " in *" $ring "*) ;; *) continue ;; esac
  echo "== ring $ring: SPH with the explosive modelled"
  fresh "$out/$ring/sph_explosive" build/bin/ringfrag-sph cases/ring_${ring}.prm ||
    build/bin/ringfrag-sph cases/ring_${ring}.prm --dx "$size" --threads 2 --end-time 30e-6 \
      --no-plot -o "$out/$ring/sph_explosive" | tail -1
  /usr/bin/python3 compare/ringfrag-compare "$out/$ring/fem" "$out/$ring/sph" "$out/$ring/sph_explosive" \
    --label "FE, loading (a)" --label "SPH, loading (a)" --label "SPH, explosive" \
    -o "$out/$ring/explosive" >/dev/null
done
report=docs/fem_cross_check.md figures=docs/figures
if [ "$size" != 1.5e-3 ] || [ "$end" != 30e-6 ]; then report="$out/report.md" figures="$out/figures"; fi
/usr/bin/python3 compare/cross_check_report.py "$out" "$size" "$figures" "$(dirname "$report")" \
  $rings > "$report"
echo "wrote $report"
