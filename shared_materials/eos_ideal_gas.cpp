// "ideal gas": the EOS of the verification scenes (Sod shock tube, Noh). Equation numbers (E4),
// (E5) continue those of eos_mie_gruneisen.cpp.
#include <algorithm>
#include <cmath>

#include "shared_materials/eos.hpp"

namespace ringfrag {
namespace {

constexpr const char* kName = "ideal gas";

const ParameterSpec kGasGamma = {
    "gamma", 1.4, 1.001, 10.0, "-", "diatomic gas (air), verification scenes (Sod shock tube)"};
const ParameterSpec kGasRho0 = {"reference density",
                                1.0,
                                1.0e-6,
                                1.0e6,
                                "kg/m^3",
                                "verification scenes (Sod: left state rho = 1)"};

/// p = (gamma - 1) rho e (E4),  c^2 = gamma p / rho (E5, from (E3)); c = 0 for p < 0.
class IdealGasEos : public EquationOfState {
 public:
  IdealGasEos(double gamma, double rho0) : gamma_(gamma), rho0_(rho0) {}

  EosState evaluate(double density, double specific_internal_energy) const override {
    const double pressure = (gamma_ - 1.0) * density * specific_internal_energy;  // (E4)
    return {pressure, std::sqrt(std::max(gamma_ * pressure / density, 0.0))};     // (E5)
  }
  double reference_density() const override { return rho0_; }
  std::string name() const override { return kName; }

 private:
  double gamma_, rho0_;
};

std::unique_ptr<EquationOfState> make_ideal_gas(const Scope& s) {
  return std::make_unique<IdealGasEos>(s.get(kGasGamma), s.get(kGasRho0));
}

const Registration<EosFactory> kRegistration(eos_registry(), kName, {kGasGamma, kGasRho0},
                                             make_ideal_gas);

}  // namespace
}  // namespace ringfrag
