// See gsph_forces.hpp.
#include "sph/gsph_forces.hpp"

#include <omp.h>

#include <algorithm>

#include "run/simulation.hpp"
#include "sph/kernels.hpp"

namespace blast::sph {
namespace {

/// Particles per Riemann batch: about 550 pairs, whose batch arrays (~100 kB) stay in L2.
constexpr long kBlockParticles = 16;

}  // namespace

template <class Kernel>
ForceCounters ForceLoop::compute(ParticleArrays& p, const NeighbourList& list,
                                 const PairScheme& scheme) {
  const std::size_t real = list.owners();
  const auto frozen = static_cast<std::int8_t>(ParticleRegion::boundary);
  long pairs = 0, fallbacks = 0;

#pragma omp parallel reduction(+ : pairs, fallbacks) if(static_cast<long>(real) >= kParallelPairLoops)
  {
#pragma omp single
    {
      thread_rates_.resize(static_cast<std::size_t>(omp_get_num_threads()));
      thread_pairs_.resize(thread_rates_.size());
    }
    const auto thread = static_cast<std::size_t>(omp_get_thread_num());
    std::vector<double>& rates = thread_rates_[thread];
    PairBuffer& buffer = thread_pairs_[thread];
    rates.assign(3 * real, 0.0);
    double* acc = rates.data();
    const long count = static_cast<long>(real);
    const bool exact = scheme.riemann == RiemannSolverKind::exact;
    // Blocks of kBlockParticles particles (their pairs fill the SIMD lanes of the Riemann batch
    // many times over); 16 blocks per scheduling chunk, 256 particles as before.
    const long blocks = (count + kBlockParticles - 1) / kBlockParticles;
#pragma omp for schedule(static, 16)
    for (long block = 0; block < blocks; ++block) {
      const long first = block * kBlockParticles;
      const long last = std::min(count, first + kBlockParticles);
      // Steps 1-3 of every pair, the exact Riemann problems collected in the batch.
      buffer.pending.clear();
      buffer.riemann.clear();
      for (long ii = first; ii < last; ++ii) {
        const std::size_t i = static_cast<std::size_t>(ii);
        const bool i_frozen = p.region[i] == frozen;
        const PairParticle pi = pair_particle(p, i);
        for (std::uint32_t n = list.offset[i]; n < list.offset[i + 1]; ++n) {
          const std::size_t j = list.index[n];
          if (j < real && j < i) continue;                  // taken from j's list
          if (i_frozen && p.region[j] == frozen) continue;  // nothing moves
          ++pairs;
          const PairProblem x = pair_problem(pi, pair_particle(p, j), scheme);
          if (x.coincident) continue;  // no force
          fallbacks += x.fallback;
          PendingPair pending{static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j),
                              x.problem, {}, 0};
          if (x.problem.trivial) {
            pending.star = pair_star(x.problem, {});
          } else if (exact) {
            pending.slot = buffer.riemann.add(x.problem.left, x.problem.right);
          } else {
            pending.star =
                pair_star(x.problem, solve_oriented(x.problem, scheme.riemann, scheme.gas));
          }
          buffer.pending.push_back(pending);
        }
      }
      // Step 4 for all of them at once, then steps 5-7 in the order of the pairs.
      buffer.riemann.solve(scheme.gas);
      for (const PendingPair& pending : buffer.pending) {
        const std::size_t i = pending.i, j = pending.j;
        const StarState star = exact && !pending.problem.trivial
                                   ? pair_star(pending.problem, buffer.riemann.star(pending.slot))
                                   : pending.star;
        const PairExchange x =
            pair_exchange<Kernel>(pair_particle(p, i), pair_particle(p, j), scheme, star);
        const double m_i = p.mass[i], m_j = p.mass[j];
        const double energy_rate = x.heat - x.work;
        acc[3 * i] -= m_j * x.force_x;
        acc[3 * i + 1] -= m_j * x.force_y;
        acc[3 * i + 2] += m_j * energy_rate;
        if (j < real) {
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
