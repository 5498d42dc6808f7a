// The [sph] scene section, owned by the SPH module: the parameters of the stand-alone GSPH solver
// (Inutsuka 2002 as in Puri & Ramachandran 2014, the scheme of Myers et al. 2024, sec. 2.2 and
// 3.2, Table 1), its parameter list (single source of the keys, defaults and docs), its reader
// and its writer. Registered in scene_sections() by the scene module.
//
// This header is included by scene/scene.hpp (Scene::sph), so it must not include scene.hpp.
#pragma once

#include <array>
#include <optional>
#include <string_view>

#include "riemann/riemann_types.hpp"
#include "scene/param_spec.hpp"

namespace blast {

/// The smoothing kernel W(r, h).
enum class SphKernel {
  gaussian,      ///< exp(-q^2) / (pi h^2), cut at q = 3 (paper Eq. 22, 2D normalisation)
  cubic_spline,  ///< the M4 B-spline, support 2h (Monaghan & Lattanzio 1985)
};

/// Slope limiting of the pair reconstruction (PySPH's `monotonicity`).
enum class SphMonotonicity {
  first_order = 0,  ///< no slopes: the Riemann problem between the particle values
  i02 = 1,          ///< Inutsuka 2002: velocity slopes dropped at extrema, all slopes at shocks
  iwin = 2,         ///< Iwasaki & Inutsuka 2011: a minmod-type limiter per slope (the paper's)
};

/// The specific-volume interpolation V_ij^2(h) of the GSPH equations (PySPH's `interpolation`).
enum class SphInterpolation {
  delta = 0,   ///< V^2 = 1 / rho^2
  linear = 1,  ///< 1/rho linear between the pair: V^2 = h^2 C^2 / 4 + D^2 (the paper's)
};

/// What lies beyond an outflow side (sph/outflow_buffer.hpp).
enum class SphOutflow {
  zero_gradient,  ///< a buffer with the state of the gas leaving next to it, drifting out
  frozen,         ///< frozen particles with the initial state (the paper's; a wall to a shock)
};

struct SphParams {
  /// Lattice spacing of the initial particles; unset = the domain's cell_size.
  std::optional<double> particle_spacing;
  SphKernel kernel = SphKernel::gaussian;
  double kernel_factor = 1.5;  ///< eta of h = eta (m / rho)^(1/2), paper Eq. 20
  RiemannSolverKind riemann = RiemannSolverKind::exact;
  SphMonotonicity monotonicity = SphMonotonicity::iwin;
  SphInterpolation interpolation = SphInterpolation::linear;
  double conduction_g1 = 0.25;  ///< g1 of the ADKE-style conduction, paper Eq. 21
  double conduction_g2 = 0.5;   ///< g2 of the ADKE-style conduction, paper Eq. 21
  double cfl = 0.5;             ///< dt = cfl min(h / c)
  /// Adds radial_velocity (x - c) / |x - c| to the initial velocity of every particle, c =
  /// radial_center (default: the domain centre): Noh's implosion is radial_velocity = -1. The
  /// region model has uniform velocities only; this is the particle solver's way to lay a
  /// converging flow until it has more.
  double radial_velocity = 0.0;
  std::optional<std::array<double, 2>> radial_center;
  /// Initial lattice squares heavier than split_mass_ratio x the lightest initial gas's
  /// rho dx^2 are laid as n x n equal particles (sph/mass_splitting.hpp); 0 = never (the
  /// paper's lattice). The blast scenes set 4: their charge is 816 times the air's.
  double split_mass_ratio = 0.0;
  SphOutflow outflow = SphOutflow::zero_gradient;
  friend bool operator==(const SphParams&, const SphParams&) = default;
};

class SectionReader;
class SectionWriter;

/// The [sph] keys: particle_spacing, kernel, kernel_factor, riemann, monotonicity, ...
const SectionSpec& sph_section();

/// Reads and validates [sph]; problems go to the reader's log.
SphParams read_sph_params(SectionReader& in);

/// Writes every [sph] key with its value.
void write_sph_params(const SphParams& params, SectionWriter& out);

/// Scene-file names of the choices: "gaussian" / "cubic-spline", "delta" / "linear".
std::string_view sph_kernel_name(SphKernel kernel);
std::string_view sph_interpolation_name(SphInterpolation interpolation);

}  // namespace blast
