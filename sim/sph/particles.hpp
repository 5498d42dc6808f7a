// The particles as a struct of arrays: one contiguous array per field, so that the neighbour
// loops read only the fields they need and the compiler can vectorise them (and so that
// observers get plain pointers, see ParticleView). Real particles (active and frozen boundary
// particles) come first, then the ghost particles of the current step (mirror images at
// reflecting walls, periodic images), which are rebuilt every step.
//
// Each field is documented with the equation it serves (Myers et al. 2024, sec. 2.2; the
// pair loop in ../shared/reference/gsph-scheme-notes.md).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace blast::sph {

/// Fewest particles for which a loop runs in parallel: below this, waking the threads costs more
/// than the loop (the regression tests use a few hundred particles). Neighbour loops cost about
/// a microsecond per particle, plain loops over the arrays a few nanoseconds.
inline constexpr long kParallelPairLoops = 1024;
inline constexpr long kParallelSimpleLoops = 32768;

/// Work arrays of ParticleArrays::permute, one per element type, kept by a caller that sorts
/// every step (each permuted array swaps its storage with the matching one).
struct PermuteScratch {
  std::vector<double> real;
  std::vector<std::int64_t> integer;
  std::vector<std::int8_t> tag;
};

struct ParticleArrays {
  // --- state, carried from step to step ---
  std::vector<std::int64_t> id;     ///< stable across reordering, injection and removal
  std::vector<double> x, y;         ///< position
  std::vector<double> vx, vy;       ///< velocity
  std::vector<double> mass;         ///< m, constant
  std::vector<double> energy;       ///< specific internal energy e (p = (gamma - 1) rho e)
  std::vector<std::int8_t> region;  ///< ParticleRegion: boundary (frozen) or active

  // --- derived at the current positions (recomputed every step) ---
  std::vector<double> h;            ///< smoothing length, Eq. 20 from the pilot density Eq. 19
  std::vector<double> density;      ///< summation density, Eq. 13
  std::vector<double> pressure;     ///< ideal-gas EOS
  std::vector<double> sound_speed;  ///< c = sqrt(gamma p / rho)
  std::vector<double> div_v;        ///< div v, for the conduction switch, Eq. 21
  std::vector<double> grad_rho_x, grad_rho_y;  ///< slopes of the pair reconstruction
  std::vector<double> grad_p_x, grad_p_y;
  std::vector<double> grad_vx_x, grad_vx_y;  ///< d vx / dx, d vx / dy
  std::vector<double> grad_vy_x, grad_vy_y;  ///< d vy / dx, d vy / dy

  // --- rates of the real particles (Eqs. 17-18 plus conduction) ---
  std::vector<double> ax, ay;  ///< dv/dt
  std::vector<double> ae;      ///< dE/dt of the specific total energy E = e + |v|^2 / 2

  [[nodiscard]] std::size_t size() const { return x.size(); }

  /// Calls f(array) for every per-particle array.
  template <class F>
  void for_each_array(F&& f) {
    f(id), f(x), f(y), f(vx), f(vy), f(mass), f(energy), f(region);
    f(h), f(density), f(pressure), f(sound_speed), f(div_v);
    f(grad_rho_x), f(grad_rho_y), f(grad_p_x), f(grad_p_y);
    f(grad_vx_x), f(grad_vx_y), f(grad_vy_x), f(grad_vy_y);
    f(ax), f(ay), f(ae);
  }

  void resize(std::size_t n) {
    for_each_array([n](auto& a) { a.resize(n); });
  }
  void reserve(std::size_t n) {
    for_each_array([n](auto& a) { a.reserve(n); });
  }

  /// Appends a copy of particle `source` (every field); returns the new index.
  std::size_t append_copy(std::size_t source) {
    for_each_array([source](auto& a) { a.push_back(a[source]); });
    return size() - 1;
  }

  /// Reorders the first order.size() particles: new index k takes old index order[k].
  void permute(const std::vector<std::uint32_t>& order);
  /// As permute(order), reusing the scratch arrays' storage.
  void permute(const std::vector<std::uint32_t>& order, PermuteScratch& scratch);

  /// Keeps the first `count` particles whose keep[k] is true (in order); drops the rest.
  void compact(const std::vector<char>& keep, std::size_t count);
};

}  // namespace blast::sph
