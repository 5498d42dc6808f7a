// What a study concludes from its points: the measured order of convergence of each method
// (least-squares slope of log error against log resolution) and the Pareto front of error
// against wall time (the points no other point beats in both).
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

namespace blast {

struct ConvergenceFit {
  double order = 0.0;      ///< p of error ~ C dx^p (positive: the error falls as dx falls)
  double constant = 0.0;   ///< C
  std::size_t points = 0;  ///< points in the fit
};

/// The fit through (resolution, error) pairs with both positive and finite; nullopt with fewer
/// than two distinct resolutions.
[[nodiscard]] std::optional<ConvergenceFit> fit_convergence(const std::vector<double>& resolution,
                                                            const std::vector<double>& error);

/// Indices of the points on the Pareto front of (cost, error), both to be small, in order of
/// increasing cost: a point is on it when no other point has cost <= and error <= with one of
/// them strictly smaller. Points with a non-finite cost or error are never on it.
[[nodiscard]] std::vector<std::size_t> pareto_front(const std::vector<double>& cost,
                                                    const std::vector<double>& error);

}  // namespace blast
