#!/usr/bin/env bash
# FE speed: element-steps per second of the pressure-driven 1:1 ring at two element sizes
# (1.5 mm: 3600 elements; 0.75 mm: 33,800) on 1 and 2 MPI ranks, over the first END seconds
# (default 8 us: the front has crossed the ring, all elements loaded, none eroded yet), for each
# element rule given (fem/integration: "full", the 8-point default, and "one point"; default
# both). Writes docs/benchmarks_fem.csv and prints it; its columns:
#   integration, element_size_m, ranks, n_elements, n_steps, wall_time_s (summary.json),
#   element_steps_per_s (summary.json: elements x steps / wall time, the setup included),
#   point_updates_per_s (that times the points per element, 8 or 1),
#   setup_wall_time_s, stepping_element_steps_per_s (summary.json: the time loop alone),
#   load_1min (the machine's 1-minute load average just before the run: other jobs).
# Usage: bash scripts/bench-fem.sh [END_S [INTEGRATION ...]]
set -euo pipefail
cd "$(dirname "$0")/.."
end="${1:-8e-6}"
shift || true
integrations=("$@")
[ ${#integrations[@]} -gt 0 ] || integrations=("full" "one point")
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
cmake --build build -j"$(nproc)" --target ringfrag-fem >/dev/null
out=docs/benchmarks_fem.csv
echo "integration,element_size_m,ranks,n_elements,n_steps,wall_time_s,element_steps_per_s,"\
"point_updates_per_s,setup_wall_time_s,stepping_element_steps_per_s,load_1min" > "$out"
for integration in "${integrations[@]}"; do
  for h in 1.5e-3 0.75e-3; do
    for ranks in 1 2; do
      dir=$(mktemp -d)
      load=$(cut -d' ' -f1 /proc/loadavg)
      mpirun --oversubscribe -np "$ranks" build/bin/ringfrag-fem cases/ring_1x1_pressure.prm \
        --h "$h" --end-time "$end" --set "fem/integration=$integration" -o "$dir" >/dev/null
      /usr/bin/python3 - "$dir/summary.json" "$h" "$integration" "$load" >> "$out" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
points = 1 if sys.argv[3] == "one point" else 8
print(f"{sys.argv[3]},{sys.argv[2]},{s['ranks']},{s['n_elements']},{s['n_steps']},"
      f"{s['wall_time_s']:.2f},{s['element_steps_per_s']:.0f},"
      f"{points * s['element_steps_per_s']:.0f},{s['setup_wall_time_s']:.2f},"
      f"{s['stepping_element_steps_per_s']:.0f},{sys.argv[4]}")
PY
      rm -rf "$dir"
    done
  done
done
column -s, -t "$out"
