// Material-point stress updates per second for every registered hardening x damage combination
// (one thread; laws that never yield, such as "elastic", are left out). Each iteration is one call
// of the seam, Material::update, on a point in plastic flow at an equivalent strain rate of 1e4 1/s
// (the ring's expansion regime), with the deformation rotating slowly so the objective update does
// real work.
//
//   build/bin/ringfrag-material-update --benchmark_min_time=0.5
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "shared_materials/material.hpp"

namespace {

using namespace ringfrag;

void stress_updates(benchmark::State& bench, const std::string& hardening,
                    const std::string& damage, const std::string& method) {
  const Parameters p = Parameters::from_string(
      "subsection steel\nset eos = Mie-Gruneisen\nset hardening = " + hardening +
      "\nset damage = " + damage + "\nset return mapping = " + method +
      "\nset initial damage max = 0.1\nend\n");
  const auto material = make_material(Scope(p, "steel"));
  const double dt = 2e-9, rate = 1e4;
  DeformationStep step;
  step.rate_of_deformation = Vector3(rate, -0.5 * rate, -0.5 * rate).asDiagonal();
  step.spin(0, 1) = 1e3;
  step.spin(1, 0) = -1e3;
  step.dt = dt;
  step.density = 7790;
  step.specific_internal_energy = 2e4;
  MaterialState state = material->initial_state(17, Vector3::Zero());
  long updates = 0;
  for (auto _ : bench) {
    StressUpdate u = material->update(step, state);
    benchmark::DoNotOptimize(u);
    if (state.failed || state.plastic_strain > 0.5)
      state = material->initial_state(17, Vector3::Zero());
    ++updates;
  }
  bench.counters["updates_per_s"] =
      benchmark::Counter(static_cast<double>(updates), benchmark::Counter::kIsRate);
}

/// True if the law yields at all (not "elastic"): only those reach plastic flow.
bool yields(const std::string& hardening) {
  const Parameters none;
  return std::isfinite(make_hardening(hardening, Scope(none, "h"))->yield_stress(0, 1e4, 293));
}

/// Every registered hardening law that yields x every damage model x both return mappings.
void register_all() {
  for (const std::string& h : hardening_names()) {
    if (!yields(h)) continue;
    for (const std::string& d : damage_names()) {
      for (const char* m : {"Newton", "one-step"}) {
        std::string name = h + "/" + d + "/" + m;
        std::replace(name.begin(), name.end(), ' ', '_');
        benchmark::RegisterBenchmark(name.c_str(),
                                     [=](benchmark::State& s) { stress_updates(s, h, d, m); });
      }
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  register_all();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
