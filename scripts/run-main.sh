#!/usr/bin/env bash
# The main job: installs what is missing, builds, and runs the default ring case with its plots.
#
#   out/ring_1x1/sph/   the 1:1 ring at the default resolution (SPH, study baseline models):
#                       history.csv, fragments.csv, summary.json, snapshots/ (ParaView:
#                       snapshot.xdmf), ring.png (expansion history and fragment masses),
#                       crack_pattern.png (damage on the ring at the end, along the axis)
#   out/ring_1x1/compare/  the FE check of that run: the ring alone driven by the load the
#                       products applied in it (ring_load.csv), in SPH and FE, up to the first
#                       separation, against the run itself: expansion.png, hoop_stress.png,
#                       metrics.md, tracers.png, tracers.md (stress, plastic strain, temperature
#                       at the same material points); cracks.png, cracks.txt: the crack
#                       angles of the SPH run and of the FE ring on the same load to the end
# and the study's material calibration setting (Section 2.6, Figure 2) on one material point:
#   out/material/static_<law>_<damage>/     quasi-static tension (1e-3 1/s, 293 K, isothermal),
#                                           without damage and with LEf coupled at c = 0.3
#   out/material/dynamic_<law>/             500, 1500, 2500 1/s at 300, 573, 973, 1372 K (adiabatic)
#   out/material/static_curves.png          the static curves of all three laws in one figure
# Usage: bash scripts/run-main.sh [MATERIAL_OUTPUT_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-out/material}"
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" --target ringfrag-material ringfrag-sph ringfrag-fem

ring=out/ring_1x1/sph
build/bin/ringfrag-sph cases/ring_1x1.prm -o "$ring"
last=$(ls "$ring"/snapshots/snapshot_*.h5 | tail -n 1)
/usr/bin/python3 compare/plot_snapshot.py "$last" -o "$ring/crack_pattern.png"
/usr/bin/python3 compare/plot_snapshot.py "$last" --field fragment_id -o "$ring/fragments.png"

# The FE check of the SPH run on the loading that run applied (issue 12): the ring alone, driven
# in both solvers by the products' force the ring on its charge recorded (ring_load.csv, docs/sph.md
# "Recorded ring load"), with the case's damage, up to the first separation (the first
# fragment_count.csv row with 2 or more fragments; the end time if none). About 2 min.
separation=$(awk -F, 'NR > 1 && $2 >= 2 { print $1; exit }' "$ring/fragment_count.csv")
end_time=$(/usr/bin/python3 -c "import json; print(json.load(open('$ring/summary.json'))['end_time_s'])")
replay_end=${separation:-$end_time}
load=(--set "bore/loading=recorded load" --set "bore/load file=$PWD/$ring/ring_load.csv")
replay=(--end-time "$replay_end" "${load[@]}")
pressure=out/ring_1x1_pressure
build/bin/ringfrag-sph cases/ring_1x1_pressure.prm "${replay[@]}" -o "$pressure/sph_replay" --no-plot
OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun --oversubscribe -np "$(nproc)" \
  build/bin/ringfrag-fem cases/ring_1x1_pressure.prm "${replay[@]}" -o "$pressure/fem_replay"
labels=(--label "SPH, explosive" --label "SPH, replayed load" --label "FE, replayed load")
/usr/bin/python3 compare/ringfrag-compare "$ring" "$pressure/sph_replay" "$pressure/fem_replay" \
  "${labels[@]}" -o out/ring_1x1/compare
/usr/bin/python3 compare/tracer_compare.py "$ring" "$pressure/sph_replay" "$pressure/fem_replay" \
  "${labels[@]}" -o out/ring_1x1/compare
# Where the ring breaks, checked by the FE: the same replay to the SPH run's end time, the FE
# ring breaking by element erosion; the crack angles of both (the material's imperfection field
# is the same in both solvers, docs/imperfection.md). About 30 s.
OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun --oversubscribe -np "$(nproc)" \
  build/bin/ringfrag-fem cases/ring_1x1_pressure.prm "${load[@]}" --end-time "$end_time" \
  -o "$pressure/fem_fracture"
/usr/bin/python3 compare/crack_match.py "$ring" "$pressure/fem_fracture" --label "SPH, explosive" \
  --label "FE, replayed load" --figure out/ring_1x1/compare/cracks.png |
  tee out/ring_1x1/compare/cracks.txt

drive=build/bin/ringfrag-material
python=/usr/bin/python3

static_curves=()
for law in "JC fit" "CS fit" "RK"; do
  tag="${law// /_}"
  for damage in none LEf; do
    dir="$out/static_${tag}_${damage}"
    "$drive" --hardening "$law" --damage "$damage" --coupling 0.3 --rate 1e-3 --temperature 293 \
      --max-strain 2.0 --steps 4000 -o "$dir" --plot \
      --title "$law, damage $damage (c = 0.3), quasi-static tension at 293 K"
    static_curves+=("$dir"/curve_*.csv)
  done
  "$drive" --hardening "$law" --rate 500,1500,2500 --temperature 300,573,973,1372 \
    --max-strain 0.3 --steps 1500 -o "$out/dynamic_${tag}" --plot \
    --title "$law: uniaxial stress, adiabatic, 500-2500 1/s, 300-1372 K (study Fig. 2b-d setting)"
done
"$python" compare/plot_stress_strain.py --folder-labels -o "$out/static_curves.png" \
  --title "Quasi-static tension, 293 K: JC fit, CS fit, RK, without damage and with LEf (c = 0.3)" \
  "${static_curves[@]}"
echo "run-main: ring plots in $ring (ring.png, crack_pattern.png, fragments.png);" \
     "SPH/FE comparison in out/ring_1x1/compare (expansion.png, hoop_stress.png, metrics.md," \
     "cracks.png);" \
     "material plots in $out (static_curves.png, */stress_strain.png)"
