// Bit-for-bit check of the FVM solver across code changes: runs a fixed set of problems (Sod on x
// and y, blasts with each Riemann solver, limiter, boundary kind, with and without flattening and
// viscosity) and either writes their final states or compares them with a file written earlier.
//
//   fvm_bit_check write reference.bin    # with the code before the change
//   fvm_bit_check compare reference.bin  # after it: "identical" or the largest differences
//   fvm_bit_check hllc                   # hllc_flux_row against hllc_flux on random states
//
// The states compared are all four conserved fields of every interior cell, plus the step count
// and the fallback counters. Bit identity holds only for the same compiler and flags
// (-O3 -ffp-contract=off -march=native): keep the reference file next to its build.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "run/fvm_simulation.hpp"
#include "run/run_loop.hpp"
#include "scene/scene.hpp"

// The HLLC row check needs the row solver, which the solver before tuning (the base of
// bit_check.sh) does not have.
#if __has_include("fvm/riemann_rows.hpp")
#define BLAST_HAVE_RIEMANN_ROWS 1
#include "fvm/riemann_rows.hpp"
#include "riemann/hllc.hpp"
#endif

namespace {

using namespace blast;

struct Case {
  std::string name;
  Scene scene;
};

Scene sod(int cells, bool along_x, SlopeLimiter limiter) {  // as tests/fvm/scene_builders.hpp
  Scene s;
  s.name = "sod";
  const double dx = 1.0 / cells;
  s.domain.x_max = along_x ? 1.0 : 4 * dx;
  s.domain.y_max = along_x ? 4 * dx : 1.0;
  s.domain.cell_size = dx;
  s.ambient = {1.0, 0.0, 0.0, 1.0};
  Region right;
  right.shape = RegionShape::half_plane;
  right.point = along_x ? std::array<double, 2>{0.5, 0.0} : std::array<double, 2>{0.0, 0.5};
  right.normal = along_x ? std::array<double, 2>{1.0, 0.0} : std::array<double, 2>{0.0, 1.0};
  right.state = {0.125, 0.0, 0.0, 0.1};
  s.regions.push_back(right);
  s.fvm.limiter = limiter;
  s.time.end_time = 0.2;
  return s;
}

Scene charge(int cells, std::array<double, 2> center, double radius, double pressure,
             double ambient_pressure, double end_time) {
  Scene s;
  s.name = "blast";
  s.domain.cell_size = 1.0 / cells;
  s.ambient = {1.0, 0.0, 0.0, ambient_pressure};
  Region c;
  c.shape = RegionShape::circle;
  c.center = center;
  c.radius = radius;
  c.state = {1.0, 0.0, 0.0, pressure};
  s.regions.push_back(c);
  s.time.end_time = end_time;
  return s;
}

std::vector<Case> cases() {
  std::vector<Case> all;
  all.push_back({"sod-x-mc-128", sod(128, true, SlopeLimiter::mc)});
  all.push_back({"sod-y-mc-128", sod(128, false, SlopeLimiter::mc)});
  all.push_back({"sod-x-mc4-128", sod(128, true, SlopeLimiter::mc_fourth_order)});
  // The benchmark's blast on 64^2, default parameters (HLLC, MC4, flattening, viscosity).
  all.push_back({"blast-64", charge(64, {0.5, 0.5}, 0.1, 1000.0, 0.01, 0.01)});
  {  // off-centre, reflecting walls, exact solver, MC
    Scene s = charge(64, {0.4, 0.55}, 0.12, 100.0, 0.1, 0.03);
    s.domain.boundary = {BoundaryKind::reflect, BoundaryKind::reflect, BoundaryKind::reflect,
                         BoundaryKind::reflect};
    s.fvm.riemann = RiemannSolverKind::exact;
    s.fvm.limiter = SlopeLimiter::mc;
    all.push_back({"blast-64-exact-mc-reflect", s});
  }
  {  // a Sedov-like point blast into p = 1e-5 (tests the positivity fallbacks)
    Scene s = charge(64, {0.5, 0.5}, 0.02, 1.0, 1e-5, 0.02);
    s.regions[0].energy = 1.0;
    s.regions[0].state.pressure = (s.gamma - 1.0) / (M_PI * 0.02 * 0.02);
    all.push_back({"sedov-64", s});
  }
  {  // moving gas, periodic, non-square, no flattening, no viscosity
    Scene s = charge(48, {0.3, 0.6}, 0.15, 10.0, 1.0, 0.1);
    s.domain.x_max = 1.25;
    s.ambient.velocity_x = 1.0;
    s.ambient.velocity_y = -0.5;
    s.domain.boundary = {BoundaryKind::periodic, BoundaryKind::periodic, BoundaryKind::periodic,
                         BoundaryKind::periodic};
    s.fvm.flattening = false;
    s.fvm.artificial_viscosity = 0.0;
    all.push_back({"moving-periodic-plain", s});
  }
  {  // the smooth-wave test's set-up (periodic, moving, default flattening and viscosity)
    Scene s = charge(48, {0.5, 0.5}, 0.0, 1.0, 1.0, 0.25);
    s.regions.clear();
    s.ambient = {1.0, 1.0, 1.0, 1.0};
    s.domain.boundary = {BoundaryKind::periodic, BoundaryKind::periodic, BoundaryKind::periodic,
                         BoundaryKind::periodic};
    all.push_back({"smooth-wave-48", s});
  }
  {  // Toro's test 2 (Einfeldt's 1-2-3) on a tilted interface: a near-vacuum, fallbacks
    Scene s = charge(64, {0.5, 0.5}, 0.0, 0.4, 0.4, 0.03);
    Region& right = s.regions[0];
    right.shape = RegionShape::half_plane;
    right.point = {0.5, 0.5};
    right.normal = {0.8, 0.6};
    s.ambient.velocity_x = -2.0 * 0.8;
    s.ambient.velocity_y = -2.0 * 0.6;
    right.state.velocity_x = 2.0 * 0.8;
    right.state.velocity_y = 2.0 * 0.6;
    all.push_back({"near-vacuum-fallbacks", s});
  }
  {  // wider than one tile (1024 columns): a blast on the edge between two column tiles
    Scene s = charge(48, {520.0 / 48.0, 0.5}, 0.15, 100.0, 0.1, 0.01);
    s.domain.x_max = 1040.0 / 48.0;
    all.push_back({"two-column-tiles-blast", s});
  }
  {  // more ghost cells than the scheme needs
    Scene s = all[all.size() - 2].scene;
    s.fvm.ghost_cells = 5;
    all.push_back({"near-vacuum-5-ghosts", s});
  }
  return all;
}

/// The final state of a case, flattened: conserved fields of the interior, then the counters.
std::vector<double> run_case(const Case& c) {
  Scene scene = c.scene;
  scene.output.progress = false;
  FvmSimulation simulation(scene);
  if (c.name.rfind("smooth-wave", 0) == 0) {  // rho = 1 + 0.2 sin(2 pi (x + y)), u = v = 1, p = 1
    const GridGeometry& g = simulation.solver().geometry();
    ConservedFields& u = simulation.solver().conserved();
    for (int j = 0; j < g.ny; ++j) {
      for (int i = 0; i < g.nx; ++i) {
        const double rho = 1.0 + 0.2 * std::sin(2.0 * M_PI * (g.x_center(i) + g.y_center(j)));
        const auto k = g.index(i, j);
        u.density[k] = rho;
        u.momentum_x[k] = u.momentum_y[k] = rho;
        u.energy[k] = 1.0 / (scene.gamma - 1.0) + rho;
      }
    }
  }
  const RunSummary summary = run_simulation(scene, simulation, {});
  if (!summary.outcome.completed) std::cerr << c.name << ": run did not complete\n";
  const CtuSolver& solver = simulation.solver();
  const GridGeometry& g = solver.geometry();
  const ConservedFields& u = solver.conserved();
  std::vector<double> out;
  for (const CellField* f : {&u.density, &u.momentum_x, &u.momentum_y, &u.energy}) {
    for (int j = 0; j < g.ny; ++j) {
      for (int i = 0; i < g.nx; ++i) out.push_back((*f)[g.index(i, j)]);
    }
  }
  out.push_back(static_cast<double>(summary.steps));
  out.push_back(static_cast<double>(solver.fallbacks().traced_face_states));
  out.push_back(static_cast<double>(solver.fallbacks().transverse_corrections));
  return out;
}

std::uint64_t fnv1a(const std::vector<double>& values) {
  std::uint64_t h = 1469598103934665603ull;
  for (double v : values) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    for (int b = 0; b < 8; ++b) h = (h ^ ((bits >> (8 * b)) & 0xff)) * 1099511628211ull;
  }
  return h;
}

