// See mass_splitting.hpp.
#include "sph/mass_splitting.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "fvm/initial_conditions.hpp"
#include "scene/param_spec.hpp"

namespace blast::sph {
namespace {

/// More sub-particles per axis than this (65,536 per square) is refused, not allocated: a
/// density ratio of 2.6e5 x split_mass_ratio, far past any scene that makes sense.
constexpr int k_max_factor = 256;

}  // namespace

int MassSplitting::factor(double mass) const {
  if (!(max_ratio > 0.0) || !(reference_mass > 0.0) || !(mass > max_ratio * reference_mass)) {
    return 1;
  }
  // The relative margin keeps a square of exactly max_ratio n^2 m_ref at n per axis.
  const double n = std::ceil(std::sqrt(mass / (max_ratio * reference_mass)) - 1e-12);
  if (!(n <= k_max_factor)) {
    throw std::invalid_argument(
        "[sph] split_mass_ratio = " + format_real(max_ratio) + ": a lattice square of " +
        format_real(mass / reference_mass) + " times the lightest gas's mass would be split " +
        "into more than " + std::to_string(k_max_factor) + " x " + std::to_string(k_max_factor) +
        " particles; raise split_mass_ratio or set it to 0");
  }
  return static_cast<int>(n);
}

MassSplitting mass_splitting(const Scene& scene, double spacing) {
  const double density = smallest_initial_state(scene).density;
  return {density * spacing * spacing, scene.sph.split_mass_ratio};
}

int append_lattice_square(ParticleArrays& p, const LatticeSquare& square, const IdealGas& gas,
                          const MassSplitting& splitting, std::int64_t& next_id) {
  const Primitive& q = square.gas;
  const double square_mass = q.density * square.spacing * square.spacing;
  const int n = splitting.factor(square_mass);
  const double sub_spacing = square.spacing / n;
  const double mass = square_mass / (static_cast<double>(n) * n);
  const double energy = gas.specific_internal_energy(q.density, q.pressure);
  const double sound_speed = gas.sound_speed(q.density, q.pressure);
  const double x0 = square.x - 0.5 * square.spacing, y0 = square.y - 0.5 * square.spacing;
  std::size_t k = p.size();
  p.resize(k + static_cast<std::size_t>(n) * n);
  for (int b = 0; b < n; ++b) {
    for (int a = 0; a < n; ++a, ++k) {
      // n = 1: the square's centre itself, not x0 + dx / 2 rounded differently.
      p.id[k] = next_id++;
      p.x[k] = n == 1 ? square.x : x0 + (a + 0.5) * sub_spacing;
      p.y[k] = n == 1 ? square.y : y0 + (b + 0.5) * sub_spacing;
      p.vx[k] = q.velocity_x;
      p.vy[k] = q.velocity_y;
      p.mass[k] = mass;
      p.density[k] = q.density;
      p.pressure[k] = q.pressure;
      p.energy[k] = energy;
      p.sound_speed[k] = sound_speed;
      p.h[k] = square.kernel_factor * sub_spacing;
      p.region[k] = square.region;
    }
  }
  return n * n;
}

}  // namespace blast::sph
