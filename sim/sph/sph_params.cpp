// The [sph] section: parameters of the GSPH solver. The list below is the single source of the
// keys, their defaults (which must agree with SphParams' member initialisers; a test checks it)
// and their docs. Defaults are the paper's runs (Myers et al. 2024, Table 1 and sec. 3.2).
#include "sph/sph_params.hpp"

#include "scene/section_io.hpp"

namespace blast {

const SectionSpec& sph_section() {
  static const SectionSpec spec{
      "sph",
      "Particle solver: Godunov SPH (Inutsuka 2002; Puri & Ramachandran 2014), used when "
      "[scene] method = \"sph\".",
      false,
      {real_param("particle_spacing", k_unset, "length [m]",
                  "lattice spacing of the initial particles; default: [domain] cell_size",
                  greater_than(0.0)),
       string_param("kernel", "\"gaussian\"",
                    "smoothing kernel: Gaussian cut at 3h (paper Eq. 22) or cubic spline",
                    {"gaussian", "cubic-spline"}),
       real_param("kernel_factor", "1.5", "-",
                  "eta of h = eta (m / rho)^(1/2) (paper Eq. 20, Table 1)", greater_than(0.0)),
       string_param("riemann", "\"exact\"", "Riemann solver between each particle pair",
                    {"exact", "hllc"}),
       integer_param("monotonicity", "2", "-",
                     "slope limiter: 0 first order, 1 Inutsuka 2002, 2 Iwasaki & Inutsuka 2011",
                     in_range({0.0, true}, {2.0, true})),
       string_param("interpolation", "\"linear\"",
                    "specific-volume interpolation: delta (1/rho^2) or linear in 1/rho",
                    {"delta", "linear"}),
       real_param("g1", "0.25", "-", "ADKE-style conduction: sound-speed term (paper Eq. 21)",
                  at_least(0.0)),
       real_param("g2", "0.5", "-", "ADKE-style conduction: compression term (paper Eq. 21)",
                  at_least(0.0)),
       real_param("cfl", "0.5", "-", "Courant number: dt = cfl min(h / c)",
                  in_range({0.0, false}, {1.0, true})),
       real_param("radial_velocity", "0.0", "velocity [m/s]",
                  "adds radial_velocity (x - c) / |x - c| to the initial velocities (Noh: -1)"),
       real_array_param("radial_center", 2, k_unset, "length [m]",
                        "the centre c of radial_velocity; default: the domain centre"),
       real_param("split_mass_ratio", "0.0", "-",
                  "initial lattice squares heavier than this times the lightest initial gas's "
                  "rho dx^2 (a blast's charge; the blast scenes use 4) are laid as n x n equal "
                  "lighter particles; 0 = never split (every particle rho dx^2)",
                  at_least(0.0, "0 or >= 1")),
       string_param("outflow", "\"zero-gradient\"",
                    "outflow sides: a buffer of frozen particles that takes the state of the gas "
                    "leaving next to it and drifts out with it (zero-gradient), or frozen "
                    "particles holding the initial state (frozen, the paper's: a wall to a "
                    "leaving shock)",
                    {"zero-gradient", "frozen"})},
      {}};
  return spec;
}

std::string_view sph_kernel_name(SphKernel kernel) {
  return kernel == SphKernel::gaussian ? "gaussian" : "cubic-spline";
}

std::string_view sph_interpolation_name(SphInterpolation interpolation) {
  return interpolation == SphInterpolation::delta ? "delta" : "linear";
}

SphParams read_sph_params(SectionReader& in) {
  SphParams p;
  p.particle_spacing = in.optional_real("particle_spacing");
  p.kernel = in.string("kernel") == "cubic-spline" ? SphKernel::cubic_spline : SphKernel::gaussian;
  p.kernel_factor = in.real("kernel_factor");
  p.riemann = in.string("riemann") == "hllc" ? RiemannSolverKind::hllc : RiemannSolverKind::exact;
  p.monotonicity = static_cast<SphMonotonicity>(in.small_integer("monotonicity"));
  p.interpolation =
      in.string("interpolation") == "delta" ? SphInterpolation::delta : SphInterpolation::linear;
  p.conduction_g1 = in.real("g1");
  p.conduction_g2 = in.real("g2");
  p.cfl = in.real("cfl");
  p.radial_velocity = in.real("radial_velocity");
  p.radial_center = in.optional_real_array<2>("radial_center");
  p.split_mass_ratio = in.real("split_mass_ratio");
  p.outflow = in.string("outflow") == "frozen" ? SphOutflow::frozen : SphOutflow::zero_gradient;
  if (p.split_mass_ratio > 0.0 && p.split_mass_ratio < 1.0) {
    // Below 1 even the lightest gas would be split: every particle finer than asked.
    in.problem("split_mass_ratio", "split_mass_ratio = " + format_real(p.split_mass_ratio) +
                                       " must be 0 (never split) or at least 1");
  }
  return p;
}

void write_sph_params(const SphParams& p, SectionWriter& out) {
  if (p.particle_spacing) out.real("particle_spacing", *p.particle_spacing);
  out.string("kernel", sph_kernel_name(p.kernel));
  out.real("kernel_factor", p.kernel_factor);
  out.string("riemann", p.riemann == RiemannSolverKind::hllc ? "hllc" : "exact");
  out.integer("monotonicity", static_cast<int>(p.monotonicity));
  out.string("interpolation", sph_interpolation_name(p.interpolation));
  out.real("g1", p.conduction_g1);
  out.real("g2", p.conduction_g2);
  out.real("cfl", p.cfl);
  out.real("radial_velocity", p.radial_velocity);
  if (p.radial_center) out.reals("radial_center", *p.radial_center);
  out.real("split_mass_ratio", p.split_mass_ratio);
  out.string("outflow", p.outflow == SphOutflow::frozen ? "frozen" : "zero-gradient");
}

}  // namespace blast
