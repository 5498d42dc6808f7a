// See outflow_buffer.hpp.
#include "sph/outflow_buffer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "run/simulation.hpp"

namespace blast::sph {
namespace {

constexpr auto kFrozen = static_cast<std::int8_t>(ParticleRegion::boundary);
/// A bin's buffer takes the gas's state only where the gas leaves faster than this fraction of
/// the sound speed: resting gas leaves the frozen rows as laid (the summation density of a
/// resting lattice is not exactly its density: refreshing it would stir the ambient gas). A
/// shock arriving at the side meets still rows holding the gas ahead of it, which is what lies
/// beyond the side, until the gas at the side moves. (With the zero-gradient pairs of
/// gsph_forces.cpp, Sod's outlet test gives the same for any threshold from Mach 0.02 to 0.1,
/// 1.7 % off below 0.01; refreshing also where the pressure next to the rows differs from
/// theirs by 0.1 %, the rows followed the shock's precursor: 1.8 / 2.4 / 2.7 % instead of
/// 0.37 / 0.47 / 0.76 %.)
constexpr double kOutflowMach = 0.05;
/// Depth of the strip sampled inside a side, in smoothing lengths of the sampled particles.
/// Sod's post-shock state at the outlet, before the zero-gradient pairs (gsph_forces.cpp),
/// came out 6.1 / 8.5 / 8.4 % off (density, pressure, velocity) with 2 h, 3.8 / 5.3 / 5.0 % with
/// 1 h, 3.6 / 5.1 / 4.8 % with 0.75 h or 0.5 h; with them, 0.37 / 0.47 / 0.76 % with 1 h. (A
/// variant refreshed every step was as sensitive to the depth: 3.0 / 4.1 / 4.2 % with 0.5 h,
/// 1.4 / 1.9 / 2.2 % with 1 h, 4.5 / 6.3 / 6.1 % with 2 h.)
constexpr double kStripDepth = 1.0;
/// Width of the bins along a side, in smoothing lengths of the buffer.
constexpr double kBinWidth = 2.0;

/// One side of the box: its axis, outward direction and wall coordinate.
struct SideFrame {
  int axis;        ///< 0: an x side, 1: a y side
  double outward;  ///< +1 on a high side, -1 on a low one
  double wall;
  /// Distance beyond the wall: positive outside the box.
  [[nodiscard]] double beyond(double x, double y) const {
    return outward * ((axis == 0 ? x : y) - wall);
  }
  [[nodiscard]] double along(double x, double y) const { return axis == 0 ? y : x; }
  [[nodiscard]] double outward_velocity(double vx, double vy) const {
    return outward * (axis == 0 ? vx : vy);
  }
};

SideFrame side_frame(const Box& box, int side) {
  const double walls[4] = {box.x_min, box.x_max, box.y_min, box.y_max};
  return {side / 2, side % 2 == 0 ? -1.0 : 1.0, walls[side]};
}

bool is_outflow(const Box& box, int side) {
  return box.kind[static_cast<std::size_t>(side)] == BoundaryKind::outflow;
}

/// Refreshes the buffer beyond one outflow side; returns how many particles took a new state.
std::size_t refresh_side(ParticleArrays& p, std::size_t real, const Box& box, int side,
                         const IdealGas& gas) {
  const SideFrame f = side_frame(box, side);
  std::vector<std::size_t> buffer;
  double width = 0.0;  // of the bins
  double along_min = f.axis == 0 ? box.y_min : box.x_min;
  double along_max = f.axis == 0 ? box.y_max : box.x_max;
  for (std::size_t i = 0; i < real; ++i) {
    if (p.region[i] != kFrozen || !(f.beyond(p.x[i], p.y[i]) > 0.0)) continue;
    buffer.push_back(i);
    width = std::max(width, kBinWidth * p.h[i]);
    along_min = std::min(along_min, f.along(p.x[i], p.y[i]));
    along_max = std::max(along_max, f.along(p.x[i], p.y[i]));
  }
  if (buffer.empty() || !(width > 0.0)) return 0;

  const int bins = std::max(1, static_cast<int>(std::ceil((along_max - along_min) / width)));
  auto bin_of = [&](std::size_t i) {
    const double s = (f.along(p.x[i], p.y[i]) - along_min) / width;
    return static_cast<std::size_t>(std::clamp(static_cast<int>(std::floor(s)), 0, bins - 1));
  };
  struct Bin {
    double density = 0.0, vx = 0.0, vy = 0.0, pressure = 0.0;
    int count = 0;
  };
  std::vector<Bin> bin(static_cast<std::size_t>(bins));
  for (std::size_t i = 0; i < real; ++i) {
    if (p.region[i] == kFrozen) continue;
    const double inside = -f.beyond(p.x[i], p.y[i]);
    if (!(inside >= 0.0) || inside > kStripDepth * p.h[i]) continue;
    Bin& b = bin[bin_of(i)];
    b.density += p.density[i], b.vx += p.vx[i], b.vy += p.vy[i], b.pressure += p.pressure[i];
    ++b.count;
  }
  for (Bin& b : bin) {
    if (b.count == 0) continue;
    const double n = b.count;
    b.density /= n, b.vx /= n, b.vy /= n, b.pressure /= n;
  }

  std::size_t refreshed = 0;
  for (const std::size_t i : buffer) {
    const Bin& b = bin[bin_of(i)];
    if (b.count == 0) continue;  // no gas next to this part of the side
    if (!(f.outward_velocity(b.vx, b.vy) > kOutflowMach * gas.sound_speed(b.density, b.pressure))) {
      continue;  // rests or streams in: see the header
    }
    p.mass[i] *= b.density / p.density[i];  // the volume m / rho stays
    p.density[i] = b.density;
    p.vx[i] = b.vx, p.vy[i] = b.vy;
    p.pressure[i] = b.pressure;
    p.energy[i] = gas.specific_internal_energy(b.density, b.pressure);
    p.sound_speed[i] = gas.sound_speed(b.density, b.pressure);
    ++refreshed;
  }
  return refreshed;
}

}  // namespace

double distance_beyond_outflow(const Box& box, double x, double y) {
  double distance = 0.0;
  for (int side = 0; side < 4; ++side) {
    if (is_outflow(box, side)) distance = std::max(distance, side_frame(box, side).beyond(x, y));
  }
  return distance;
}

bool moves_out(const Box& box, double x, double y, double vx, double vy) {
  for (int side = 0; side < 4; ++side) {
    if (!is_outflow(box, side)) continue;
    const SideFrame f = side_frame(box, side);
    if (f.beyond(x, y) > 0.0 && f.outward_velocity(vx, vy) > 0.0) return true;
  }
  return false;
}

std::size_t refresh_outflow_buffers(ParticleArrays& particles, std::size_t real, const Box& box,
                                    const IdealGas& gas) {
  std::size_t refreshed = 0;
  for (int side = 0; side < 4; ++side) {
    if (is_outflow(box, side)) refreshed += refresh_side(particles, real, box, side, gas);
  }
  return refreshed;
}

}  // namespace blast::sph
