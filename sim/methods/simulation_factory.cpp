// See simulation_factory.hpp.
#include "methods/simulation_factory.hpp"

#include <stdexcept>

#include "hybrid/hybrid_simulation.hpp"
#include "run/fvm_simulation.hpp"
#include "sph/sph_simulation.hpp"

namespace blast {

std::unique_ptr<Simulation> make_simulation(const Scene& scene) {
  switch (scene.method) {
    case Method::fvm:
      return std::make_unique<FvmSimulation>(scene);
    case Method::sph:
      return std::make_unique<SphSimulation>(scene);
    case Method::hybrid:
      return std::make_unique<HybridSimulation>(scene);
  }
  throw std::logic_error("unknown method");
}

}  // namespace blast
