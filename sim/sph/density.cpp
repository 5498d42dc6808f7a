// See density.hpp. The pilot sum is the widest loop of the step (support 6h: about 250
// neighbours at eta = 1.5), so it scans the cell list's sorted copies directly, masked by the
// kernel's support, instead of building a list; the loop body is branch-free and vectorises.
#include "sph/density.hpp"

#include <cmath>
#include <vector>

#include "run/simulation.hpp"
#include "sph/kernels.hpp"

namespace blast::sph {
namespace {

bool is_active(const ParticleArrays& p, std::size_t i) {
  return p.region[i] != static_cast<std::int8_t>(ParticleRegion::boundary);
}

}  // namespace

template <class Kernel>
void update_smoothing_lengths(ParticleArrays& p, std::size_t real, const CellList& cells,
                              double kernel_factor) {
  // The pilot sum counts particles, not mass (see density.hpp): no masses to gather.
  const double* sx = cells.sorted_x().data();
  const double* sy = cells.sorted_y().data();
  const long count = static_cast<long>(real);
  // Chunks to the threads as they come free: the work per particle varies in runs along the
  // sorted order (a hybrid's frozen particles, skipped here, lie together; so do small and
  // large h), so equal static shares were unequal work (seed-blast on two threads, 24 Dec 2026:
  // this loop, the summation density's and the gradients' 4-7 % faster than with static chunks
  // of 256). Each particle's sum is its own: the same bits either way.
#pragma omp parallel for schedule(dynamic, 128) if (count >= kParallelPairLoops)
  for (long ii = 0; ii < count; ++ii) {
    const std::size_t i = static_cast<std::size_t>(ii);
    if (!is_active(p, i)) continue;
    const double xi = p.x[i], yi = p.y[i];
    const double inv_h = 0.5 / p.h[i];  // the pilot kernel has twice the smoothing length
    double pilot = 0.0;
    cells.for_each_range_in_disc(xi, yi, Kernel::support / inv_h,
                         [&](std::uint32_t begin, std::uint32_t end) {
                           // Indexed from the range's start by a size_t: with the uint32
                           // index into the sorted arrays GCC assembled each vector two
                           // doubles at a time (the pilot 0.19 -> 0.15 of a bench_sph step).
                           double sum = 0.0;
                           const double* rx = sx + begin;
                           const double* ry = sy + begin;
                           const std::size_t n = end - begin;
#pragma omp simd reduction(+ : sum)
                           for (std::size_t k = 0; k < n; ++k) {
                             const double dx = rx[k] - xi, dy = ry[k] - yi;
                             sum += Kernel::weight(dx * dx + dy * dy, inv_h);
                           }
                           pilot += sum;
                         });
    // h = eta (m_i / rho~_i)^(1/2) with rho~_i = m_i n~_i.
    p.h[i] = kernel_factor * std::sqrt(1.0 / pilot);
  }
}

template <class Kernel>
void summation_density(ParticleArrays& p, const NeighbourList& list) {
  const long count = static_cast<long>(list.owners());
  const std::uint32_t* index = list.index.data();
  // Dynamic chunks, as update_smoothing_lengths' loop.
#pragma omp parallel for schedule(dynamic, 128) if (count >= kParallelPairLoops)
  for (long ii = 0; ii < count; ++ii) {
    const std::size_t i = static_cast<std::size_t>(ii);
    if (!is_active(p, i)) continue;
    const double xi = p.x[i], yi = p.y[i];
    const double inv_h = 1.0 / p.h[i];
    double rho = p.mass[i] * Kernel::weight(0.0, inv_h);
    const std::uint32_t* neighbours = index + list.offset[i];
    const std::size_t count_i = list.offset[i + 1] - list.offset[i];
#pragma omp simd reduction(+ : rho)
    for (std::size_t n = 0; n < count_i; ++n) {
      const std::uint32_t j = neighbours[n];
      const double dx = p.x[j] - xi, dy = p.y[j] - yi;
      rho += p.mass[j] * Kernel::weight(dx * dx + dy * dy, inv_h);
    }
    p.density[i] = rho;
  }
}

void apply_equation_of_state(ParticleArrays& p, std::size_t real, const IdealGas& gas) {
  const long count = static_cast<long>(real);
#pragma omp parallel for schedule(static) if (count >= kParallelSimpleLoops)
  for (long ii = 0; ii < count; ++ii) {
    const std::size_t i = static_cast<std::size_t>(ii);
    if (!is_active(p, i)) continue;
    p.pressure[i] = gas.pressure(p.density[i], p.energy[i]);
    p.sound_speed[i] = gas.sound_speed(p.density[i], p.pressure[i]);
  }
}

template void update_smoothing_lengths<GaussianKernel>(ParticleArrays&, std::size_t,
                                                       const CellList&, double);
template void update_smoothing_lengths<CubicSplineKernel>(ParticleArrays&, std::size_t,
                                                          const CellList&, double);
template void summation_density<GaussianKernel>(ParticleArrays&, const NeighbourList&);
template void summation_density<CubicSplineKernel>(ParticleArrays&, const NeighbourList&);

}  // namespace blast::sph
