// See lattice.hpp. The lattice squares are the cells of a grid laid over the domain plus the
// frozen layers, so fvm/initial_conditions fills them exactly as it fills FVM cells.
#include "sph/lattice.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "domain/symmetry.hpp"
#include "fvm/grid.hpp"
#include "fvm/initial_conditions.hpp"
#include "run/simulation.hpp"
#include "sph/kernels.hpp"
#include "sph/mass_splitting.hpp"

namespace blast::sph {
namespace {

int whole_spacings(double extent, double spacing, const char* axis) {
  const double count = extent / spacing;
  const long rounded = std::lround(count);
  if (rounded < 1 || std::abs(static_cast<double>(rounded) * spacing - extent) > 1e-9 * extent) {
    throw std::invalid_argument("SPH: particle_spacing = " + std::to_string(spacing) +
                                " does not divide the " + axis + " extent " +
                                std::to_string(extent) + " into whole lattice spacings");
  }
  return static_cast<int>(rounded);
}

double kernel_support(SphKernel kernel) {
  return kernel == SphKernel::gaussian ? GaussianKernel::support : CubicSplineKernel::support;
}

}  // namespace

double particle_spacing(const Scene& scene) {
  return scene.sph.particle_spacing.value_or(scene.domain.cell_size);
}

int frozen_layers(const Scene& scene) {
  return static_cast<int>(
      std::ceil(2.0 * kernel_support(scene.sph.kernel) * scene.sph.kernel_factor - 1e-9));
}

ParticleArrays make_lattice(const Scene& scene) {
  // The quadrant, reflecting on its inner sides, or the whole domain.
  return make_lattice(scene, simulated_domain(scene.domain));
}

ParticleArrays make_lattice(const Scene& scene, const Domain& d) {
  const double dx = particle_spacing(scene);
  const int nx = whole_spacings(d.x_max - d.x_min, dx, "x");
  const int ny = whole_spacings(d.y_max - d.y_min, dx, "y");
  const int layers = frozen_layers(scene);
  auto layers_at = [&](Side side) {
    return d.boundary[static_cast<int>(side)] == BoundaryKind::outflow ? layers : 0;
  };
  const int x_low = layers_at(Side::x_low), x_high = layers_at(Side::x_high);
  const int y_low = layers_at(Side::y_low), y_high = layers_at(Side::y_high);

  GridGeometry g;
  g.nx = nx + x_low + x_high;
  g.ny = ny + y_low + y_high;
  g.ghost_cells = 0;
  g.x_min = d.x_min - x_low * dx;
  g.y_min = d.y_min - y_low * dx;
  g.dx = g.dy = dx;
  ConservedFields cells;
  cells.resize(g.size());
  set_initial_conditions(scene, g, cells);

  const IdealGas gas{scene.gamma};
  const Domain& full = scene.domain;  // the default radial centre is the full domain's
  const std::array<double, 2> radial_center = scene.sph.radial_center.value_or(
      std::array<double, 2>{0.5 * (full.x_min + full.x_max), 0.5 * (full.y_min + full.y_max)});
  const MassSplitting splitting = mass_splitting(scene, dx);
  ParticleArrays p;
  p.reserve(g.size());
  std::int64_t next_id = 0;
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const bool inside = i >= x_low && i < x_low + nx && j >= y_low && j < y_low + ny;
      const std::size_t c = g.index(i, j);
      const LatticeSquare square{
          g.x_center(i),
          g.y_center(j),
          dx,
          gas.to_primitive(
              {cells.density[c], cells.momentum_x[c], cells.momentum_y[c], cells.energy[c]}),
          static_cast<std::int8_t>(inside ? ParticleRegion::active : ParticleRegion::boundary),
          scene.sph.kernel_factor};
      const std::size_t first = p.size();
      append_lattice_square(p, square, gas, splitting, next_id);
      if (scene.sph.radial_velocity == 0.0) continue;
      for (std::size_t n = first; n < p.size(); ++n) {
        const double rx = p.x[n] - radial_center[0], ry = p.y[n] - radial_center[1];
        const double r = std::hypot(rx, ry);
        if (r > 0.0) {
          p.vx[n] += scene.sph.radial_velocity * rx / r;
          p.vy[n] += scene.sph.radial_velocity * ry / r;
        }
      }
    }
  }
  return p;
}

}  // namespace blast::sph
