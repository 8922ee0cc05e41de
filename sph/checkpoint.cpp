#include "sph/checkpoint.hpp"

#include <cstdint>
#include <exception>
#include <functional>

#include "run_support/checkpoint_archive.hpp"
#include "run_support/material_state_archive.hpp"
#include "sph/output/snapshot_writer.hpp"
#include "sph/parallel/checkpoint_io.hpp"
#include "sph/parallel/domain_decomposition.hpp"
#include "sph/parallel/rcb_partition.hpp"

namespace ringfrag::sph {

// The field lists: a new member of these classes must be added here (or said here to be
// scratch recomputed before use), and kCheckpointFormat raised. The static_assert on the size
// of Particles is a tripwire for a new particle field.

template <int dim>
void transfer(Archive& a, Particles<dim>& p) {
  // (31 arrays, n_real and the flags ghosts_carry_bonds and ghosts_carry_velocity_gradient,
  // which the Simulation sets from its materials)
  static_assert(
      sizeof(Particles<dim>) == 31 * sizeof(std::vector<double>) + 2 * sizeof(std::size_t),
      "Particles changed: update transfer(Archive&, Particles&) in sph/checkpoint.cpp");
  a.io(p.position);
  a.io(p.velocity);
  a.io(p.acceleration);
  a.io(p.mass);
  a.io(p.density);
  a.io(p.density_rate);
  a.io(p.specific_energy);
  a.io(p.energy_rate);
  a.io(p.smoothing_length);
  a.io(p.pressure);
  a.io(p.sound_speed);
  a.io(p.stress);
  a.io(p.artificial_stress);
  a.io(p.velocity_gradient);
  a.io(p.history);
  a.io(p.material);
  a.io(p.role);
  a.io(p.id);
  a.io(p.active);
  a.io(p.fixed);
  a.io(p.ghost_source);
  a.io(p.surface_area);
  a.io(p.surface_normal);
  a.io(p.initial_position);
  a.io(p.reference_volume);
  a.io(p.reference_smoothing_length);
  a.io(p.bond_reach);
  a.io(p.bonded);
  a.io(p.deformation_gradient);
  a.io(p.bond_stress);
  a.io(p.kernel_correction);
  std::uint64_t n_real = p.n_real;
  a.io(n_real);
  p.n_real = n_real;
  if (a.is_loading() && !p.consistent()) {
    throw InputError("checkpoint: inconsistent particle arrays");
  }
}

template <int dim>
void NeighbourSearch<dim>::transfer(Archive& a) {
  // Stored: what the next step's needs_rebuild, select and cell_order read. The rest is the
  // scratch of a build (cells, sorted coordinates, buffers) or rewritten by select before use
  // (the selected lists; sized here).
  a.io(skin_);
  a.io(offset_);
  // The candidate lists chunk by chunk (no second copy of them for the moment of the write).
  if (a.is_loading()) {
    if (offset_.empty()) throw InputError("checkpoint: inconsistent neighbour candidate lists");
    chunk_candidates_.assign((offset_.size() - 1 + kChunk - 1) / kChunk, {});
  }
  for (std::vector<std::uint32_t>& chunk : chunk_candidates_) a.io(chunk);
  a.io(built_position_);
  a.io(built_smoothing_);
  a.io(sorted_);
  a.io(selection_smoothing_);  // the last selection's h, which a restart repeats
  a.io(kernel_smoothing_);
  if (a.is_loading()) {
    const std::size_t n = offset_.size() - 1;
    for (std::size_t chunk = 0; chunk < chunk_candidates_.size(); ++chunk) {
      const std::size_t entries =
          offset_[std::min(n, (chunk + 1) * kChunk)] - offset_[chunk * kChunk];
      if (chunk_candidates_[chunk].size() != entries) {
        throw InputError("checkpoint: inconsistent neighbour candidate lists");
      }
    }
    neighbours_.assign(offset_.back(), 0);
    end_.assign(offset_.begin(), offset_.end() - 1);
  }
}

template <int dim>
void DomainDecomposition<dim>::transfer(Archive& a) {
  // Not stored: the send and receive buffers (scratch of each exchange).
  partition_->transfer(a);
  a.io(ghost_sends_);
  a.io(ghost_first_);
  a.io(ghost_count_);
  std::uint64_t remote = remote_count_;
  a.io(remote);
  remote_count_ = remote;
  a.io(fresh_);
  a.io(profile_);
  const std::size_t size = static_cast<std::size_t>(ranks_.size());
  if (a.is_loading() &&
      (ghost_sends_.size() != size || ghost_first_.size() != size || ghost_count_.size() != size)) {
    throw InputError("checkpoint: remote-ghost lists of another rank count");
  }
}

template <int dim>
void Simulation<dim>::transfer(Archive& a) {
  // Not stored, recomputed before use every step: stress_power_, volume_, work_velocity_. Not
  // stored, recomputed on loading as the last step left them (the next step's pair work reads
  // them): pair_gradient_, the bonds, stress_over_rho2_, pressure_over_rho2_,
  // has_artificial_stress_, the per-particle viscosity coefficients. Fixed by the case:
  // materials_, numerics_, boundaries_, settings_, kernel_. uniform_fluid_ follows from the
  // candidates (set at their build; recomputed on loading). torn_ is rebuilt every step;
  // hourglass_acceleration_ is stored (the next step's first half kick reads it).
  a.io(p_);
  search_.transfer(a);
  a.io(max_mu_);
  a.io(ghost_reflection_);
  a.io(ghost_offset_);
  a.io(sort_pending_);
  a.io(time_);
  a.io(steps_);
  a.io(removed_energy_);
  a.io(external_work_);
  a.io(hourglass_work_);
  a.io(hourglass_acceleration_);
  // The compatible energy equation's next pair work (add_pair_work): the last dt, the velocities
  // the last forces' viscosity read (real particles), and how the last bonds were built.
  a.io(previous_dt_);
  a.io(viscosity_velocity_);
  a.io(bonds_after_update_);
  a.io(profile_);
  a.io(failures_);
  if (decomposition_) {  // distributed runs only: a serial checkpoint is as before
    a.io(cost_);
    decomposition_->transfer(a);
  }
  if (a.is_loading() &&
      (max_mu_.size() != p_.n_real || ghost_offset_.size() != p_.size() - p_.n_real ||
       ghost_reflection_.size() != ghost_offset_.size() ||
       (decomposition_ && (cost_.size() != p_.n_real || first_boundary_ghost() > p_.size())))) {
    throw InputError("checkpoint: inconsistent simulation state");
  }
  if (a.is_loading()) {
    flag_uniform_fluids();
    // The last force evaluation's pairs and inputs, which the next step's pair work reads
    // (add_pair_work): recomputed from the stored state, as they were.
    select_neighbours(true);
    if (bonds_after_update_) {
      build_bonds();
    } else {  // with the h of the selection, as the step built them
      std::vector<double> h = search_.selection_kernel_smoothing();
      std::swap(p_.smoothing_length, h);
      build_bonds();
      std::swap(p_.smoothing_length, h);
    }
    prepare_force_inputs();
  }
}

void SnapshotWriter::transfer(Archive& a) {
  std::uint64_t n = entries_.size();
  a.io(n);
  if (a.is_loading()) entries_.resize(n);
  for (Entry& e : entries_) {
    a.io(e.file);
    a.io(e.time);
    a.io(e.n);
    a.io(e.fields);
    a.io(e.int_fields);
  }
}

namespace {

template <int dim>
void transfer_run(Archive& a, Simulation<dim>& simulation, const DriverTransfer& driver) {
  std::int32_t dimension = dim;
  a.io(dimension);
  if (dimension != dim) {
    throw InputError("checkpoint: of a " + std::to_string(dimension) + "D scene, not " +
                     std::to_string(dim) + "D");
  }
  simulation.transfer(a);
  driver(a);
}

}  // namespace

template <int dim>
std::vector<std::size_t> save_checkpoint(const std::filesystem::path& path,
                                         const CheckpointIdentity& identity,
                                         Simulation<dim>& simulation, const DriverTransfer& driver,
                                         const Ranks& ranks) {
  Archive a = Archive::saving();
  transfer_run(a, simulation, driver);
  if (!ranks.distributed()) {
    write_checkpoint(path, identity, {a.bytes()});
    return {a.bytes().size()};
  }
  // Every rank writes its own section into the one file (docs/checkpoint.md, "Write path").
  const std::vector<std::uint64_t> sizes =
      write_checkpoint_in_parallel(path, identity, a.bytes(), ranks);
  return std::vector<std::size_t>(sizes.begin(), sizes.end());
}

template <int dim>
void load_checkpoint(const std::filesystem::path& path, const CheckpointIdentity& identity,
                     Simulation<dim>& simulation, const DriverTransfer& driver,
                     const Ranks& ranks) {
  on_every_rank(ranks, [&]() {
    Archive a =
        Archive::loading(read_checkpoint(path, identity, static_cast<unsigned>(ranks.rank())));
    transfer_run(a, simulation, driver);
    a.expect_end("checkpoint '" + path.string() + "'");
  });
}

#define RINGFRAG_CHECKPOINT(dim)                                                              \
  template std::vector<std::size_t> save_checkpoint<dim>(                                     \
      const std::filesystem::path&, const CheckpointIdentity&, Simulation<dim>&,              \
      const DriverTransfer&, const Ranks&);                                                   \
  template void load_checkpoint<dim>(const std::filesystem::path&, const CheckpointIdentity&, \
                                     Simulation<dim>&, const DriverTransfer&, const Ranks&);
RINGFRAG_CHECKPOINT(1)
RINGFRAG_CHECKPOINT(2)
RINGFRAG_CHECKPOINT(3)
#undef RINGFRAG_CHECKPOINT

}  // namespace ringfrag::sph
