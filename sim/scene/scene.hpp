// The typed scene model: everything a run needs to know, parsed and validated from a TOML scene
// file by scene/scene_parser. Physics modules read these structs; nothing reads TOML directly.
// Units are SI for the paper's blasts and dimensionless for the textbook problems: the code does
// not care, as long as a scene is consistent.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "riemann/riemann_types.hpp"
#include "scene/render_controls.hpp"
#include "domain/growth_params.hpp"
#include "hybrid/hybrid_params.hpp"
#include "sph/sph_params.hpp"
#include "timestep/timestep_params.hpp"

namespace blast {

enum class BoundaryKind { outflow, reflect, periodic };

/// Order of the boundary sides in Domain::boundary.
enum class Side { x_low = 0, x_high = 1, y_low = 2, y_high = 3 };

/// none: the whole domain is simulated; quadrant: only x >= cx, y >= cy of a blast centred in
/// the domain, with reflecting walls on the mirror planes (domain/symmetry.hpp).
enum class DomainSymmetry { none, quadrant };

struct Domain {
  double x_min = 0.0, x_max = 1.0, y_min = 0.0, y_max = 1.0;
  double cell_size = 0.01;  ///< square cells; nx = (x_max - x_min) / cell_size, rounded
  std::array<BoundaryKind, 4> boundary{BoundaryKind::outflow, BoundaryKind::outflow,
                                       BoundaryKind::outflow, BoundaryKind::outflow};
  DomainSymmetry symmetry = DomainSymmetry::none;
  [[nodiscard]] int cells_x() const;
  [[nodiscard]] int cells_y() const;
  friend bool operator==(const Domain&, const Domain&) = default;
};

/// A uniform gas state, as given in a scene.
struct GasState {
  double density = 1.0;
  double velocity_x = 0.0;
  double velocity_y = 0.0;
  double pressure = 1.0;
  friend bool operator==(const GasState&, const GasState&) = default;
};

enum class RegionShape { half_plane, box, circle };

/// One region of the initial state; later regions override earlier ones where they overlap.
struct Region {
  RegionShape shape = RegionShape::box;
  GasState state;
  // half-plane: the points with (x - point) . normal > 0; the parser normalises `normal`
  std::array<double, 2> point{0.0, 0.0};
  std::array<double, 2> normal{1.0, 0.0};
  // box: [x0, x1] x [y0, y1]
  std::array<double, 4> box{0.0, 0.0, 0.0, 0.0};
  // circle ("charge"): centre and radius
  std::array<double, 2> center{0.0, 0.0};
  double radius = 0.0;
  /// If set, the region's pressure is (gamma - 1) energy / area, so that the total internal
  /// energy of the region (per unit length) is `energy` (point-blast set-ups). The parser then
  /// also sets state.pressure = (gamma - 1) energy / (pi radius^2). Circles only.
  std::optional<double> energy;
  /// Cells cut by the region's edge are sub-sampled subsamples x subsamples (area weighting).
  int subsamples = 8;
  friend bool operator==(const Region&, const Region&) = default;
};

enum class SlopeLimiter { mc, mc_fourth_order };

struct FvmParams {
  RiemannSolverKind riemann = RiemannSolverKind::hllc;
  SlopeLimiter limiter = SlopeLimiter::mc_fourth_order;
  double cfl = 0.8;
  bool flattening = true;
  double flattening_z0 = 0.75, flattening_z1 = 0.85, flattening_delta = 0.33;
  double artificial_viscosity = 0.1;  ///< cvisc of Colella & Woodward (1984), 0 switches it off
  double first_step_factor = 0.01;    ///< the first dt is this fraction of the CFL dt
  double max_dt_growth = 2.0;         ///< dt may grow at most by this factor per step
  int ghost_cells = 4;
  friend bool operator==(const FvmParams&, const FvmParams&) = default;
};

enum class Method { fvm, sph, hybrid };

struct TimeControls {
  double end_time = 0.0;
  long max_steps = 1000000000;
  std::optional<double> fixed_dt;  ///< a constant step instead of CFL (the paper's hybrid runs)
  friend bool operator==(const TimeControls&, const TimeControls&) = default;
};

struct OutputControls {
  std::string directory = "runs";  ///< runs/<scene-name>/ is created below it
  std::optional<double> interval;  ///< observers are called every `interval` of simulated time
  std::vector<double> times;       ///< ... and at these times
  bool progress = true;            ///< a progress / ETA line on stderr
  friend bool operator==(const OutputControls&, const OutputControls&) = default;
};

struct ProbeControls {
  bool enabled = true;
  /// Blast centre for radii. Always set by the parser: the scene's value, else the centre of
  /// the first circle region, else the centre of the domain.
  std::optional<std::array<double, 2>> center;
  int every_steps = 1;  ///< write a probes.csv row every this many steps
  friend bool operator==(const ProbeControls&, const ProbeControls&) = default;
};

/// [states]: HDF5 state files at the outputs (sim/io), for replay, ParaView and restarts.
struct StateControls {
  bool enabled = false;
  int compression = 0;      ///< 0: none; 1-9: shuffle + gzip at that level (about 10x slower)
  bool primitives = false;  ///< also write velocity_x, velocity_y, pressure
  int every_outputs = 1;    ///< a state at every n-th output time (the first and last always)
  std::optional<double> wall_interval;  ///< also a restart state after this much wall time
  friend bool operator==(const StateControls&, const StateControls&) = default;
};

/// An analytic answer the scene can be checked against.
enum class ReferenceKind { none, riemann, sedov };
struct Reference {
  ReferenceKind kind = ReferenceKind::none;
  // riemann: the 1D problem along `direction` with the discontinuity at `position`
  std::string direction = "x";
  double position = 0.5;
  // sedov: blast energy per unit length and ambient density (from the scene regions by default)
  friend bool operator==(const Reference&, const Reference&) = default;
};

struct Scene {
  std::string name;         ///< run directory name: runs/<name>/
  std::string description;  ///< one line
  std::string source_path;  ///< the file it was parsed from
  std::string source_text;  ///< the full TOML text (after overrides), copied into every output
  Method method = Method::fvm;
  Domain domain;
  DomainGrowthParams growth;  ///< [domain_growth]: start small and grow (FVM and SPH baselines)
  double gamma = 1.4;
  GasState ambient;
  std::vector<Region> regions;
  FvmParams fvm;
  SphParams sph;  ///< [sph]: the particle solver (method = "sph", and the hybrid's particles)
  HybridParams hybrid;  ///< [hybrid]: the coupling (method = "hybrid")
  TimeControls time;
  TimestepParams timestep;  ///< [timestep]: plain CFL or the paper's Eq. 25 schedule
  OutputControls output;
  ProbeControls probes;
  StateControls states;
  Reference reference;
  RenderControls render;           ///< [render]: frames (render/)
  std::vector<Lineout> lineouts;   ///< [[lineout]]: profiles along segments (render/)
  friend bool operator==(const Scene&, const Scene&) = default;
};

/// Scene-file names of the enumerations ("outflow", "half-plane", "sedov", "fvm").
std::string_view boundary_name(BoundaryKind kind);
std::string_view region_shape_name(RegionShape shape);
std::string_view reference_kind_name(ReferenceKind kind);
std::string_view method_name(Method method);

}  // namespace blast
