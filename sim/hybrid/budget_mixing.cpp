// See budget_mixing.hpp.
#include "hybrid/budget_mixing.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstddef>

namespace blast::hybrid {
namespace {

using Vector4 = Eigen::Vector4d;
using Matrix4 = Eigen::Matrix4d;

Vector4 as_vector(const Conserved& c) {
  return {c.density, c.momentum_x, c.momentum_y, c.energy};
}

double clamp_unit(double t) {
  return std::clamp(t, 0.0, 1.0);
}

/// Psi(t), the integral of clamp(t, 0, 1) from 0: the dual's term of one cell.
double psi(double t) {
  if (t <= 0.0) return 0.0;
  return t <= 1.0 ? 0.5 * t * t : t - 0.5;
}

}  // namespace

std::vector<double> budget_mixing_weights(const std::vector<Conserved>& sph,
                                          const std::vector<Conserved>& fvm, MatchedTotals matched,
                                          bool* converged_out) {
  if (converged_out != nullptr) *converged_out = true;
  const std::size_t cells = sph.size();
  std::vector<double> weights(cells, 0.0);
  // Differences scaled per total by its largest value (the solution does not depend on the
  // scaling of a constraint; the linear solves do): unmatched totals are zero rows.
  Vector4 scale = Vector4::Zero();
  for (std::size_t n = 0; n < cells; ++n) {
    scale = scale.cwiseMax(as_vector(fvm[n]).cwiseAbs() + as_vector(sph[n]).cwiseAbs());
  }
  std::vector<Vector4> d(cells);
  Vector4 missing = Vector4::Zero();  // M = sum_n d_n
  for (std::size_t n = 0; n < cells; ++n) {
    for (int q = 0; q < 4; ++q) {
      const bool used = matched[static_cast<std::size_t>(q)] && scale[q] > 0.0;
      d[n][q] = used ? (as_vector(fvm[n])[q] - as_vector(sph[n])[q]) / scale[q] : 0.0;
    }
    missing += d[n];
  }
  if (missing.isZero(0.0)) return weights;

  // Newton's method on the dual phi(mu) = sum_n Psi(d_n . mu) - M . mu, whose gradient
  // sum_n clamp(d_n . mu) d_n - M is the budgets' residual; its Hessian sums d_n d_n^T over the
  // cells inside their bounds (all of them for the first step, from mu = 0).
  auto dual = [&](const Vector4& mu) {
    double value = -missing.dot(mu);
    for (std::size_t n = 0; n < cells; ++n) value += psi(d[n].dot(mu));
    return value;
  };
  Vector4 mu = Vector4::Zero();
  // Round-off in the residual's sum is about 1e-16 of the sum of the differences' sizes, and
  // near the solution the Newton steps are only as good as the Hessian's conditioning: one of
  // the unit tests' random cases stalled at 1.2e-12 of a spread of ~100 (its line search at
  // steps of 4e-6). So the solve stops at 1e-10 of the spread; mix_to_fvm_budget gives the rest
  // to the cells, a change of that relative size.
  double spread = 0.0;
  for (const Vector4& difference : d) spread += difference.cwiseAbs().maxCoeff();
  const double tolerance = 1e-10 * spread;
  bool converged = false;
  for (int iteration = 0; iteration < 100 && !converged; ++iteration) {
    Vector4 gradient = -missing;
    Matrix4 hessian = Matrix4::Zero();
    for (std::size_t n = 0; n < cells; ++n) {
      const double t = d[n].dot(mu);
      gradient += clamp_unit(t) * d[n];
      if ((t > 0.0 && t < 1.0) || iteration == 0) hessian += d[n] * d[n].transpose();
    }
    if (gradient.cwiseAbs().maxCoeff() <= tolerance) {
      converged = true;
      break;
    }
    // Unmatched totals have zero rows: the regularisation keeps the solve defined.
    hessian += (1e-12 * std::max(hessian.trace(), 1e-300)) * Matrix4::Identity();
    const Vector4 step = hessian.ldlt().solve(-gradient);
    const double slope = gradient.dot(step);
    const double value = dual(mu);
    double length = 1.0;
    for (int halving = 0; halving < 60; ++halving, length *= 0.5) {
      if (dual(mu + length * step) <= value + 1e-4 * length * slope) break;
    }
    mu += length * step;
  }
  if (converged_out != nullptr) *converged_out = converged;
  for (std::size_t n = 0; n < cells; ++n) {
    weights[n] = converged ? clamp_unit(d[n].dot(mu)) : (d[n].isZero(0.0) ? 0.0 : 1.0);
  }
  return weights;
}

std::vector<Conserved> mix_to_fvm_budget(const std::vector<Conserved>& sph,
                                         const std::vector<Conserved>& fvm, MatchedTotals matched,
                                         bool* converged) {
  const std::vector<double> weights = budget_mixing_weights(sph, fvm, matched, converged);
  std::vector<Conserved> mixed(sph.size());
  for (std::size_t n = 0; n < sph.size(); ++n) {
    const double w = weights[n];
    mixed[n] = {sph[n].density + w * (fvm[n].density - sph[n].density),
                sph[n].momentum_x + w * (fvm[n].momentum_x - sph[n].momentum_x),
                sph[n].momentum_y + w * (fvm[n].momentum_y - sph[n].momentum_y),
                sph[n].energy + w * (fvm[n].energy - sph[n].energy)};
  }
  std::size_t index = 0;
  for (double Conserved::*q :
       {&Conserved::density, &Conserved::momentum_x, &Conserved::momentum_y, &Conserved::energy}) {
    if (!matched[index++]) continue;
    double rest = 0.0, pool = 0.0;
    for (std::size_t n = 0; n < sph.size(); ++n) {
      rest += fvm[n].*q - mixed[n].*q;
      if (weights[n] > 0.0 && weights[n] < 1.0) pool += std::abs(fvm[n].*q - sph[n].*q);
    }
    if (rest == 0.0 || !(pool > 0.0)) continue;
    for (std::size_t n = 0; n < sph.size(); ++n) {
      if (weights[n] > 0.0 && weights[n] < 1.0) {
        mixed[n].*q += rest * std::abs(fvm[n].*q - sph[n].*q) / pool;
      }
    }
  }
  return mixed;
}

}  // namespace blast::hybrid
