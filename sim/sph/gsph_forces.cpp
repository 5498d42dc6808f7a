// See gsph_forces.hpp.
#include "sph/gsph_forces.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

#include "run/simulation.hpp"
#include "sph/kernels.hpp"
#include "sph/outflow_buffer.hpp"
#include "sph/pair_hllc.hpp"

namespace blast::sph {
namespace {

/// Particles per Riemann batch: about 550 pairs, whose batch arrays (~100 kB) stay in L2.
constexpr long kBlockParticles = 16;

/// The inputs and outputs of steps 1-3 for a block's pairs, as plain pointers and values.
struct PairSteps13 {
  const ParticleArrays* particles;
  const std::uint32_t *pair_i, *pair_j;
  PairRiemannBatch::Problems problems;
  double *mirrored, *trivial, *trivial_p, *trivial_u;
  PairScheme scheme;
};

/// Steps 1-3, a SIMD loop over the pairs; each problem goes to its slot of the batch. Lanes
/// without a Riemann problem to solve (coincident particles, uniform pairs) get a uniform one,
/// which the batch answers in one iteration and which is not used. Returns the number of pairs
/// with a reset reconstructed state. (Everything is copied to locals first: reached through a
/// struct or a lambda's captures, the pointers were reloaded in every iteration - the stores
/// might alias them - and that stopped the vectorisation.)
template <SphMonotonicity Monotonicity>
long reconstruct_pairs(const PairSteps13& s, long lanes) {
  const PairFields fields(*s.particles);
  const PairScheme scheme = s.scheme;
  const PairRiemannBatch::Problems problems = s.problems;
  const std::uint32_t *pair_i = s.pair_i, *pair_j = s.pair_j;
  double *mirrored = s.mirrored, *trivial = s.trivial;
  double *trivial_p = s.trivial_p, *trivial_u = s.trivial_u;
  long fallbacks = 0;
#pragma omp simd reduction(+ : fallbacks)
  for (long k = 0; k < lanes; ++k) {
    const PairProblem x =
        pair_problem<Monotonicity>(fields[pair_i[k]], fields[pair_j[k]], scheme);
    const bool unsolved = x.coincident | x.problem.trivial;
    problems.rho_l[k] = unsolved ? 1.0 : x.problem.left.density;
    problems.u_l[k] = unsolved ? 0.0 : x.problem.left.normal_velocity;
    problems.p_l[k] = unsolved ? 1.0 : x.problem.left.pressure;
    problems.rho_r[k] = unsolved ? 1.0 : x.problem.right.density;
    problems.u_r[k] = unsolved ? 0.0 : x.problem.right.normal_velocity;
    problems.p_r[k] = unsolved ? 1.0 : x.problem.right.pressure;
    mirrored[k] = x.problem.mirrored ? 1.0 : 0.0;
    // A uniform pair's star state is its own (p, u).
    trivial[k] = x.problem.trivial ? 1.0 : 0.0;
    trivial_p[k] = x.problem.left.pressure;
    trivial_u[k] = x.problem.left.normal_velocity;
    fallbacks += !x.coincident & x.fallback;
  }
  return fallbacks;
}

/// Pairs of an active particle and a buffer particle that moves out through an open side
/// (`open_sides`, outflow_buffer.hpp): the star state becomes the active particle's own
/// pressure and normal velocity, the solution of the Riemann problem between its state and a
/// copy of it. So the buffer continues each particle's own state across the side, as the FVM's
/// zero-gradient ghost cells continue the edge cell's (the face flux is the edge cell's own),
/// and the buffer's pressure, a bin average that lags behind a shock leaving through the side,
/// pulls on no particle. (With the Riemann problem against the buffer's state, Sod's
/// post-shock state at the outlet came out 3.8 / 5.3 / 5.1 % off in density, pressure,
/// velocity; with this, 0.37 / 0.47 / 0.76 %: the stability test "SPH: a shock leaves through
/// an outflow end".) A buffer particle at rest, or one that the gas streams in past, holds its
/// own state, as the paper's frozen particles do.
void zero_gradient_at_buffers(const ParticleArrays& p, const Box& open_sides,
                              const std::uint32_t* pair_i, const std::uint32_t* pair_j,
                              long lanes, double* star_p, double* star_u) {
  const auto frozen = static_cast<std::int8_t>(ParticleRegion::boundary);
  for (long k = 0; k < lanes; ++k) {
    const std::size_t i = pair_i[k], j = pair_j[k];
    const bool i_buffer = p.region[i] == frozen, j_buffer = p.region[j] == frozen;
    if (i_buffer == j_buffer) continue;
    const std::size_t gas = i_buffer ? j : i, buffer = i_buffer ? i : j;
    if (!moves_out(open_sides, p.x[buffer], p.y[buffer], p.vx[buffer], p.vy[buffer])) continue;
    const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j];  // e = x_ij / r, as the pair's
    const double r = std::sqrt(dx * dx + dy * dy);
    if (!(r > 0.0)) continue;  // coincident: no interaction
    star_p[k] = p.pressure[gas];
    star_u[k] = (p.vx[gas] * dx + p.vy[gas] * dy) / r;
  }
}

}  // namespace

