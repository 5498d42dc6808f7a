// See gsph_solver.hpp.
#include "sph/gsph_solver.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "run/simulation.hpp"
#include "sph/density.hpp"
#include "sph/gradients.hpp"
#include "sph/kernels.hpp"
#include "sph/outflow_buffer.hpp"

namespace blast::sph {
namespace {

constexpr auto kFrozen = static_cast<std::int8_t>(ParticleRegion::boundary);

/// Runs f(Kernel{}) with the kernel type the parameters name: the choice is made once per
/// call, outside the loops, and the loops are compiled for each kernel.
template <class F>
void with_kernel(SphKernel kernel, F&& f) {
  if (kernel == SphKernel::gaussian) {
    f(GaussianKernel{});
  } else {
    f(CubicSplineKernel{});
  }
}

/// Adds the time since `start` to `total` and restarts the clock.
void lap(double& total, double& start) {
  const double now = omp_get_wtime();
  total += now - start;
  start = now;
}

}  // namespace

GsphSolver::GsphSolver(ParticleArrays particles, const Box& box, IdealGas gas, SphParams params)
    : particles_(std::move(particles)),
      real_(particles_.size()),
      box_(box),
      gas_(gas),
      params_(params) {
  with_kernel(params_.kernel, [&](auto kernel) { prepare<decltype(kernel)>(); });
}

double GsphSolver::kernel_support() const {
  return params_.kernel == SphKernel::gaussian ? GaussianKernel::support
                                               : CubicSplineKernel::support;
}

double GsphSolver::stable_time_step() const {
  const ParticleArrays& p = particles_;
  double shortest = std::numeric_limits<double>::infinity();
  const long count = static_cast<long>(real_);
#pragma omp parallel for reduction(min \
                                   : shortest) schedule(static) if (count >= kParallelSimpleLoops)
  for (long ii = 0; ii < count; ++ii) {
    const std::size_t i = static_cast<std::size_t>(ii);
    if (p.region[i] == kFrozen) continue;
    shortest = std::min(shortest, p.h[i] / p.sound_speed[i]);
  }
  return params_.cfl * shortest;
}

ParticleArrays& GsphSolver::edit_particles() {
  particles_.resize(real_);
  return particles_;
}

void GsphSolver::refresh() {
  real_ = particles_.size();
  with_kernel(params_.kernel, [&](auto kernel) { prepare<decltype(kernel)>(); });
}

void GsphSolver::advance(double dt, AfterStep after) {
  with_kernel(params_.kernel, [&](auto kernel) { step<decltype(kernel)>(dt, after); });
}

template <class Kernel>
void GsphSolver::step(double dt, AfterStep after) {
  double clock = omp_get_wtime();
  compute_gradients<Kernel>(particles_, neighbours_);
  ghosts_.copy_gradients(particles_);
  lap(times_.gradients, clock);

  PairScheme scheme;
  scheme.monotonicity = params_.monotonicity;
  scheme.interpolation = params_.interpolation;
  scheme.riemann = params_.riemann;
  scheme.gas = GammaConstants(gas_.gamma);
  scheme.g1 = params_.conduction_g1;
  scheme.g2 = params_.conduction_g2;
  scheme.dt = dt;
  const ForceCounters f = forces_.compute<Kernel>(particles_, neighbours_, scheme,
                                                  outflow_buffers() ? &box_ : nullptr);
  counters_.pairs += f.pairs;
  counters_.reconstruction_fallbacks += f.reconstruction_fallbacks;
  lap(times_.forces, clock);

  integrate(dt);
  lap(times_.update, clock);
  ++counters_.steps;
  if (after == AfterStep::prepared) {
    prepare<Kernel>();
    return;
  }
  particles_.resize(real_);  // drop the ghosts: refresh() rebuilds them
  apply_walls();
  lap(times_.walls_and_sort, clock);
}

