// The GSPH force loop: accelerations and total-energy rates of the real particles from every
// interacting pair (Eqs. 17-18 and the conduction of Eq. 21, see gsph_pair.hpp).
// Each pair is evaluated once (the Riemann problem is most of the cost) and applied to both
// particles with opposite signs, so total momentum and energy change only by round-off:
// pair (i, j) is taken from i's list when j is a ghost or j > i. Threads accumulate into their
// own arrays, summed in a fixed order at the end, so a run is reproducible for a given thread
// count. Pairs of two frozen particles are skipped; rates of frozen particles are computed but
// the integrator ignores them. For each particle the pairs of its list run steps 1-3 of
// gsph_pair.hpp first, then their exact Riemann problems are solved together (a SIMD batch,
// pair_riemann.hpp), then steps 5-7: the same operations as gsph_pair(), so the same bits.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

#include "sph/ghosts.hpp"
#include "sph/gsph_pair.hpp"
#include "sph/neighbour_list.hpp"
#include "sph/particles.hpp"

namespace blast::sph {

struct ForceCounters {
  long pairs = 0;                     ///< pairs evaluated
  long reconstruction_fallbacks = 0;  ///< pairs with a reset reconstructed density or pressure
};

class ForceLoop {
 public:
  /// Fills ax, ay, ae of particles [0, list.owners()). With `open_sides`, the frozen particles
  /// that move out through an outflow side of it are the stand-alone SPH's zero-gradient
  /// buffer (outflow_buffer.hpp), and a pair of one with an active particle takes the active
  /// particle's own state as its star state (zero_gradient_at_buffers in the .cpp).
  template <class Kernel>
  ForceCounters compute(ParticleArrays& particles, const NeighbourList& list,
                        const PairScheme& scheme, const Box* open_sides = nullptr);

 private:
  /// One thread's pairs of the current block of particles, a struct of arrays with one entry
  /// per pair; kept between steps, so the step allocates nothing once the buffers have grown
  /// to the largest block.
  struct PairBuffer {
    std::vector<std::uint32_t> pair_i, pair_j;
    PairRiemannBatch riemann;  ///< the oriented problems (step 4)
    std::vector<double> mirrored, trivial, trivial_p, trivial_u;  ///< 1.0 / 0.0 flags, (p, u)
    std::vector<double> star_p, star_u, force_x, force_y, energy_rate;
    void resize(std::size_t n) {
      if (pair_i.size() >= n) return;
      const std::size_t grown = std::max<std::size_t>(1024, 2 * n);
      pair_i.resize(grown), pair_j.resize(grown);
      for (auto* a : {&mirrored, &trivial, &trivial_p, &trivial_u, &star_p, &star_u, &force_x,
                      &force_y, &energy_rate}) {
        a->resize(grown);
      }
    }
  };
  std::vector<std::vector<double>> thread_rates_;  ///< per thread: ax, ay, ae interleaved
  std::vector<PairBuffer> thread_pairs_;
};

}  // namespace blast::sph