#ifdef BLAST_HAVE_RIEMANN_ROWS
/// Random face states for the HLLC check: every kind of face a sweep meets, and worse.
RiemannState random_state(std::mt19937_64& rng, const RiemannState& other) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto log_uniform = [&](double lo, double hi) { return lo * std::pow(hi / lo, unit(rng)); };
  const double kind = unit(rng);
  if (kind < 0.1) return other;  // equal states
  if (kind < 0.4) {              // a small jump, the common case
    auto near = [&](double x) { return x * (1.0 + 0.2 * (unit(rng) - 0.5)); };
    return {near(other.density), other.normal_velocity + 0.1 * (unit(rng) - 0.5),
            other.tangential_velocity, near(other.pressure)};
  }
  if (kind < 0.5) {  // pressure ratio at the PVRS limit of 2
    return {other.density, other.normal_velocity, -other.tangential_velocity,
            other.pressure * (unit(rng) < 0.5 ? 2.0 : 0.5)};
  }
  if (kind < 0.55) {  // vacuum-ish or non-physical
    const double values[] = {0.0, -1e-3, 1e-300, std::nan("")};
    return {values[rng() % 4], 0.0, 0.0, values[rng() % 4]};
  }
  return {log_uniform(1e-4, 1e2), 20.0 * (unit(rng) - 0.5), 4.0 * (unit(rng) - 0.5),
          log_uniform(1e-8, 1e4)};
}

