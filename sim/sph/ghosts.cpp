// See ghosts.hpp.
#include "sph/ghosts.hpp"

#include <stdexcept>

namespace blast::sph {

void GhostLayer::build(ParticleArrays& p, std::size_t real, const Box& box, double width) {
  p.resize(real);
  real_ = real;
  width_ = width;
  source_.clear();
  mirror_.clear();
  std::vector<double> ghost_x, ghost_y;
  for (int axis = 0; axis < 2; ++axis) {
    const bool along_x = axis == 0;
    const double low = along_x ? box.x_min : box.y_min;
    const double high = along_x ? box.x_max : box.y_max;
    const BoundaryKind low_kind = box.kind[along_x ? 0 : 2];
    const BoundaryKind high_kind = box.kind[along_x ? 1 : 3];
    const double period = high - low;
    const std::uint8_t mirror = along_x ? kMirrorX : kMirrorY;
    const bool periodic = low_kind == BoundaryKind::periodic;
    if ((low_kind == BoundaryKind::reflect || high_kind == BoundaryKind::reflect) &&
        width > period) {
      throw std::invalid_argument(
          "SPH: a reflecting wall needs the domain to be wider than the kernel support");
    }
    // Sources: the real particles, plus the x ghosts for y (their images are the corners).
    const std::size_t sources = real + source_.size();
    for (std::size_t s = 0; s < sources; ++s) {
      const bool is_ghost = s >= real;
      const double x = is_ghost ? ghost_x[s - real] : p.x[s];
      const double y = is_ghost ? ghost_y[s - real] : p.y[s];
      const double c = along_x ? x : y;
      auto place = [&](double image, std::uint8_t m) {
        source_.push_back(is_ghost ? source_[s - real] : static_cast<std::uint32_t>(s));
        mirror_.push_back(is_ghost ? static_cast<std::uint8_t>(mirror_[s - real] ^ m) : m);
        ghost_x.push_back(along_x ? image : x);
        ghost_y.push_back(along_x ? y : image);
      };
      if (periodic) {
        for (int shift = 1; (shift - 1) * period < width; ++shift) {
          if (c + shift * period < high + width) place(c + shift * period, 0);
          if (c - shift * period > low - width) place(c - shift * period, 0);
        }
        continue;
      }
      if (low_kind == BoundaryKind::reflect && c - low < width) place(2.0 * low - c, mirror);
      if (high_kind == BoundaryKind::reflect && high - c < width) place(2.0 * high - c, mirror);
    }
  }
  // Every field from the real source, then the positions and the mirrored velocities.
  const std::size_t count = source_.size();
  p.resize(real + count);
  p.for_each_array([&](auto& a) {
    for (std::size_t k = 0; k < count; ++k) a[real + k] = a[source_[k]];
  });
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t g = real + k;
    p.x[g] = ghost_x[k];
    p.y[g] = ghost_y[k];
    if (mirror_[k] & kMirrorX) p.vx[g] = -p.vx[g];
    if (mirror_[k] & kMirrorY) p.vy[g] = -p.vy[g];
  }
}

void GhostLayer::copy_thermodynamics(ParticleArrays& p) const {
  const std::size_t n = source_.size();
#pragma omp parallel for schedule(static) if (static_cast <long>(n) >= kParallelSimpleLoops)
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t g = real_ + k, s = source_[k];
    p.density[g] = p.density[s];
    p.pressure[g] = p.pressure[s];
    p.sound_speed[g] = p.sound_speed[s];
    p.energy[g] = p.energy[s];
  }
}

void GhostLayer::copy_gradients(ParticleArrays& p) const {
  const std::size_t n = source_.size();
#pragma omp parallel for schedule(static) if (static_cast <long>(n) >= kParallelSimpleLoops)
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t g = real_ + k, s = source_[k];
    // Mirroring x -> -x negates x components of vectors; of the velocity gradient it negates the
    // off-diagonal terms (dvx/dy, dvy/dx), once per mirrored axis.
    const double sign_x = (mirror_[k] & kMirrorX) ? -1.0 : 1.0;
    const double sign_y = (mirror_[k] & kMirrorY) ? -1.0 : 1.0;
    const double sign_off = sign_x * sign_y;
    p.div_v[g] = p.div_v[s];
    p.grad_rho_x[g] = sign_x * p.grad_rho_x[s];
    p.grad_rho_y[g] = sign_y * p.grad_rho_y[s];
    p.grad_p_x[g] = sign_x * p.grad_p_x[s];
    p.grad_p_y[g] = sign_y * p.grad_p_y[s];
    p.grad_vx_x[g] = p.grad_vx_x[s];
    p.grad_vx_y[g] = sign_off * p.grad_vx_y[s];
    p.grad_vy_x[g] = sign_off * p.grad_vy_x[s];
    p.grad_vy_y[g] = p.grad_vy_y[s];
  }
}

}  // namespace blast::sph
