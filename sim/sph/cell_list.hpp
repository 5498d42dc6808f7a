// Cell-linked list for the neighbour search: particles binned into square cells of side
// `radius / reach` over their bounding box (a counting sort, so "linked list" is a sorted index
// array plus the start of each cell). Every point within `radius` of a particle lies in the
// (2 reach + 1)^2 cells around its own; since the cells are stored row-major, the cells of one
// row of that block are one contiguous range of the sorted arrays, so a query is 2 reach + 1
// contiguous scans, which vectorise. reach = 2 scans 25 cells of (R/2)^2, 30% fewer candidates
// than 9 cells of R^2.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace blast::sph {

class CellList {
 public:
  /// Bins points (x[k], y[k]), k < n, for queries of radius up to `radius`.
  void build(const double* x, const double* y, std::size_t n, double radius, int reach = 2);

  [[nodiscard]] std::size_t size() const { return order_.size(); }
  /// Index of the k-th point in cell order.
  [[nodiscard]] const std::vector<std::uint32_t>& order() const { return order_; }
  /// Coordinates in cell order (sorted copies, for contiguous scans).
  [[nodiscard]] const std::vector<double>& sorted_x() const { return sorted_x_; }
  [[nodiscard]] const std::vector<double>& sorted_y() const { return sorted_y_; }
  [[nodiscard]] double radius() const { return radius_; }

  /// Calls scan(begin, end) for each contiguous range of sorted indices whose cells may hold
  /// points within `radius` of (px, py). Every such point is in exactly one range.
  template <class Scan>
  void for_each_range(double px, double py, Scan&& scan) const {
    const int cx = cell_coordinate(px, x0_, nx_);
    const int cy = cell_coordinate(py, y0_, ny_);
    const int x_first = cx - reach_ < 0 ? 0 : cx - reach_;
    const int x_last = cx + reach_ >= nx_ ? nx_ - 1 : cx + reach_;
    const int y_first = cy - reach_ < 0 ? 0 : cy - reach_;
    const int y_last = cy + reach_ >= ny_ ? ny_ - 1 : cy + reach_;
    for (int row = y_first; row <= y_last; ++row) {
      const std::size_t base = static_cast<std::size_t>(row) * static_cast<std::size_t>(nx_);
      const std::uint32_t begin = cell_start_[base + static_cast<std::size_t>(x_first)];
      const std::uint32_t end = cell_start_[base + static_cast<std::size_t>(x_last) + 1];
      if (begin < end) scan(begin, end);
    }
  }

 private:
  [[nodiscard]] int cell_coordinate(double p, double origin, int cells) const {
    const double c = std::floor((p - origin) * inv_cell_);
    return c < 0.0 ? 0 : c >= cells ? cells - 1 : static_cast<int>(c);
  }

  double radius_ = 0.0, x0_ = 0.0, y0_ = 0.0, inv_cell_ = 1.0;
  int nx_ = 1, ny_ = 1, reach_ = 1;
  std::vector<std::uint32_t> cell_start_;  ///< nx * ny + 1 entries
  std::vector<std::uint32_t> order_;
  std::vector<double> sorted_x_, sorted_y_;
};

}  // namespace blast::sph
