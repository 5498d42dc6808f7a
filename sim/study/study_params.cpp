// See study_params.hpp. Keys documented here are the reference for study files (README,
// "Accuracy and cost studies").
#include "study/study_params.hpp"

#include "scene/scene_help.hpp"

namespace blast {

const SectionSpec& study_section() {
  static const SectionSpec spec{
      "study",
      "What the study sweeps and what it compares with.",
      false,
      {
          string_param("name", k_required, "output folder: <output>/<name>/",
                       {}, rule_only("only A-Z a-z 0-9 . _ -")),
          string_param("description", "\"\"", "one line describing the study"),
          string_param("scene", k_required,
                       "the base scene, relative to the study file; it must have an answer "
                       "([reference] kind, or reference = \"radial\")"),
          string_list_param("methods", k_required, "the methods swept",
                            {"fvm", "sph", "hybrid"}),
          real_list_param("resolutions", k_required, "length [m]",
                          "[domain] cell_size of the points; SPH: also the particle spacing; "
                          "hybrid: the FVM cells (particles at cell_size / beta)",
                          greater_than(0.0)),
          real_list_param("fvm_resolutions", k_unset, "length [m]",
                          "replaces resolutions for the FVM", greater_than(0.0)),
          real_list_param("sph_resolutions", k_unset, "length [m]",
                          "replaces resolutions for SPH (it costs more per element)",
                          greater_than(0.0)),
          real_list_param("hybrid_resolutions", k_unset, "length [m]",
                          "replaces resolutions for the hybrid", greater_than(0.0)),
          string_list_param("set", "[]",
                            "scene overrides of every point, as blast run --set: "
                            "[\"time.end=0.1\"]"),
          string_param("reference", "\"scene\"",
                       "scene: the scene's [reference] (exact Riemann, Sedov-Taylor); radial: the "
                       "1D cylindrical solver on radial_cells cells",
                       {"scene", "radial"}),
          string_param("error", k_unset,
                       "the error plotted and fitted: density_l1, shock_radius, profile_l1; "
                       "default density_l1 for riemann, profile_l1 otherwise",
                       {"density_l1", "shock_radius", "profile_l1"}),
          integer_param("radial_cells", "20000", "cells",
                        "cells of the radial reference between the centre and the farthest "
                        "corner", at_least(100)),
          integer_param("threads", "1", "-",
                        "OpenMP threads of every point (1: timings of the method, not of a "
                        "loaded machine's scheduler)", at_least(1)),
          integer_param("repeats", "1", "-",
                        "runs of each point; the fastest run's costs are kept", at_least(1)),
          real_param("point_wall_limit", k_unset, "time [s]",
                     "a point still running after this wall time is stopped and recorded as "
                     "such", greater_than(0.0)),
          integer_param("tube_rows", k_unset, "cells",
                        "shock tubes: the strip across the tube is this many cells (particles) "
                        "wide at every resolution, so that the cost grows as in 1D; the FVM "
                        "needs >= 4", at_least(1)),
          string_param("cost", "\"wall\"",
                       "the cost of the plot and the Pareto front: wall time, or CPU time "
                       "(steadier on a loaded machine)",
                       {"wall", "cpu"}),
          string_param("output", "\"runs/studies\"", "the study goes to <output>/<name>/"),
      },
      {}};
  return spec;
}

const SectionSpec& study_axis_section() {
  static const SectionSpec spec{
      "axis",
      "A further axis, any number: a scene key and its values (all combinations are run).",
      true,
      {
          string_param("key", k_required, "a scene key as for --set: section.key",
                       {}, rule_only("section.key")),
          value_list_param("values", k_required, "the values, of the key's type: [2, 4], "
                                                 "[\"exact\", \"hllc\"]"),
          string_list_param("methods", "[]", "the methods the axis applies to; []: all",
                            {"fvm", "sph", "hybrid"}),
      },
      {}};
  return spec;
}

std::string study_reference_markdown() {
  return sections_markdown({&study_section(), &study_axis_section()});
}

}  // namespace blast