/// hllc_flux_row must give hllc_flux's bits on every face; returns the number that differ.
int check_hllc_rows(std::size_t faces) {
  std::mt19937_64 rng(20261213);
  std::vector<double> l[4], r[4], f[4];
  for (int v = 0; v < 4; ++v) {
    l[v].resize(faces);
    r[v].resize(faces);
    f[v].resize(faces);
  }
  std::vector<RiemannState> lefts, rights;
  for (std::size_t k = 0; k < faces; ++k) {
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const RiemannState base{std::pow(10.0, 4.0 * unit(rng) - 2.0), 4.0 * (unit(rng) - 0.5),
                            2.0 * (unit(rng) - 0.5), std::pow(10.0, 8.0 * unit(rng) - 5.0)};
    const bool swap = unit(rng) < 0.5;
    const RiemannState other = random_state(rng, base);
    lefts.push_back(swap ? other : base);
    rights.push_back(swap ? base : other);
  }
  for (std::size_t k = 0; k < faces; ++k) {
    l[0][k] = lefts[k].density, l[1][k] = lefts[k].normal_velocity;
    l[2][k] = lefts[k].tangential_velocity, l[3][k] = lefts[k].pressure;
    r[0][k] = rights[k].density, r[1][k] = rights[k].normal_velocity;
    r[2][k] = rights[k].tangential_velocity, r[3][k] = rights[k].pressure;
  }
  const double gamma = 1.4;
  const FaceStateRow left{l[0].data(), l[1].data(), l[2].data(), l[3].data()};
  const FaceStateRow right{r[0].data(), r[1].data(), r[2].data(), r[3].data()};
  hllc_flux_row(left, right, 0, static_cast<int>(faces), gamma,
                FaceFluxRow{f[0].data(), f[1].data(), f[2].data(), f[3].data()});
  int differing = 0;
  for (std::size_t k = 0; k < faces; ++k) {
    const RiemannFlux expected = hllc_flux(lefts[k], rights[k], gamma);
    const double e[4] = {expected.mass, expected.normal_momentum, expected.tangential_momentum,
                         expected.energy};
    bool same = true;
    for (int v = 0; v < 4; ++v) same = same && std::memcmp(&e[v], &f[v][k], sizeof(double)) == 0;
    if (!same && differing++ < 5) {
      std::printf("  face %zu: L (%a %a %a %a) R (%a %a %a %a): mass %a vs %a\n", k,
                  lefts[k].density, lefts[k].normal_velocity, lefts[k].tangential_velocity,
                  lefts[k].pressure, rights[k].density, rights[k].normal_velocity,
                  rights[k].tangential_velocity, rights[k].pressure, f[0][k], e[0]);
    }
  }
  std::printf("hllc_flux_row vs hllc_flux on %zu random faces: %s (%d differ)\n", faces,
              differing == 0 ? "identical" : "DIFFERENT", differing);
  return differing;
}

