// Cell-linked list for the neighbour search: particles binned into square cells over their
// bounding box (a counting sort, so "linked list" is a sorted index array plus the start of
// each cell). A query of radius R around a point visits the cells that the square of side 2R
// around it touches; since cells are stored row-major, the cells of one row of that block are one
// contiguous range of the sorted arrays, so a query is a few contiguous scans, which vectorise.
// The radius varies per query: with smoothing lengths that differ by 4x (the shell of a blast,
// Noh's compressed core) and more (the rarefied core of a blast), one cell size for the largest
// h would make the dense regions scan hundreds of needless candidates.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace blast::sph {

/// The block of cells touched by a query: columns x_first..x_last, rows y_first..y_last.
struct CellBlock {
  int x_first = 0, x_last = -1, y_first = 0, y_last = -1;
};

class CellList {
 public:
  /// Bins points (x[k], y[k]), k < n, into cells of side `cell_size` (coarser if the bounding
  /// box would need more than 4 n + 1024 cells, e.g. for a stray particle far away).
  void build(const double* x, const double* y, std::size_t n, double cell_size);

  [[nodiscard]] std::size_t size() const { return order_.size(); }
  [[nodiscard]] std::size_t cell_count() const { return cell_start_.size() - 1; }
  /// Index of the k-th point in cell order.
  [[nodiscard]] const std::vector<std::uint32_t>& order() const { return order_; }
  /// Coordinates in cell order (sorted copies, for contiguous scans).
  [[nodiscard]] const std::vector<double>& sorted_x() const { return sorted_x_; }
  [[nodiscard]] const std::vector<double>& sorted_y() const { return sorted_y_; }
  /// Cell of the k-th point in cell order.
  [[nodiscard]] std::uint32_t cell_of_sorted(std::size_t k) const { return sorted_cell_[k]; }
  [[nodiscard]] int columns() const { return nx_; }

  /// The cells within `radius` of (px, py) in x and in y.
  [[nodiscard]] CellBlock block(double px, double py, double radius) const {
    return {cell_coordinate(px - radius, x0_, nx_), cell_coordinate(px + radius, x0_, nx_),
            cell_coordinate(py - radius, y0_, ny_), cell_coordinate(py + radius, y0_, ny_)};
  }

  /// Calls scan(begin, end) for each row of `b`: the contiguous range of sorted indices of the
  /// row's cells x_first..x_last.
  template <class Scan>
  void for_each_range(const CellBlock& b, Scan&& scan) const {
    for (int row = b.y_first; row <= b.y_last; ++row) {
      const std::size_t base = static_cast<std::size_t>(row) * static_cast<std::size_t>(nx_);
      const std::uint32_t begin = cell_start_[base + static_cast<std::size_t>(b.x_first)];
      const std::uint32_t end = cell_start_[base + static_cast<std::size_t>(b.x_last) + 1];
      if (begin < end) scan(begin, end);
    }
  }

  /// Every point within `radius` of (px, py) lies in exactly one of the scanned ranges.
  template <class Scan>
  void for_each_range(double px, double py, double radius, Scan&& scan) const {
    for_each_range(block(px, py, radius), scan);
  }

  /// As for_each_range(px, py, radius, scan), but each row's range is cut to the columns that
  /// the disc of `radius` reaches within that row (the row's nearest edge to py bounds |dy|), so
  /// the scans hug the disc: for a radius of four cells, about a fifth fewer candidates than the
  /// square. Every point within `radius` still lies in exactly one scanned range.
  template <class Scan>
  void for_each_range_in_disc(double px, double py, double radius, Scan&& scan) const {
    const CellBlock b = block(px, py, radius);
    const double cell = 1.0 / inv_cell_;
    // A point binned by a rounded floor() may sit a hair outside its row: a margin keeps it.
    const double margin = 1e-9 * cell;
    const double radius2 = radius * radius;
    for (int row = b.y_first; row <= b.y_last; ++row) {
      const double low = y0_ + row * cell, high = low + cell;
      const double dy = std::max(0.0, std::max(low - py, py - high) - margin);
      const double reach = std::sqrt(std::max(0.0, radius2 - dy * dy));
      const int x_first = cell_coordinate(px - reach, x0_, nx_);
      const int x_last = cell_coordinate(px + reach, x0_, nx_);
      const std::size_t base = static_cast<std::size_t>(row) * static_cast<std::size_t>(nx_);
      const std::uint32_t begin = cell_start_[base + static_cast<std::size_t>(x_first)];
      const std::uint32_t end = cell_start_[base + static_cast<std::size_t>(x_last) + 1];
      if (begin < end) scan(begin, end);
    }
  }

  /// The largest of per-cell values (indexed by cell) over a block.
  [[nodiscard]] double block_max(const std::vector<double>& per_cell, const CellBlock& b) const {
    double largest = 0.0;
    for (int row = b.y_first; row <= b.y_last; ++row) {
      const std::size_t base = static_cast<std::size_t>(row) * static_cast<std::size_t>(nx_);
      for (int col = b.x_first; col <= b.x_last; ++col) {
        const double v = per_cell[base + static_cast<std::size_t>(col)];
        largest = v > largest ? v : largest;
      }
    }
    return largest;
  }

 private:
  [[nodiscard]] int cell_coordinate(double p, double origin, int cells) const {
    const double c = std::floor((p - origin) * inv_cell_);
    return c < 0.0 ? 0 : c >= cells ? cells - 1 : static_cast<int>(c);
  }

  double x0_ = 0.0, y0_ = 0.0, inv_cell_ = 1.0;
  int nx_ = 1, ny_ = 1;
  std::vector<std::uint32_t> cell_start_{0, 0};  ///< nx * ny + 1 entries
  std::vector<std::uint32_t> order_;
  std::vector<std::uint32_t> sorted_cell_;
  std::vector<double> sorted_x_, sorted_y_;
  std::vector<std::uint32_t> cell_of_, next_;  ///< build()'s work arrays, kept for the next build
};

}  // namespace blast::sph
