// What an FE run writes (run_support/output.hpp for the calls the outputs receive), into DIR:
//
//   history.csv   at every history time and the last step: the ring columns both solvers write
//                 (run_support/ring_history.hpp; failed_mass_fraction = eroded mass fraction),
//                 then external_work_j, damping_work_j, bore_pressure_pa, bore_force_n,
//                 ring_outer_radius_m, length_m, max_radius_m; summary: energy_error_rel,
//                 eroded_mass_fraction, final_length_m, max_diameter_m,
//                 final_mean_radial_velocity_mps
//   mesh/         mesh_NNNN.pvtu (+ .vtu per rank) at every snapshot time and mesh.pvd for
//                 ParaView, eroded elements left out; after a numerical failure the last state
//   fragment_count.csv  at every snapshot: time_s, n_fragments, largest_fragment_kg, dust_mass_kg
//   fragments.csv at the end: the fragments (fem/fragments.hpp), heaviest first, in the SPH's
//                 columns (n_particles: elements); summary: n_fragments, largest_fragment_kg,
//                 dust_mass_kg
//   points.csv    with `fem/write points = true`: every quadrature point at the end (position,
//                 hoop/radial/axial stress, plastic strain, damage)
//
// The energy error is |E + W_damping - E0 - W_ext| over the largest of E0, W_ext and the kinetic
// energy seen (the SPH solver's normalisation, with the external work added).
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "fem/model.hpp"
#include "run_support/output.hpp"
#include "run_support/ring_dimensions.hpp"

namespace ringfrag::fem {

/// The FE outputs need nothing worked out once per snapshot for all of them.
struct NoSnapshotData {};

using Output = ringfrag::Output<ExplicitModel, NoSnapshotData>;
using OutputList = std::vector<std::unique_ptr<Output>>;

/// history.csv, the mesh series and (if `write_points`) points.csv, in this order.
/// `tracer_ring`: also tracers.csv, the tracer points of that ring (run_support/tracers.hpp).
OutputList fem_outputs(const std::filesystem::path& directory, bool write_points, MPI_Comm comm,
                       const std::optional<RingDimensions>& tracer_ring = std::nullopt,
                       double tracer_filter_length = 0);

}  // namespace ringfrag::fem
