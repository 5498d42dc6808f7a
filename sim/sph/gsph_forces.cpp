// See gsph_forces.hpp.
#include "sph/gsph_forces.hpp"

#include <omp.h>

#include "run/simulation.hpp"
#include "sph/kernels.hpp"

namespace blast::sph {

template <class Kernel>
ForceCounters ForceLoop::compute(ParticleArrays& p, const NeighbourList& list,
                                 const PairScheme& scheme) {
  const std::size_t real = list.owners();
  const auto frozen = static_cast<std::int8_t>(ParticleRegion::boundary);
  long pairs = 0, fallbacks = 0;

#pragma omp parallel reduction(+ : pairs, fallbacks) if(static_cast<long>(real) >= kParallelPairLoops)
  {
#pragma omp single
    thread_rates_.resize(static_cast<std::size_t>(omp_get_num_threads()));
    std::vector<double>& rates = thread_rates_[static_cast<std::size_t>(omp_get_thread_num())];
    rates.assign(3 * real, 0.0);
    double* acc = rates.data();
    const long count = static_cast<long>(real);
#pragma omp for schedule(static, 256)
    for (long ii = 0; ii < count; ++ii) {
      const std::size_t i = static_cast<std::size_t>(ii);
      const bool i_frozen = p.region[i] == frozen;
      const PairParticle pi = pair_particle(p, i);
      const double m_i = p.mass[i];
      for (std::uint32_t n = list.offset[i]; n < list.offset[i + 1]; ++n) {
        const std::size_t j = list.index[n];
        const bool j_real = j < real;
        if (j_real && j < i) continue;                    // taken from j's list
        if (i_frozen && p.region[j] == frozen) continue;  // nothing moves
        const PairExchange x = gsph_pair<Kernel>(pi, pair_particle(p, j), scheme);
        ++pairs;
        fallbacks += x.fallback;
        const double m_j = p.mass[j];
        const double energy_rate = x.heat - x.work;
        acc[3 * i] -= m_j * x.force_x;
        acc[3 * i + 1] -= m_j * x.force_y;
        acc[3 * i + 2] += m_j * energy_rate;
        if (j_real) {
          acc[3 * j] += m_i * x.force_x;
          acc[3 * j + 1] += m_i * x.force_y;
          acc[3 * j + 2] -= m_i * energy_rate;
        }
      }
    }
    // The implicit barrier of the loop above: every thread's sums are complete.
#pragma omp for schedule(static)
    for (long ii = 0; ii < count; ++ii) {
      const std::size_t i = static_cast<std::size_t>(ii);
      double ax = 0.0, ay = 0.0, ae = 0.0;
      for (const auto& r : thread_rates_) {
        ax += r[3 * i], ay += r[3 * i + 1], ae += r[3 * i + 2];
      }
      p.ax[i] = ax, p.ay[i] = ay, p.ae[i] = ae;
    }
  }
  return {pairs, fallbacks};
}

template ForceCounters ForceLoop::compute<GaussianKernel>(ParticleArrays&, const NeighbourList&,
                                                          const PairScheme&);
template ForceCounters ForceLoop::compute<CubicSplineKernel>(ParticleArrays&, const NeighbourList&,
                                                             const PairScheme&);

}  // namespace blast::sph
