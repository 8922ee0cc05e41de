// Checkpoint and restart of an SPH run (docs/checkpoint.md).
//
// A checkpoint holds everything the rest of the run depends on, so that a restart continues
// bitwise like the uninterrupted run (same thread count): every particle field including the
// ghosts and their maps, the material history, time, step count, energy bookkeeping, the
// viscosity's max mu per particle, the pending cell sort, the neighbour candidate lists with
// their reference positions and cell order (the neighbour sums are order-dependent in
// round-off), and the driver's state with its outputs' (the snapshot series written so far,
// the text of the CSV files, the energy bookkeeping).
// The selected neighbour lists are not stored: every step selects them afresh from the
// candidates before using them.
//
// A distributed run (several MPI ranks) stores one section per rank: that rank's particles
// (its real ones, the other ranks' copies it holds and its boundary ghosts), its search state,
// its load-balance weights, its remote-ghost lists and the RCB cuts (Zoltan's serialisation),
// and the driver's state. Every rank writes its own section into the one file (MPI-IO,
// sph/parallel/checkpoint_io.hpp) and on a restart reads only the header and its own section.
// Both are collective: every rank calls them at the same step, and an error on one rank (a
// damaged section, a failed write) is raised on all.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

#include "run_support/checkpoint_archive.hpp"
#include "run_support/checkpoint_file.hpp"
#include "sph/parallel/ranks.hpp"
#include "sph/simulation.hpp"

namespace ringfrag::sph {

/// The driver's part of a checkpoint: its own state and its outputs' (sph/output.hpp), saved
/// or restored through the archive in one fixed order.
using DriverTransfer = std::function<void(Archive&)>;

/// Writes the checkpoint atomically (the one it replaces is kept, checkpoint_file.hpp), each
/// rank its own section. Returns the sections' sizes in rank order [bytes].
template <int dim>
std::vector<std::size_t> save_checkpoint(const std::filesystem::path& path,
                                         const CheckpointIdentity& identity,
                                         Simulation<dim>& simulation, const DriverTransfer& driver,
                                         const Ranks& ranks);

/// Replaces the state of a freshly built and initialised simulation and the driver's state by this
/// rank's section of the checkpoint; InputError (on every rank) if it is of another case, version
/// or rank count, or damaged.
template <int dim>
void load_checkpoint(const std::filesystem::path& path, const CheckpointIdentity& identity,
                     Simulation<dim>& simulation, const DriverTransfer& driver, const Ranks& ranks);

}  // namespace ringfrag::sph
