// Explosive loading of the ring's bore (issue 4), shared by the SPH "ring pressure" scene and the
// FE model so both solvers see the same pressure. Two sources behind one interface, BoreLoading,
// chosen in the case file by make_bore_pressure():
//
//     subsection bore
//       set loading = analytic       # analytic (default) | table | recorded load
//       set table file = bore_pressure.csv   # with "table": relative to the case file's folder
//       set load file = ring_load.csv        # with "recorded load" (ring_load_table.hpp)
//     end
//
// With "recorded load" the bore carries no pressure (make_bore_pressure gives 0): the recorded
// field acts on the ring's material instead (make_recorded_load, ring_load_table.hpp).
// (a) "analytic", BorePressure below. (b) "table", TabulatedBorePressure
// (bore_pressure_table.hpp): p(t, z) read from a CSV file, for example the bore_pressure.csv
// that the SPH "ring" scene (explosive modelled) records.
//
// (a) The detonation front runs along the axis at the detonation velocity D from the initiation
// point z0; a bore section at height z is loaded from t_light = |z - z0| / D on. Behind the
// front the products fill the bore at the explosive's initial density and then expand with the
// bore, each cross-section on its own (no axial flow), along the JWL isentrope through the CJ
// state (REFERENCE.md section 3):
//     p(t, z) = p_s(V),  V = A(z, t) / A0 = (r(z, t) / r0)^2,
// p_s(V) = A exp(-R1 V) + B exp(-R2 V) + C V^-(1 + omega) (jwl_isentrope_pressure).
// V = 1 right behind the front is the constant-volume explosion state (11.5 GPa for the LLNL
// Composition B set); the CJ spike (V_CJ < 1) and the axial venting of a short charge are not
// represented, and V is floored at 1 (a bore narrower than at t = 0 keeps the explosion state):
// this loading is for comparing solvers on identical input, not a detonation model.
#pragma once

#include <memory>

#include "shared_materials/eos_jwl.hpp"

namespace ringfrag {

/// What a solver asks of a bore loading: the pressure on the inner surface.
class BoreLoading {
 public:
  virtual ~BoreLoading() = default;
  /// Pressure [Pa, compression positive] on the bore at height z [m] and time t [s] where the
  /// bore's radius is now `current_radius` [m] (a source may ignore it).
  virtual double pressure(double time, double z, double current_radius) const = 0;
};

/// The bore loading named by `scope/loading` ("analytic" or "table"):
///   analytic  BorePressure::from_parameters(scope, default_radius, default_initiation_z);
///   table     TabulatedBorePressure::from_file(`scope/table file`): an absolute path, or one
///             relative to the folder of the case file (scope.parameters().origin(); the current
///             folder when the parameters did not come from a file). The analytic entries are
///             then not read (a solver reports them as unused);
///   recorded load  0 on the bore (the scenes apply make_recorded_load's field instead).
/// Throws InputError for an unknown name, a missing `table file` or a malformed table.
std::unique_ptr<BoreLoading> make_bore_pressure(const Scope& scope, double default_radius,
                                                double default_initiation_z);

/// The products' load on the ring's two end faces, p(t, r) [Pa, compression positive, pushing
/// into the ring], or none. `scope/end loading` = none (default) | table; with table,
/// `scope/end table lower` and `scope/end table upper` name the tables (CSV 'time_s,r_m,
/// pressure_pa': the end_pressure_lower.csv and end_pressure_upper.csv an SPH 'ring' run
/// records, docs/sph.md), paths as for `table file`. Both null for none.
struct EndLoading {
  std::shared_ptr<const BoreLoading> lower, upper;  ///< pressure(t, r, r)
};
EndLoading make_end_pressure(const Scope& scope);

/// (a) The JWL isentrope behind the detonation front (see the top of this file).
class BorePressure : public BoreLoading {
 public:
  /// initial_radius [m] > 0, detonation_velocity [m/s] > 0, initiation_z [m].
  BorePressure(JwlParameters products, double initial_radius, double detonation_velocity,
               double initiation_z);
  /// Reads `scope/{initial radius, detonation velocity, initiation z}` and the JWL set from
  /// `scope/JWL` (default "Comp B study").
  static BorePressure from_parameters(const Scope& scope, double default_radius,
                                      double default_initiation_z);

  /// Pressure [Pa] on the bore at height z [m] and time t [s] where its radius is now r [m].
  double pressure(double time, double z, double current_radius) const override;
  double lighting_time(double z) const;

 private:
  JwlParameters products_;
  double initial_radius_, detonation_velocity_, initiation_z_;
};

}  // namespace ringfrag
