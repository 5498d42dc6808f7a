// The [fvm] section: parameters of the unsplit CTU finite-volume scheme (Colella 1990) with
// Colella-Woodward flattening and artificial viscosity. The list below is the single source of the
// keys, their defaults (which must agree with FvmParams' member initialisers; a test checks it) and
// docs.
#include "fvm/fvm_params.hpp"

#include "scene/section_io.hpp"

namespace blast {

const SectionSpec& fvm_section() {
  static const SectionSpec spec{
      "fvm",
      "Finite-volume solver: unsplit second-order CTU (Colella 1990): limited PLM slopes, "
      "characteristic tracing, transverse corrections and a Riemann solver at every face.",
      false,
      {string_param("riemann", "\"hllc\"", "Riemann solver at the cell faces", {"hllc", "exact"}),
       string_param("limiter", "\"mc4\"",
                    "slope limiter: monotonised central, or its fourth-order variant "
                    "(Colella 1985)",
                    {"mc", "mc4"}),
       real_param("cfl", "0.8", "-", "Courant number of the time step",
                  in_range({0.0, false}, {1.0, true})),
       boolean_param("flattening", "true",
                     "flatten the slopes near strong shocks (Colella & Woodward 1984)"),
       real_param("flattening_z0", "0.75", "-", "shock-steepness ratio where flattening starts",
                  greater_than(0.0)),
       real_param("flattening_z1", "0.85", "-",
                  "shock-steepness ratio where the slopes are fully flattened",
                  rule_only("> flattening_z0")),
       real_param("flattening_delta", "0.33", "-",
                  "relative pressure jump that counts as a shock for flattening",
                  greater_than(0.0)),
       real_param("artificial_viscosity", "0.1", "-",
                  "coefficient of the Colella-Woodward artificial viscosity, 0 switches it off",
                  at_least(0.0)),
       real_param("first_step_factor", "0.01", "-",
                  "the first time step is this fraction of the CFL step",
                  in_range({0.0, false}, {1.0, true})),
       real_param("max_dt_growth", "2.0", "-",
                  "the time step grows at most by this factor per step", at_least(1.0)),
       integer_param("ghost_cells", "4", "cells", "ghost cells on each side of the grid",
                     at_least(4.0))},
      {}};
  return spec;
}

std::string_view riemann_solver_name(RiemannSolverKind kind) {
  return kind == RiemannSolverKind::exact ? "exact" : "hllc";
}

std::string_view slope_limiter_name(SlopeLimiter limiter) {
  return limiter == SlopeLimiter::mc ? "mc" : "mc4";
}

FvmParams read_fvm_params(SectionReader& in) {
  FvmParams p;
  p.riemann = in.string("riemann") == "exact" ? RiemannSolverKind::exact : RiemannSolverKind::hllc;
  p.limiter = in.string("limiter") == "mc" ? SlopeLimiter::mc : SlopeLimiter::mc_fourth_order;
  p.cfl = in.real("cfl");
  p.flattening = in.boolean("flattening");
  p.flattening_z0 = in.real("flattening_z0");
  p.flattening_z1 = in.real("flattening_z1");
  p.flattening_delta = in.real("flattening_delta");
  p.artificial_viscosity = in.real("artificial_viscosity");
  p.first_step_factor = in.real("first_step_factor");
  p.max_dt_growth = in.real("max_dt_growth");
  p.ghost_cells = in.small_integer("ghost_cells");
  if (in.valid("flattening_z0") && in.valid("flattening_z1") &&
      !(p.flattening_z1 > p.flattening_z0)) {
    in.problem("flattening_z1", "flattening_z1 = " + format_real(p.flattening_z1) +
                                    " must be > flattening_z0 = " + format_real(p.flattening_z0));
  }
  return p;
}

void write_fvm_params(const FvmParams& p, SectionWriter& out) {
  out.string("riemann", riemann_solver_name(p.riemann));
  out.string("limiter", slope_limiter_name(p.limiter));
  out.real("cfl", p.cfl);
  out.boolean("flattening", p.flattening);
  out.real("flattening_z0", p.flattening_z0);
  out.real("flattening_z1", p.flattening_z1);
  out.real("flattening_delta", p.flattening_delta);
  out.real("artificial_viscosity", p.artificial_viscosity);
  out.real("first_step_factor", p.first_step_factor);
  out.real("max_dt_growth", p.max_dt_growth);
  out.integer("ghost_cells", p.ghost_cells);
}

}  // namespace blast
