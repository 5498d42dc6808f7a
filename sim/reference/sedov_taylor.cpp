// See sedov_taylor.hpp.
#include "reference/sedov_taylor.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace blast {

double sedov_cylindrical_alpha(double gamma) {
  if (std::abs(gamma - 1.4) < 1e-12) return 0.984;
  throw std::invalid_argument("the cylindrical Sedov alpha is tabulated for gamma = 1.4 only, got " +
                              std::to_string(gamma));
}

double sedov_taylor_radius(double energy_per_length, double ambient_density, double time,
                           double gamma) {
  const double alpha = sedov_cylindrical_alpha(gamma);
  return std::pow(energy_per_length * time * time / (alpha * ambient_density), 0.25);
}

}  // namespace blast
