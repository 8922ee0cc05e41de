// Checkpoint and restart of an FE run (docs/checkpoint.md).
//
// One file for all ranks: each rank's state is one section, gathered on rank 0, which writes
// the file atomically (run_support/checkpoint_file.hpp). A rank's section holds, in its
// locally owned order, the nodal displacement, velocity, internal and external force (the
// next step's acceleration) and exposure; per element its cell number (checked), every
// quadrature point's MaterialState, stress and specific energy, its loaded faces, sound speed
// and eroded flag; the model's time, step count, time steps, energy accumulators and erosion
// counters; then the driver's state. A restart needs the same rank count (the partition, and
// with it the order of every sum, is the rank count's) and continues bitwise.
#pragma once

#include <mpi.h>

#include <filesystem>
#include <functional>

#include "fem/model.hpp"
#include "run_support/checkpoint_archive.hpp"
#include "run_support/checkpoint_file.hpp"

namespace ringfrag::fem {

/// The driver's own state (fem/run.cpp): its field list, saving or loading.
using DriverTransfer = std::function<void(Archive&)>;

/// Collective: writes the model's and the driver's state of every rank to `path`.
void save_checkpoint(const std::filesystem::path& path, const CheckpointIdentity& identity,
                     ExplicitModel& model, const DriverTransfer& driver, MPI_Comm comm);

/// Collective: replaces the state of a freshly built model and the driver's by the
/// checkpoint's. Throws InputError on every rank if any rank refuses it.
void load_checkpoint(const std::filesystem::path& path, const CheckpointIdentity& identity,
                     ExplicitModel& model, const DriverTransfer& driver, MPI_Comm comm);

}  // namespace ringfrag::fem