template <class Kernel>
ForceCounters ForceLoop::compute(ParticleArrays& p, const NeighbourList& list,
                                 const PairScheme& scheme, const Box* open_sides) {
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
    const PairFields fields(p);
    // Blocks of kBlockParticles particles (their pairs fill the SIMD lanes of the Riemann batch
    // many times over); 16 blocks per scheduling chunk, 256 particles as before.
    const long blocks = (count + kBlockParticles - 1) / kBlockParticles;
#pragma omp for schedule(static, 16)
    for (long block = 0; block < blocks; ++block) {
      const long first = block * kBlockParticles;
      const long last = std::min(count, first + kBlockParticles);
      // The block's interacting pairs, in list order (at most its lists' length: one resize).
      buffer.resize(list.offset[static_cast<std::size_t>(last)] -
                    list.offset[static_cast<std::size_t>(first)]);
      std::size_t count_pairs = 0;
      for (long ii = first; ii < last; ++ii) {
        const std::size_t i = static_cast<std::size_t>(ii);
        const bool i_frozen = p.region[i] == frozen;
        for (std::uint32_t n = list.offset[i]; n < list.offset[i + 1]; ++n) {
          const std::size_t j = list.index[n];
          if (j < real && j < i) continue;                  // taken from j's list
          if (i_frozen && p.region[j] == frozen) continue;  // nothing moves
          buffer.pair_i[count_pairs] = static_cast<std::uint32_t>(i);
          buffer.pair_j[count_pairs] = static_cast<std::uint32_t>(j);
          ++count_pairs;
        }
      }
      pairs += static_cast<long>(count_pairs);
      const std::uint32_t *pair_i = buffer.pair_i.data(), *pair_j = buffer.pair_j.data();
      double *mirrored = buffer.mirrored.data(), *trivial = buffer.trivial.data();
      double *trivial_p = buffer.trivial_p.data(), *trivial_u = buffer.trivial_u.data();
      // Steps 1-3.
      buffer.riemann.resize(count_pairs);
      const PairRiemannBatch::Problems problems = buffer.riemann.problems();
      const long lanes = static_cast<long>(count_pairs);
      const PairSteps13 steps{&p,        pair_i,    pair_j,    problems, mirrored,
                              trivial,   trivial_p, trivial_u, scheme};
      const long block_fallbacks = with_monotonicity(scheme.monotonicity, [&](auto monotonicity) {
        return reconstruct_pairs<decltype(monotonicity)::value>(steps, lanes);
      });
      fallbacks += block_fallbacks;
      // Step 4 for all of them at once, then the pair's own orientation (pair_star).
      double *star_p = buffer.star_p.data(), *star_u = buffer.star_u.data();
      if (exact) {
        buffer.riemann.solve(scheme.gas);
        for (long k = 0; k < lanes; ++k) {
          const StarState solved = buffer.riemann.star(static_cast<std::size_t>(k));
          star_p[k] = solved.pressure, star_u[k] = solved.velocity;
        }
      } else {
        hllc_star_states(problems, lanes, scheme.gas.gamma, star_p, star_u);
      }
      for (long k = 0; k < lanes; ++k) {
        star_p[k] = trivial[k] != 0.0 ? trivial_p[k] : star_p[k];
        star_u[k] = trivial[k] != 0.0   ? trivial_u[k]
                    : mirrored[k] != 0.0 ? -star_u[k]
                                         : star_u[k];
      }
      if (open_sides != nullptr) {
        zero_gradient_at_buffers(p, *open_sides, pair_i, pair_j, lanes, star_p, star_u);
      }
      // Steps 5-7, a SIMD loop over the pairs (gathers of the particle fields).
      double *force_x = buffer.force_x.data(), *force_y = buffer.force_y.data();
      double* energy_rate = buffer.energy_rate.data();
      const PairScheme local_scheme = scheme;  // a local: the stores below cannot alias it
#pragma omp simd
      for (long k = 0; k < lanes; ++k) {
        const PairExchange x = pair_exchange<Kernel>(fields[pair_i[k]], fields[pair_j[k]],
                                                     local_scheme, {star_p[k], star_u[k]});
        force_x[k] = x.force_x, force_y[k] = x.force_y, energy_rate[k] = x.heat - x.work;
      }
      // The sums, in the order of the pairs.
      for (std::size_t k = 0; k < count_pairs; ++k) {
        const std::size_t i = pair_i[k], j = pair_j[k];
        const double m_i = p.mass[i], m_j = p.mass[j];
        acc[3 * i] -= m_j * force_x[k];
        acc[3 * i + 1] -= m_j * force_y[k];
        acc[3 * i + 2] += m_j * energy_rate[k];
        if (j < real) {
          acc[3 * j] += m_i * force_x[k];
          acc[3 * j + 1] += m_i * force_y[k];
          acc[3 * j + 2] -= m_i * energy_rate[k];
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
                                                          const PairScheme&, const Box*);
template ForceCounters ForceLoop::compute<CubicSplineKernel>(ParticleArrays&, const NeighbourList&,
                                                             const PairScheme&, const Box*);

}  // namespace blast::sph
