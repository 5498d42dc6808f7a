// Ghost particles for the domain's walls, rebuilt every step after the real particles moved:
//   reflect  - mirror images within `width` of the wall: position and normal velocity mirrored,
//              and every vector and tensor field with them (the normal components of the density
//              and pressure gradients, the off-diagonal velocity gradients); PySPH copies the
//              gradients without flipping them, which makes the wall pair reconstruction wrong.
//   periodic - images shifted by the period (several periods if the domain is thinner than
//              `width`, e.g. a one-particle-high shock tube).
//   outflow  - no ghosts: the lattice carries a layer of frozen boundary particles instead.
// Images of images (corners) come from treating x first, then y on real particles plus x ghosts.
// Ghosts are appended after the real particles; each remembers its real source and which axes
// it mirrors, so that the fields computed on the real particles can be copied onto it.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "scene/scene.hpp"
#include "sph/particles.hpp"

namespace blast::sph {

/// The rectangle and its boundary kinds (Domain::boundary order: x_low, x_high, y_low, y_high).
struct Box {
  double x_min = 0.0, x_max = 1.0, y_min = 0.0, y_max = 1.0;
  std::array<BoundaryKind, 4> kind{BoundaryKind::outflow, BoundaryKind::outflow,
                                   BoundaryKind::outflow, BoundaryKind::outflow};
};

class GhostLayer {
 public:
  /// Drops the previous ghosts and appends the ghosts of particles [0, real) within `width` of
  /// the walls, copying every field from the source (mirrored where needed).
  void build(ParticleArrays& particles, std::size_t real, const Box& box, double width);

  /// Copies from the sources: density, pressure, sound speed (scalars).
  void copy_thermodynamics(ParticleArrays& particles) const;
  /// Copies from the sources: div v and the gradients, mirrored.
  void copy_gradients(ParticleArrays& particles) const;

  [[nodiscard]] std::size_t size() const { return source_.size(); }
  [[nodiscard]] double width() const { return width_; }

 private:
  static constexpr std::uint8_t kMirrorX = 1, kMirrorY = 2;
  std::size_t real_ = 0;
  double width_ = 0.0;
  std::vector<std::uint32_t>
      source_;                        ///< ghost k (index real_ + k) copies real particle source_[k]
  std::vector<std::uint8_t> mirror_;  ///< kMirrorX | kMirrorY
};

}  // namespace blast::sph
