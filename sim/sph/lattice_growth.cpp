// See lattice_growth.hpp.
#include "sph/lattice_growth.hpp"

#include <algorithm>

#include "run/simulation.hpp"
#include "sph/lattice.hpp"

namespace blast::sph {
namespace {

/// The box with its frozen rows: widened by `layers` spacings on its outflow sides.
Domain with_frozen_rows(const Domain& box, double width) {
  Domain d = box;
  auto outflow = [&](Side s) { return box.boundary[static_cast<int>(s)] == BoundaryKind::outflow; };
  if (outflow(Side::x_low)) d.x_min -= width;
  if (outflow(Side::x_high)) d.x_max += width;
  if (outflow(Side::y_low)) d.y_min -= width;
  if (outflow(Side::y_high)) d.y_max += width;
  return d;
}

bool inside(const Domain& d, double x, double y) {
  return x > d.x_min && x < d.x_max && y > d.y_min && y < d.y_max;
}

}  // namespace

void grow_lattice(ParticleArrays& p, const Scene& scene, const Domain& old_box,
                  const Domain& new_box) {
  std::int64_t next_id = 0;
  for (const std::int64_t id : p.id) next_id = std::max(next_id, id + 1);
  const auto frozen = static_cast<std::int8_t>(ParticleRegion::boundary);
  const auto active = static_cast<std::int8_t>(ParticleRegion::active);
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (p.region[k] == frozen && inside(new_box, p.x[k], p.y[k])) p.region[k] = active;
  }
  const double width = frozen_layers(scene) * particle_spacing(scene);
  const Domain old_reach = with_frozen_rows(old_box, width);
  const ParticleArrays fresh = make_lattice(scene, new_box);
  for (std::size_t k = 0; k < fresh.size(); ++k) {
    // Sites are square centres: never on an edge of the old box or its rows.
    if (inside(old_reach, fresh.x[k], fresh.y[k])) continue;
    const std::size_t n = p.size();
    p.resize(n + 1);
    p.id[n] = next_id++;
    p.x[n] = fresh.x[k];
    p.y[n] = fresh.y[k];
    p.vx[n] = fresh.vx[k];
    p.vy[n] = fresh.vy[k];
    p.mass[n] = fresh.mass[k];
    p.energy[n] = fresh.energy[k];
    p.region[n] = fresh.region[k];
    p.h[n] = fresh.h[k];
    p.density[n] = fresh.density[k];
    p.pressure[n] = fresh.pressure[k];
    p.sound_speed[n] = fresh.sound_speed[k];
  }
}

bool particle_disturbance_near_edge(const ParticleArrays& p, std::size_t real, const Domain& box,
                                    double margin, double speed,
                                    const std::array<bool, 4>& sides) {
  const auto frozen = static_cast<std::int8_t>(ParticleRegion::boundary);
  const double speed2 = speed * speed;
  for (std::size_t k = 0; k < real; ++k) {
    if (p.region[k] == frozen) continue;
    const bool near = (sides[0] && p.x[k] < box.x_min + margin) ||
                      (sides[1] && p.x[k] > box.x_max - margin) ||
                      (sides[2] && p.y[k] < box.y_min + margin) ||
                      (sides[3] && p.y[k] > box.y_max - margin);
    if (near && p.vx[k] * p.vx[k] + p.vy[k] * p.vy[k] > speed2) return true;
  }
  return false;
}

}  // namespace blast::sph
