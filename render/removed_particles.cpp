// See removed_particles.hpp.
#include "render/removed_particles.hpp"

#include <algorithm>
#include <numeric>

namespace blast::render {

const RemovedParticles& RemovalTracker::update(const ParticleView* p) {
  const std::size_t n = p && p->id ? p->count : 0;
  std::vector<std::int64_t> ids(n);
  std::vector<double> x(n), y(n);
  if (n > 0 && std::is_sorted(p->id, p->id + n)) {
    std::copy(p->id, p->id + n, ids.begin());
    std::copy(p->position_x, p->position_x + n, x.begin());
    std::copy(p->position_y, p->position_y + n, y.begin());
  } else if (n > 0) {
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(),
              [p](std::size_t a, std::size_t b) { return p->id[a] < p->id[b]; });
    for (std::size_t k = 0; k < n; ++k) {
      ids[k] = p->id[order[k]];
      x[k] = p->position_x[order[k]];
      y[k] = p->position_y[order[k]];
    }
  }
  removed_.x.clear();
  removed_.y.clear();
  std::size_t now = 0;
  for (std::size_t before = 0; before < ids_.size(); ++before) {
    while (now < n && ids[now] < ids_[before]) ++now;
    if (now < n && ids[now] == ids_[before]) continue;
    removed_.x.push_back(x_[before]);
    removed_.y.push_back(y_[before]);
  }
  ids_ = std::move(ids);
  x_ = std::move(x);
  y_ = std::move(y);
  return removed_;
}

}  // namespace blast::render
