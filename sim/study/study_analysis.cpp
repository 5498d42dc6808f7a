// See study_analysis.hpp.
#include "study/study_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace blast {

std::optional<ConvergenceFit> fit_convergence(const std::vector<double>& resolution,
                                              const std::vector<double>& error) {
  std::vector<double> x, y;
  for (std::size_t k = 0; k < resolution.size() && k < error.size(); ++k) {
    const double dx = resolution[k], e = error[k];
    if (!(dx > 0.0) || !(e > 0.0) || !std::isfinite(dx) || !std::isfinite(e)) continue;
    x.push_back(std::log(dx));
    y.push_back(std::log(e));
  }
  if (x.size() < 2) return std::nullopt;
  const double n = static_cast<double>(x.size());
  const double mx = std::accumulate(x.begin(), x.end(), 0.0) / n;
  const double my = std::accumulate(y.begin(), y.end(), 0.0) / n;
  double sxx = 0.0, sxy = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    sxx += (x[k] - mx) * (x[k] - mx);
    sxy += (x[k] - mx) * (y[k] - my);
  }
  if (!(sxx > 0.0)) return std::nullopt;  // one resolution only
  ConvergenceFit fit;
  fit.order = sxy / sxx;
  fit.constant = std::exp(my - fit.order * mx);
  fit.points = x.size();
  return fit;
}

std::vector<std::size_t> pareto_front(const std::vector<double>& cost,
                                      const std::vector<double>& error) {
  std::vector<std::size_t> order;
  for (std::size_t k = 0; k < cost.size() && k < error.size(); ++k) {
    if (std::isfinite(cost[k]) && std::isfinite(error[k])) order.push_back(k);
  }
  // By cost, ties by error: then a point is on the front exactly when its error is below that
  // of every point before it.
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return cost[a] < cost[b] || (cost[a] == cost[b] && error[a] < error[b]);
  });
  std::vector<std::size_t> front;
  double best = INFINITY;
  for (std::size_t k : order) {
    if (error[k] < best) {
      front.push_back(k);
      best = error[k];
    }
  }
  return front;
}

}  // namespace blast
