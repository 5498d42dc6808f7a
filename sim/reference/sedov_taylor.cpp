// See sedov_taylor.hpp.
//
// Derivation (nu = 2 for cylinders, R = A t^delta with delta = 1/2, so R'' = (delta - 1) R'/t).
// With v = R' U(xi), rho = rho0 Omega(xi), p = rho0 R'^2 P(xi), xi = r / R, and the Euler
// equations in nu-dimensional radial symmetry, dividing by the common factors gives
//   continuity:  Omega U' + (U - xi) Omega'                    = -(nu - 1) Omega U / xi
//   momentum:    (U - xi) U' + P' / Omega                      = -((delta - 1) / delta) U
//   entropy:     -gamma (U - xi) Omega' / Omega + (U - xi) P' / P = -2 (delta - 1) / delta
// a linear system for (U', Omega', P') at each xi. Strong-shock (Rankine-Hugoniot) values at
// xi = 1: U = 2/(gamma+1), Omega = (gamma+1)/(gamma-1), P = 2/(gamma+1).
#include "reference/sedov_taylor.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace blast {
namespace {

constexpr double kDimensions = 2.0;  // cylindrical
constexpr double kDelta = 2.0 / (kDimensions + 2.0);

struct Profile {
  double velocity, density, pressure;  // U, Omega, P
};

Profile derivative(const Profile& s, double xi, double gamma) {
  const double relative = s.velocity - xi;
  Eigen::Matrix3d m;
  m << s.density, relative, 0.0,                                  //
      relative, 0.0, 1.0 / s.density,                             //
      0.0, -gamma * relative / s.density, relative / s.pressure;  //
  const Eigen::Vector3d rhs(-(kDimensions - 1.0) * s.density * s.velocity / xi,
                            -((kDelta - 1.0) / kDelta) * s.velocity,
                            -2.0 * (kDelta - 1.0) / kDelta);
  const Eigen::Vector3d d = m.partialPivLu().solve(rhs);
  return {d[0], d[1], d[2]};
}

Profile add(const Profile& a, const Profile& d, double h) {
  return {a.velocity + h * d.velocity, a.density + h * d.density, a.pressure + h * d.pressure};
}

}  // namespace

SedovTaylorSolution::SedovTaylorSolution(double gamma, double energy_per_length,
                                         double ambient_density, double ambient_pressure)
    : gamma_(gamma),
      energy_(energy_per_length),
      density_(ambient_density),
      ambient_pressure_(ambient_pressure) {
  // RK4 from the shock inwards in equal steps of xi; the profile is smooth on (0, 1], and the
  // density falls to 0 at the centre, where the integration stops a few steps short.
  const int steps = 20000;
  const double h = -1.0 / steps;
  Profile s{2.0 / (gamma + 1.0), (gamma + 1.0) / (gamma - 1.0), 2.0 / (gamma + 1.0)};
  double xi = 1.0;
  double integral = 0.0;  // int xi (Omega U^2 / 2 + P / (gamma - 1)) dxi, trapezoidal
  auto integrand = [&](const Profile& p, double x) {
    return x * (0.5 * p.density * p.velocity * p.velocity + p.pressure / (gamma - 1.0));
  };
  for (int n = 0; n < steps - 2; ++n) {
    xi_.push_back(xi);
    velocity_.push_back(s.velocity);
    density_ratio_.push_back(s.density);
    pressure_.push_back(s.pressure);
    const Profile k1 = derivative(s, xi, gamma);
    const Profile k2 = derivative(add(s, k1, 0.5 * h), xi + 0.5 * h, gamma);
    const Profile k3 = derivative(add(s, k2, 0.5 * h), xi + 0.5 * h, gamma);
    const Profile k4 = derivative(add(s, k3, h), xi + h, gamma);
    Profile next{
        s.velocity + h / 6.0 * (k1.velocity + 2 * k2.velocity + 2 * k3.velocity + k4.velocity),
        s.density + h / 6.0 * (k1.density + 2 * k2.density + 2 * k3.density + k4.density),
        s.pressure + h / 6.0 * (k1.pressure + 2 * k2.pressure + 2 * k3.pressure + k4.pressure)};
    next.density = std::max(next.density, 0.0);
    integral += 0.5 * (-h) * (integrand(s, xi) + integrand(next, xi + h));
    s = next;
    xi += h;
  }
  // The last sliver [0, xi]: the integrand vanishes like xi at the centre.
  integral += 0.5 * xi * integrand(s, xi);
  alpha_ = 0.5 * std::numbers::pi * integral;
}

double SedovTaylorSolution::shock_radius(double time) const {
  return std::pow(energy_ * time * time / (alpha_ * density_), 0.25);
}

Primitive SedovTaylorSolution::at_radius(double r, double time) const {
  const double radius = shock_radius(time);
  if (r >= radius) return {density_, 0.0, 0.0, ambient_pressure_};
  const double shock_speed = kDelta * radius / time;
  const double xi = r / radius;
  // xi_ decreases from 1; find the bracketing samples.
  const auto it = std::lower_bound(xi_.begin(), xi_.end(), xi, std::greater<double>());
  std::size_t k = static_cast<std::size_t>(std::distance(xi_.begin(), it));
  k = std::clamp<std::size_t>(k, 1, xi_.size() - 1);
  const double t = (xi_[k - 1] - xi) / (xi_[k - 1] - xi_[k]);
  auto lerp = [&](const std::vector<double>& f) { return f[k - 1] + t * (f[k] - f[k - 1]); };
  return {density_ * lerp(density_ratio_), shock_speed * lerp(velocity_), 0.0,
          ambient_pressure_ + density_ * shock_speed * shock_speed * lerp(pressure_)};
}

double sedov_cylindrical_alpha(double gamma) {
  return SedovTaylorSolution(gamma, 1.0, 1.0).alpha();
}

double sedov_taylor_radius(double energy_per_length, double ambient_density, double time,
                           double gamma) {
  return SedovTaylorSolution(gamma, energy_per_length, ambient_density).shock_radius(time);
}

}  // namespace blast
