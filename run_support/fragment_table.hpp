// The columns of fragments.csv and fragment_count.csv, which both solvers write: defined once
// here, so that compare/ (lattice_symmetry.py, crack_match.py) reads the SPH's and the FE's
// fragments by the same names.
#pragma once

#include <cstddef>
#include <ostream>

#include "shared_materials/tensor.hpp"

namespace ringfrag {

/// fragment_count.csv: one row per snapshot.
inline const char* fragment_count_header() {
  return "time_s,n_fragments,largest_fragment_kg,dust_mass_kg\n";
}

/// fragments.csv: one row per fragment, heaviest first; n_particles counts the SPH's particles
/// or the FE's elements.
inline const char* fragments_header() {
  return "fragment_id,mass_kg,n_particles,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps\n";
}

/// One fragments.csv row (with its line end), at the stream's precision.
inline void write_fragment_row(std::ostream& out, std::size_t index, double mass,
                               std::size_t members, const Vector3& centre,
                               const Vector3& velocity) {
  out << index << ',' << mass << ',' << members << ',' << centre[0] << ',' << centre[1] << ','
      << centre[2] << ',' << velocity[0] << ',' << velocity[1] << ',' << velocity[2] << '\n';
}

}  // namespace ringfrag
