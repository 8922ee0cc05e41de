#!/bin/bash
# A distributed SPH ring run under Slurm (docs/sph.md, "Distributed runs"): 4 nodes x 8 ranks
# x 4 OpenMP threads, the 10:1 ring at the study's dx. Submit from the repository's top
# directory: `sbatch scripts/slurm/ring.sbatch`. Requeued runs restart from their checkpoint
# (docs/checkpoint.md); keep the rank count when requeued.
#
# Environment (all optional): RINGFRAG_CASE (default cases/ring_10x1.prm), RINGFRAG_OUT (output
# directory), RINGFRAG_ARGS (more ringfrag-sph options as shell words, e.g. `--dx 1e-3 --set
# "end time=60e-6"`; default the study's --dx 0.879e-3),
# RINGFRAG_EXE (default build/bin/ringfrag-sph), RINGFRAG_LAUNCH (default `srun
# --cpu-bind=cores`; the test suite runs this script with `mpirun -np 4` instead,
# tests/sph_parallel/check_ranks.py slurm).
#SBATCH --job-name=ring10x1
#SBATCH --nodes=4
#SBATCH --ntasks-per-node=8          # MPI ranks per node
#SBATCH --cpus-per-task=4            # OpenMP threads per rank
#SBATCH --time=04:00:00
#SBATCH --signal=TERM@120            # time to write a checkpoint before the limit
#SBATCH --requeue
set -euo pipefail
threads=${SLURM_CPUS_PER_TASK:-1}
export OMP_NUM_THREADS=$threads OMP_PROC_BIND=close OMP_PLACES=cores OMP_WAIT_POLICY=active
case_file=${RINGFRAG_CASE:-cases/ring_10x1.prm}
out=${RINGFRAG_OUT:-out/ring_10x1_paper}
read -r -a launch <<< "${RINGFRAG_LAUNCH:-srun --cpu-bind=cores}"
eval "extra=(${RINGFRAG_ARGS:---dx 0.879e-3})"  # shell words: quote an entry with spaces
restart=()
if [ -f "$out/checkpoint.bin" ]; then restart=(--restart "$out/checkpoint.bin"); fi
exec "${launch[@]}" "${RINGFRAG_EXE:-build/bin/ringfrag-sph}" "$case_file" "${extra[@]}" \
  --threads "$threads" -o "$out" --no-plot "${restart[@]}"
