// See radial_solver.hpp.
#include "reference/radial_solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fvm/reconstruction.hpp"
#include "riemann/hllc.hpp"

namespace blast {
namespace {

RiemannState face_frame(const Primitive& q) {
  return {q.density, q.velocity_x, 0.0, q.pressure};
}

}  // namespace

void RadialSolver::set_cell(int i, const Conserved& u) {
  state_[static_cast<std::size_t>(i)] = u;
}

double RadialSolver::stable_time_step() const {
  double dt = std::numeric_limits<double>::infinity();
  for (const Conserved& u : state_) {
    const Primitive q = gas_.to_primitive(u);
    dt = std::min(dt, dr_ / (std::abs(q.velocity_x) + gas_.sound_speed(q.density, q.pressure)));
  }
  return 0.5 * dt;
}

void RadialSolver::compute_rates(const std::vector<Conserved>& state) {
  const int n = cells_;
  // Primitives with two ghost cells each side: the axis mirrors (u odd), the outer end copies.
  std::vector<Primitive> q(static_cast<std::size_t>(n) + 4);
  auto at = [&](int i) -> Primitive& { return q[static_cast<std::size_t>(i + 2)]; };
  for (int i = 0; i < n; ++i) at(i) = gas_.to_primitive(state[static_cast<std::size_t>(i)]);
  for (int g = 1; g <= 2; ++g) {
    at(-g) = at(g - 1);
    at(-g).velocity_x = -at(g - 1).velocity_x;
    at(n - 1 + g) = at(n - 1);
  }
  // MC-limited slopes of (rho, u, p) in cells -1 .. n.
  auto face_states = [&](int i, bool high) {
    const Primitive& c = at(i);
    const double s = high ? 0.5 : -0.5;
    Primitive f{
        c.density + s * mc_slope(at(i - 1).density, c.density, at(i + 1).density),
        c.velocity_x + s * mc_slope(at(i - 1).velocity_x, c.velocity_x, at(i + 1).velocity_x), 0.0,
        c.pressure + s * mc_slope(at(i - 1).pressure, c.pressure, at(i + 1).pressure)};
    if (!(f.density > 0.0 && f.pressure > 0.0)) f = c;  // first order where it must
    return f;
  };
  rate_.assign(static_cast<std::size_t>(n), Conserved{});
  for (int f = 0; f <= n; ++f) {  // face f between cells f - 1 and f
    const RiemannFlux flux = hllc_flux(face_frame(face_states(f - 1, true)),
                                       face_frame(face_states(f, false)), gas_.gamma);
    const double area = face_area_[static_cast<std::size_t>(f)];
    if (f > 0) {
      Conserved& r = rate_[static_cast<std::size_t>(f - 1)];
      r.density -= area * flux.mass;
      r.momentum_x -= area * flux.normal_momentum;
      r.energy -= area * flux.energy;
    }
    if (f < n) {
      Conserved& r = rate_[static_cast<std::size_t>(f)];
      r.density += area * flux.mass;
      r.momentum_x += area * flux.normal_momentum;
      r.energy += area * flux.energy;
    }
  }
  for (int i = 0; i < n; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    const double geometric = at(i).pressure * (face_area_[k + 1] - face_area_[k]);
    rate_[k].density /= volume_[k];
    rate_[k].momentum_x = (rate_[k].momentum_x + geometric) / volume_[k];
    rate_[k].energy /= volume_[k];
  }
}

void RadialSolver::advance_to(double time) {
  while (time_ < time) {
    double dt = stable_time_step();
    if (steps_ == 0) dt *= 0.01;  // the charge's first step, as the 2D runs
    const bool last = time_ + dt >= time;
    if (last) dt = time - time_;
    // SSP-RK2: U1 = U + dt L(U); U <- (U + U1 + dt L(U1)) / 2.
    compute_rates(state_);
    stage_ = state_;
    for (std::size_t k = 0; k < stage_.size(); ++k) {
      stage_[k].density += dt * rate_[k].density;
      stage_[k].momentum_x += dt * rate_[k].momentum_x;
      stage_[k].energy += dt * rate_[k].energy;
    }
    compute_rates(stage_);
    for (std::size_t k = 0; k < state_.size(); ++k) {
      state_[k].density = 0.5 * (state_[k].density + stage_[k].density + dt * rate_[k].density);
      state_[k].momentum_x =
          0.5 * (state_[k].momentum_x + stage_[k].momentum_x + dt * rate_[k].momentum_x);
      state_[k].energy = 0.5 * (state_[k].energy + stage_[k].energy + dt * rate_[k].energy);
    }
    time_ = last ? time : time_ + dt;
    ++steps_;
  }
}

RadialProfile1D RadialSolver::profile() const {
  RadialProfile1D p;
  for (int i = 0; i < cells_; ++i) {
    const Primitive q = gas_.to_primitive(state_[static_cast<std::size_t>(i)]);
    p.radius.push_back((i + 0.5) * dr_);
    p.density.push_back(q.density);
    p.velocity.push_back(q.velocity_x);
    p.pressure.push_back(q.pressure);
  }
  return p;
}

double RadialSolver::total_mass() const {
  double m = 0.0;
  for (std::size_t k = 0; k < state_.size(); ++k) m += state_[k].density * volume_[k];
  return m;
}

double RadialSolver::total_energy() const {
  double e = 0.0;
  for (std::size_t k = 0; k < state_.size(); ++k) e += state_[k].energy * volume_[k];
  return e;
}

double RadialSolver::peak_density_radius() const {
  std::size_t best = 0;
  for (std::size_t k = 1; k < state_.size(); ++k) {
    if (state_[k].density > state_[best].density) best = k;
  }
  return (static_cast<double>(best) + 0.5) * dr_;
}

}  // namespace blast