void GsphSolver::integrate(double dt) {
  ParticleArrays& p = particles_;
  const bool buffers = outflow_buffers();
  const long count = static_cast<long>(real_);
#pragma omp parallel for schedule(static) if (count >= kParallelSimpleLoops)
  for (long ii = 0; ii < count; ++ii) {
    const std::size_t i = static_cast<std::size_t>(ii);
    if (p.region[i] == kFrozen) {
      // The hybrid's boundary layer moves with its (frozen) FVM velocity, so that it follows
      // the active particles it supports instead of opening a gap upstream of them; an outflow
      // buffer moves out with the gas it holds (outflow_buffer.hpp).
      if (coupled_ || (buffers && moves_out(box_, p.x[i], p.y[i], p.vx[i], p.vy[i]))) {
        p.x[i] += dt * p.vx[i], p.y[i] += dt * p.vy[i];
      }
      continue;
    }
    const double half_vx = p.vx[i] + 0.5 * dt * p.ax[i];
    const double half_vy = p.vy[i] + 0.5 * dt * p.ay[i];
    p.vx[i] += dt * p.ax[i];
    p.vy[i] += dt * p.ay[i];
    p.energy[i] += dt * (p.ae[i] - half_vx * p.ax[i] - half_vy * p.ay[i]);
    p.x[i] += dt * half_vx;
    p.y[i] += dt * half_vy;
  }
}

void GsphSolver::apply_walls() {
  ParticleArrays& p = particles_;
  std::vector<char> keep(real_, 1);
  bool removed = false;
  const bool buffers = outflow_buffers();
  const double reach = 2.0 * kernel_support();  // of the pilot sums, in units of h
  // Wraps coordinate c across a periodic axis; false if the axis is not periodic.
  auto wrap = [&](int axis, double& c) {
    if (box_.kind[axis == 0 ? 0 : 2] != BoundaryKind::periodic) return false;
    const double low = axis == 0 ? box_.x_min : box_.y_min;
    const double high = axis == 0 ? box_.x_max : box_.y_max;
    const double period = high - low;
    if (c < low) c += period * std::ceil((low - c) / period);
    if (c >= high) c -= period * std::floor((c - low) / period);
    return true;
  };
  for (std::size_t i = 0; i < real_; ++i) {
    if (p.region[i] == kFrozen && !coupled_) {
      if (!buffers) continue;
      // An outflow buffer particle drifts (across a periodic axis too), and once no pilot sum
      // inside reaches it, it has gone.
      wrap(0, p.x[i]), wrap(1, p.y[i]);
      if (distance_beyond_outflow(box_, p.x[i], p.y[i]) > reach * p.h[i]) {
        keep[i] = 0, removed = true;
      }
      continue;
    }
    for (int axis = 0; axis < 2; ++axis) {
      double& c = axis == 0 ? p.x[i] : p.y[i];
      double& v = axis == 0 ? p.vx[i] : p.vy[i];
      const double low = axis == 0 ? box_.x_min : box_.y_min;
      const double high = axis == 0 ? box_.x_max : box_.y_max;
      const BoundaryKind low_kind = box_.kind[axis == 0 ? 0 : 2];
      const BoundaryKind high_kind = box_.kind[axis == 0 ? 1 : 3];
      if (wrap(axis, c)) continue;
      // A particle that overshot a reflecting wall is reflected back (the ghosts' pressure
      // keeps this rare); an active one that crossed an outflow side has left the domain: it
      // joins the outflow buffer (outflow_buffer.hpp) or, without one, is removed. (Frozen
      // particles beyond an outflow side are supports laid there: the stand-alone lattice's
      // frozen rows and buffer, the hybrid's ring beyond the side.)
      const bool frozen = p.region[i] == kFrozen;
      const bool out = (c < low && low_kind == BoundaryKind::outflow) ||
                       (c > high && high_kind == BoundaryKind::outflow);
      if (c < low && low_kind == BoundaryKind::reflect) {
        c = 2.0 * low - c, v = -v;
      } else if (c > high && high_kind == BoundaryKind::reflect) {
        c = 2.0 * high - c, v = -v;
      } else if (out && !frozen) {
        if (buffers) {
          p.region[i] = kFrozen;
        } else {
          keep[i] = 0, removed = true;
        }
      }
    }
  }
  if (removed) {
    const std::size_t before = real_;
    p.compact(keep, real_);
    real_ = p.size();
    counters_.removed += static_cast<long>(before - real_);
  }
}

double GsphSolver::min_smoothing_length() const {
  double smallest = std::numeric_limits<double>::infinity();
  const long count = static_cast<long>(real_);
#pragma omp parallel for reduction(min \
                                   : smallest) schedule(static) if (count >= kParallelSimpleLoops)
  for (long i = 0; i < count; ++i) smallest = std::min(smallest, particles_.h[i]);
  return std::isfinite(smallest) ? smallest : 1.0;
}

