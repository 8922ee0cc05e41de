// Latency of the per-step stop-signal agreement of the distributed solvers (docs/checkpoint.md):
// one MPI_Allreduce of one double (MPI_MAX) on every rank, as sph/run.cpp does each step.
//
//   mpicxx -O2 scripts/allreduce_latency.cpp -o /tmp/allreduce_latency
//   mpirun --allow-run-as-root -np 2 /tmp/allreduce_latency
#include <mpi.h>

#include <cstdio>

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  constexpr int kWarmUp = 1000, kCalls = 20000;
  double signal = 0;
  for (int i = 0; i < kWarmUp; ++i) {
    MPI_Allreduce(MPI_IN_PLACE, &signal, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  const double start = MPI_Wtime();
  for (int i = 0; i < kCalls; ++i) {
    MPI_Allreduce(MPI_IN_PLACE, &signal, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  }
  const double seconds = (MPI_Wtime() - start) / kCalls;
  if (rank == 0) {
    std::printf("MPI_Allreduce of one double: %.2f us per call (%d calls)\n", seconds * 1e6,
                kCalls);
  }
  MPI_Finalize();
}
