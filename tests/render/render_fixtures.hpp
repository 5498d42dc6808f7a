// Grids and particle sets built in code for the renderer tests: known values at known places.
#pragma once

#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "eos/ideal_gas.hpp"
#include "fvm/grid.hpp"
#include "run/simulation.hpp"
#include "scene/render_controls.hpp"
#include "scene/scene.hpp"

namespace blast::testing {

/// A grid of nx x ny cells over [x0, x0 + nx dx] x [y0, y0 + ny dy], gas at rest with
/// density value(i, j) and pressure 1 (ghosts copy the nearest interior cell).
struct TestGrid {
  GridGeometry geometry;
  ConservedFields conserved;
  std::vector<std::int8_t> region;
  IdealGas gas{1.4};

  TestGrid(int nx, int ny, double dx, const std::function<double(int, int)>& density,
           double x0 = 0.0, double y0 = 0.0) {
    geometry.nx = nx;
    geometry.ny = ny;
    geometry.dx = geometry.dy = dx;
    geometry.x_min = x0;
    geometry.y_min = y0;
    conserved.resize(geometry.size());
    const int ng = geometry.ghost_cells;
    for (int j = -ng; j < ny + ng; ++j) {
      for (int i = -ng; i < nx + ng; ++i) {
        const int ci = std::clamp(i, 0, nx - 1), cj = std::clamp(j, 0, ny - 1);
        const std::size_t k = geometry.index(i, j);
        conserved.density[k] = density(ci, cj);
        conserved.energy[k] = 1.0 / (gas.gamma - 1.0);
      }
    }
  }
  [[nodiscard]] GridView view() const {
    return {&geometry, &conserved, region.empty() ? nullptr : &region};
  }
};

/// Particles as struct of arrays, with a ParticleView of them.
struct TestParticles {
  std::vector<std::int64_t> id;
  std::vector<double> x, y, vx, vy, rho, p, e, m, h;
  std::vector<std::int8_t> region;

  void add(double px, double py, double mass, double density, double smoothing,
           ParticleRegion r = ParticleRegion::active) {
    id.push_back(static_cast<std::int64_t>(id.size()));
    x.push_back(px);
    y.push_back(py);
    vx.push_back(0.0);
    vy.push_back(0.0);
    rho.push_back(density);
    p.push_back(1.0);
    e.push_back(1.0 / (0.4 * density));
    m.push_back(mass);
    h.push_back(smoothing);
    region.push_back(static_cast<std::int8_t>(r));
  }
  [[nodiscard]] ParticleView view() const {
    return {x.size(),   id.data(), x.data(), y.data(), vx.data(), vy.data(),
            rho.data(), p.data(),  e.data(), m.data(), h.data(),  region.data()};
  }
};

/// Plain frames for pixel tests: no title, no colour bar, so the plot fills the image.
inline RenderControls plain_frame(int width, int height) {
  RenderControls c;
  c.frames = true;
  c.width = width;
  c.height = height;
  c.title = false;
  c.colour_bar = false;
  return c;
}

/// A fresh empty folder under the system's temporary folder, named with the process id so that
/// tests running side by side (ctest -j, two build trees) never share one.
inline std::filesystem::path fresh_folder(const std::string& name) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("blast-render-test-" + std::to_string(::getpid()) + "-" + name);
  std::filesystem::remove_all(path);
  std::filesystem::create_directories(path);
  return path;
}

}  // namespace blast::testing
