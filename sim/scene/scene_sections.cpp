// The parameter lists of the scene's own sections and the registry of all sections, in the
// order a scene file lists them. Other modules own their sections (fvm/fvm_params.cpp) and
// are registered here. Units: SI for the paper's blasts; dimensionless scenes are fine, so the
// unit column names the quantity first ("length [m]").
#include <string>
#include <vector>

#include "domain/growth_params.hpp"
#include "fvm/fvm_params.hpp"
#include "io/state_params.hpp"
#include "scene/param_spec.hpp"
#include "scene/render_params.hpp"
#include "hybrid/hybrid_params.hpp"
#include "sph/sph_params.hpp"
#include "timestep/timestep_params.hpp"

namespace blast {
namespace {

using Shapes = Words;

const char* const k_length = "length [m]";
const char* const k_density = "density [kg/m^3]";
const char* const k_velocity = "velocity [m/s]";
const char* const k_pressure = "pressure [Pa]";
const char* const k_time = "time [s]";

SectionSpec scene_section() {
  return {"scene",
          "What the scene is and how to run it.",
          false,
          {string_param("name", k_required, "run folder name: <output.directory>/<name>/", {},
                        rule_only("only A-Z a-z 0-9 . _ -")),
           string_param("description", "\"\"", "one line describing the scene"),
           string_param("method", "\"fvm\"", "numerical method", {"fvm", "sph", "hybrid"})},
          {}};
}

SectionSpec domain_section() {
  const char* side_doc = "overrides `boundary` on this side";
  Shapes kinds{"outflow", "reflect", "periodic"};
  return {
      "domain",
      "The rectangular grid of square cells.",
      false,
      {real_array_param("x", 2, k_required, k_length, "[x_min, x_max]", rule_only("x_min < x_max")),
       real_array_param("y", 2, k_required, k_length, "[y_min, y_max]", rule_only("y_min < y_max")),
       real_param("cell_size", k_required, k_length, "edge of the square cells",
                  greater_than(0.0, "< both extents, which must be whole multiples of it")),
       string_param("boundary", "\"outflow\"", "boundary condition on all four sides", kinds),
       string_param("boundary_x_low", k_unset, side_doc, kinds,
                    rule_only("periodic on both x sides")),
       string_param("boundary_x_high", k_unset, side_doc, kinds,
                    rule_only("periodic on both x sides")),
       string_param("boundary_y_low", k_unset, side_doc, kinds,
                    rule_only("periodic on both y sides")),
       string_param("boundary_y_high", k_unset, side_doc, kinds,
                    rule_only("periodic on both y sides")),
       string_param("symmetry", "\"none\"",
                    "none: the whole domain; quadrant: only x >= cx, y >= cy of a blast centred "
                    "in the domain, reflecting walls on the two mirror planes through the centre",
                    {"none", "quadrant"},
                    rule_only("quadrant: even cell counts, the same boundary on opposite sides "
                              "(not periodic), regions mirror-symmetric about the centre, no "
                              "velocities"))},
      {}};
}

SectionSpec gas_section() {
  return {"gas",
          "The ideal-gas equation of state p = (gamma - 1) rho e.",
          false,
          {real_param("gamma", "1.4", "-", "ratio of specific heats", greater_than(1.0))},
          {}};
}

SectionSpec ambient_section() {
  return {"ambient",
          "The gas everywhere no region covers.",
          false,
          {real_param("density", k_required, k_density, "density", greater_than(0.0)),
           real_param("velocity_x", "0.0", k_velocity, "x velocity"),
           real_param("velocity_y", "0.0", k_velocity, "y velocity"),
           real_param("pressure", k_required, k_pressure, "pressure", greater_than(0.0))},
          {}};
}

SectionSpec region_section() {
  Shapes half_plane{"half-plane"}, box{"box"}, circle{"circle"};
  return {"region",
          "Regions of the initial state, any number; later ones override earlier ones.",
          true,
          {string_param("shape", k_required, "half-plane: (x - point) . normal > 0; box; circle",
                        {"half-plane", "box", "circle"}),
           real_array_param("point", 2, k_required, k_length, "a point on the half-plane's edge",
                            {}, half_plane),
           real_array_param("normal", 2, k_required, "-", "points into the half-plane; normalised",
                            rule_only("non-zero"), half_plane),
           real_array_param("box", 4, k_required, k_length, "[x0, x1, y0, y1]",
                            rule_only("x0 < x1, y0 < y1"), box),
           real_array_param("center", 2, k_required, k_length, "centre of the circle", {}, circle),
           real_param("radius", k_required, k_length, "radius of the circle", greater_than(0.0),
                      circle),
           real_param("density", k_required, k_density, "density", greater_than(0.0)),
           real_param("velocity_x", "0.0", k_velocity, "x velocity"),
           real_param("velocity_y", "0.0", k_velocity, "y velocity"),
           real_param("pressure", k_unset, k_pressure,
                      "pressure; give pressure or energy, not both", greater_than(0.0)),
           real_param("energy", k_unset, "energy/length [J/m]",
                      "total internal energy per unit length; sets p = (gamma - 1) E / (pi r^2)",
                      greater_than(0.0), circle),
           integer_param("subsamples", "8", "-",
                         "cells cut by several region edges or a half-plane are averaged over "
                         "subsamples^2 points (one circle or box edge: its exact area)",
                         at_least(1.0))},
          "shape"};
}

SectionSpec time_section() {
  return {
      "time",
      "How long to run.",
      false,
      {real_param("end", k_required, k_time, "end time", greater_than(0.0)),
       integer_param("max_steps", "1000000000", "-", "stop after this many steps", at_least(1.0)),
       real_param("fixed_dt", k_unset, k_time, "a constant time step instead of the CFL step",
                  greater_than(0.0))},
      {}};
}

SectionSpec output_section() {
  return {"output",
          "When and where the observers (snapshots, probes) write.",
          false,
          {string_param("directory", "\"runs\"", "runs go to <directory>/<scene.name>/"),
           real_param("interval", k_unset, k_time, "output every this much simulated time",
                      greater_than(0.0)),
           real_list_param("times", "[]", k_time,
                           "also output at these times (e.g. the paper's 18e-6, 100e-6, 225e-6, "
                           "631e-6, 1e-3); steps are clipped to land on them exactly",
                           greater_than(0.0, "<= [time] end")),
           boolean_param("progress", "true", "a progress / ETA line on stderr")},
          {}};
}

SectionSpec probes_section() {
  return {"probes",
          "The probes.csv time series (shock radius, peak pressure, ...).",
          false,
          {boolean_param("enabled", "true", "write probes.csv"),
           real_array_param(
               "center", 2, k_unset, k_length,
               "blast centre; default: centre of the first circle region, else of the domain"),
           integer_param("every_steps", "1", "-", "a row every this many steps", at_least(1.0))},
          {}};
}

SectionSpec reference_section() {
  return {"reference",
          "An analytic solution the run is compared with.",
          false,
          {string_param("kind", "\"none\"",
                        "none; riemann: exact 1D Riemann solution; sedov: point blast",
                        {"none", "riemann", "sedov"}),
           string_param("direction", "\"x\"", "riemann: the axis of the 1D problem", {"x", "y"}),
           real_param("position", "0.5", k_length, "riemann: initial position of the discontinuity",
                      rule_only("inside the domain (kind = riemann)"))},
          {}};
}

}  // namespace

const std::vector<SectionSpec>& scene_sections() {
  static const std::vector<SectionSpec> sections{
      scene_section(),  domain_section(),    domain_growth_section(), gas_section(),    ambient_section(), region_section(),
      fvm_section(),    sph_section(), hybrid_section(),       time_section(),   timestep_section(), output_section(),  probes_section(),
      states_section(), reference_section(), render_section(), lineout_section()};
  return sections;
}

}  // namespace blast
