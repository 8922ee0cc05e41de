// "elastic": no yield, linear elasticity with the EOS for the pressure (verification scenes, e.g.
// the oscillating plate of Gray, Monaghan & Swift 2001).
#include <cmath>

#include "shared_materials/hardening.hpp"

namespace ringfrag {
namespace {

constexpr const char* kName = "elastic";

class Elastic : public HardeningLaw {
 public:
  double yield_stress(double, double, double) const override { return INFINITY; }
  std::string name() const override { return kName; }
  std::vector<double> constants() const override { return {}; }
};

const Registration<HardeningFactory> kRegistration(hardening_registry(), kName, {},
                                                   [](const std::vector<double>&) {
                                                     return std::make_unique<Elastic>();
                                                   });

}  // namespace
}  // namespace ringfrag