double GsphSolver::max_smoothing_length() const {
  double largest = 0.0;
  const long count = static_cast<long>(real_);
#pragma omp parallel for reduction(max \
                                   : largest) schedule(static) if (count >= kParallelSimpleLoops)
  for (long i = 0; i < count; ++i) largest = std::max(largest, particles_.h[i]);
  return largest;
}

void GsphSolver::sort_spatially() {
  if (real_ == 0) return;
  // Cell order of a list with cells of about one kernel support: neighbours end up close in
  // memory, so the gathers of the neighbour loops hit the cache.
  order_cells_.build(particles_.x.data(), particles_.y.data(), real_,
                     kernel_support() * min_smoothing_length());
  particles_.permute(order_cells_.order(), permute_scratch_);
}

template <class Kernel>
void GsphSolver::prepare() {
  double clock = omp_get_wtime();
  particles_.resize(real_);  // drop last step's ghosts
  apply_walls();
  if (outflow_buffers()) refresh_outflow_buffers(particles_, real_, box_, gas_);
  sort_spatially();
  lap(times_.walls_and_sort, clock);

  const double support = Kernel::support;
  const double pilot_reach = 2.0 * support * max_smoothing_length();
  ghosts_.build(particles_, real_, box_, pilot_reach);
  lap(times_.ghosts, clock);

  // Pilot density with 2h, then h (Eqs. 19-20), scanning cells of support h_min: a query of
  // radius 2 support h_i spans about five rows of them, each cut to the disc
  // (CellList::for_each_range_in_disc). Rows cost more than the candidates they waste: cells
  // half that size scanned fewer candidates but ran slower, most in a hybrid, where h_min (the
  // shock's compressed shell) is far below most particles' h. Measured 24 Dec 2026, pilot time
  // with cells of support h_min / 2 -> support h_min: bench_sph (100k, uniform h) 19.4 -> 17.3 %
  // of a step; seed-blast 0.73 -> 0.51 s (one thread); blast-1kt-hybrid-quadrant 11.5 -> 8.0 s
  // (two threads, its share of the run 27.6 -> 20.7 %). Cells of 0.75 and 1.25 support h_min:
  // within 5 %.
  cells_.build(particles_.x.data(), particles_.y.data(), particles_.size(),
               support * min_smoothing_length());
  update_smoothing_lengths<Kernel>(particles_, real_, cells_, params_.kernel_factor);
  lap(times_.smoothing_length, clock);

  update_neighbours_and_density<Kernel>();
}

template <class Kernel>
void GsphSolver::update_neighbours_and_density() {
  double clock = omp_get_wtime();
  // The ghost layer of the new h, as wide as the neighbour lists need: a function of the real
  // particles alone, so that a restart from a saved state rebuilds exactly these ghosts (and
  // with them the same cell list and the same lists, in the same order: the same sums).
  const double support = Kernel::support;
  ghosts_.build(particles_, real_, box_, support * max_smoothing_length());
  lap(times_.ghosts, clock);
  // Cells of 0.75 support h_min for the lists, by the same measure as the pilot's above (disc-cut
  // gathers of radius support h_i: about three rows for h_min): against support h_min / 4, the
  // lists' time in bench_sph 13.7 -> 11.2 % of a step, seed-blast 0.67 -> 0.50 s,
  // blast-1kt-hybrid-quadrant 8.7 -> 6.0 s (two threads, share of the run 22.7 -> 17.8 %); 0.5
  // and 1.0 support h_min in between.
  cells_.build(particles_.x.data(), particles_.y.data(), particles_.size(),
               0.75 * support * min_smoothing_length());
  build_neighbour_list(cells_, particles_.x.data(), particles_.y.data(), particles_.h.data(), real_,
                       support, neighbours_, neighbour_scratch_);
  lap(times_.neighbours, clock);

  summation_density<Kernel>(particles_, neighbours_);
  apply_equation_of_state(particles_, real_, gas_);
  ghosts_.copy_thermodynamics(particles_);
  lap(times_.density, clock);
}

void GsphSolver::restore(ParticleArrays particles) {
  particles_ = std::move(particles);
  real_ = particles_.size();
  // Frozen particles keep the density and pressure they were given, and the sound speed that
  // goes with them (the lattice computes it the same way); the EOS recomputes the active ones.
  for (std::size_t i = 0; i < real_; ++i) {
    particles_.sound_speed[i] = gas_.sound_speed(particles_.density[i], particles_.pressure[i]);
  }
  with_kernel(params_.kernel,
              [&](auto kernel) { update_neighbours_and_density<decltype(kernel)>(); });
}

}  // namespace blast::sph