#endif  // BLAST_HAVE_RIEMANN_ROWS

}  // namespace

int main(int argc, char** argv) {
#ifdef BLAST_HAVE_RIEMANN_ROWS
  if (argc == 2 && std::string(argv[1]) == "hllc") return check_hllc_rows(1000000) == 0 ? 0 : 1;
#endif
  if (argc != 3 || (std::string(argv[1]) != "write" && std::string(argv[1]) != "compare")) {
    std::cerr << "usage: fvm_bit_check write|compare FILE, or fvm_bit_check hllc\n";
    return 2;
  }
  const bool write = std::string(argv[1]) == "write";
  std::fstream file(argv[2], write ? std::ios::out | std::ios::binary | std::ios::trunc
                                   : std::ios::in | std::ios::binary);
  if (!file) {
    std::cerr << "cannot open " << argv[2] << "\n";
    return 2;
  }
  int differing = 0;
  for (const Case& c : cases()) {
    const std::vector<double> result = run_case(c);
    const std::uint64_t n = result.size();
    const std::size_t counters = 3;
    std::printf("%-28s %6zu cells  steps %4.0f  fallbacks %4.0f %4.0f  hash %016llx",
                c.name.c_str(), (n - counters) / 4, result[n - 3], result[n - 2], result[n - 1],
                static_cast<unsigned long long>(fnv1a(result)));
    if (write) {
      file.write(reinterpret_cast<const char*>(&n), sizeof n);
      file.write(reinterpret_cast<const char*>(result.data()),
                 static_cast<std::streamsize>(n * sizeof(double)));
      std::printf("\n");
      continue;
    }
    std::uint64_t stored_n = 0;
    file.read(reinterpret_cast<char*>(&stored_n), sizeof stored_n);
    std::vector<double> stored(stored_n);
    file.read(reinterpret_cast<char*>(stored.data()),
              static_cast<std::streamsize>(stored_n * sizeof(double)));
    if (!file || stored_n != n) {
      std::printf("  MISSING or different size\n");
      ++differing;
      continue;
    }
    double max_relative = 0.0;
    std::size_t cells_differing = 0;
    for (std::size_t k = 0; k < n; ++k) {
      if (std::memcmp(&result[k], &stored[k], sizeof(double)) == 0) continue;
      ++cells_differing;
      const double scale = std::max(std::abs(stored[k]), 1e-300);
      max_relative = std::max(max_relative, std::abs(result[k] - stored[k]) / scale);
    }
    // Per field (rho, rho u, rho v, E): the largest difference relative to the field's largest
    // magnitude, which a value near zero (a momentum on a symmetry line) does not blow up.
    const std::size_t cells = (n - counters) / 4;
    double field_relative[4] = {};
    for (int v = 0; v < 4; ++v) {
      double largest = 1e-300, largest_difference = 0.0;
      for (std::size_t k = v * cells; k < (v + 1) * cells; ++k) {
        largest = std::max(largest, std::abs(stored[k]));
        largest_difference = std::max(largest_difference, std::abs(result[k] - stored[k]));
      }
      field_relative[v] = largest_difference / largest;
    }
    if (cells_differing == 0) {
      std::printf("  identical\n");
    } else {
      ++differing;
      std::printf(
          "  DIFFERS in %zu values, max relative difference %.3e, relative to the field's "
          "largest (rho, mx, my, E) %.1e %.1e %.1e %.1e\n",
          cells_differing, max_relative, field_relative[0], field_relative[1], field_relative[2],
          field_relative[3]);
    }
  }
  return differing == 0 ? 0 : 1;
}
