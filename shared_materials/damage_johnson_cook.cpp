// "JCf": the Johnson-Cook 1985 fracture strain (REFERENCE.md errata 1),
//   eps_f = [D1 + D2 exp(D3 eta)] [1 + D4 ln(rate*)] [1 + D5 T*],  dD = d eps_p / eps_f,
// D_c = 1; softening C_D = 1 - (D/D_c)^(1/c) (Eq. 25).
#include <algorithm>
#include <cmath>

#include "shared_materials/damage.hpp"

namespace ringfrag {
namespace {

constexpr const char* kName = "JCf";
constexpr const char* kJC1985 = "Johnson & Cook 1985 (4340), REFERENCE.md section 2";

constexpr ParameterSpec kD1 = {"D1", 0.05, -10, 10, "-", kJC1985};
constexpr ParameterSpec kD2 = {"D2", 3.44, -100, 100, "-", kJC1985};
constexpr ParameterSpec kD3 = {"D3", -2.12, -100, 100, "-", kJC1985};
constexpr ParameterSpec kD4 = {"D4", 0.002, -10, 10, "-", kJC1985};
constexpr ParameterSpec kD5 = {"D5", 0.61, -10, 10, "-", kJC1985};
constexpr ParameterSpec kReferenceRate = {
    "reference strain rate", 1.0, 1e-30, 1e30, "1/s", kJC1985};
constexpr ParameterSpec kRoomTemperature = {"room temperature", 293, 0, 5000, "K", kJC1985};
constexpr ParameterSpec kMeltingTemperature = {"melting temperature", 1793, 1, 5000, "K", kJC1985};

/// Johnson-Cook fracture strain (Johnson & Cook 1985; REFERENCE.md errata 1).
class JohnsonCookDamage : public DamageModel {
 public:
  static std::vector<ParameterSpec> specs() {
    return {kD1,
            kD2,
            kD3,
            kD4,
            kD5,
            kReferenceRate,
            kRoomTemperature,
            kMeltingTemperature,
            kCouplingExponent};
  }

  explicit JohnsonCookDamage(const DamageSetting& setting) : DamageModel(setting.switches) {
    const Scope& s = setting.constants;
    d1_ = s.get(kD1);
    d2_ = s.get(kD2);
    d3_ = s.get(kD3);
    d4_ = s.get(kD4);
    d5_ = s.get(kD5);
    reference_rate_ = s.get(kReferenceRate);
    room_temperature_ = s.get(kRoomTemperature);
    melting_temperature_ = s.get(kMeltingTemperature);
    coupling_ = s.get(kCouplingExponent);
  }

  /// eps_f(eta, rate, T) of Johnson & Cook 1985; rate* below 1 counts as 1 (as in the hardening).
  double fracture_strain(double eta, double rate, double temperature) const {
    const double rate_star = std::max(rate / reference_rate_, 1.0);
    const double t_star = std::clamp(
        (temperature - room_temperature_) / (melting_temperature_ - room_temperature_), 0.0, 1.0);
    const double eps_f = (d1_ + d2_ * std::exp(d3_ * eta)) * (1.0 + d4_ * std::log(rate_star)) *
                         (1.0 + d5_ * t_star);
    return std::max(eps_f, 1e-6);
  }

  double critical_damage() const override { return 1.0; }
  double softening_factor(double d) const override { return coupling_factor(d, 1.0, coupling_); }
  std::string name() const override { return kName; }

 protected:
  double evolve(double d, const DamageInput& in, MaterialState&) const override {
    return d + in.plastic_strain_increment /
                   fracture_strain(in.triaxiality, in.plastic_strain_rate, in.temperature);
  }

 private:
  double d1_, d2_, d3_, d4_, d5_;  ///< Johnson & Cook 1985 fracture constants
  double reference_rate_, room_temperature_, melting_temperature_;
  double coupling_;  ///< c of Eq. 25
};

const Registration<DamageFactory> kRegistration(damage_registry(), kName,
                                                JohnsonCookDamage::specs(),
                                                Construct<JohnsonCookDamage>());

}  // namespace
}  // namespace ringfrag
