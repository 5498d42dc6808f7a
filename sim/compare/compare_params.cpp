// See compare_params.hpp. Keys documented here are the reference for compare files (README,
// "Comparing the methods").
#include "compare/compare_params.hpp"

#include "scene/scene_help.hpp"

namespace blast {

const SectionSpec& compare_section() {
  static const SectionSpec spec{
      "compare",
      "The methods compared, their scenes, the report times and the reference.",
      false,
      {
          string_param("name", k_required, "report folder: <output>/compare-<name>/", {},
                       rule_only("only A-Z a-z 0-9 . _ -")),
          string_param("description", "\"\"", "one line describing the comparison"),
          string_list_param("methods", k_required,
                            "what runs, in this order; reference: the 1D radial solver",
                            {"fvm", "sph", "hybrid", "reference"}),
          string_param("fvm", k_unset, "the FVM scene, relative to the compare file"),
          string_param("sph", k_unset, "the SPH scene, relative to the compare file"),
          string_param("hybrid", k_unset, "the hybrid scene, relative to the compare file"),
          real_list_param("times", k_required, "time [s]",
                          "report times: lineouts and error tables (the runs write states there)",
                          greater_than(0.0)),
          real_param("end", k_unset, "time [s]",
                     "every run ends here (times after it are dropped, it becomes the last "
                     "report time); unset: the last of times",
                     greater_than(0.0)),
          string_list_param("set", "[]",
                            "scene overrides of every method, as blast run --set: "
                            "[\"domain.cell_size=0.4\"]"),
          string_list_param("fvm_set", "[]", "scene overrides of the FVM run only"),
          string_list_param("sph_set", "[]", "scene overrides of the SPH run only"),
          string_list_param("hybrid_set", "[]", "scene overrides of the hybrid run only"),
          integer_param("reference_cells", "20000", "cells",
                        "cells of the radial reference on [0, reference_radius]", at_least(100)),
          real_param("reference_radius", k_unset, "length [m]",
                     "outer radius of the reference; unset: the farthest domain corner of any "
                     "method scene",
                     greater_than(0.0)),
          integer_param("curve_samples", "200", "-",
                        "samples of the reference curves and of the speed-up over [0, end]",
                        at_least(2)),
          integer_param("probe_every_steps", "10", "steps",
                        "[probes] every_steps of every run (the wall-time and peak curves)",
                        at_least(1)),
          real_param("lineout_band", "0.6", "-",
                     "SPH / hybrid particles within this many particle spacings of the lineout "
                     "are plotted",
                     greater_than(0.0)),
          real_param("lineout_length", k_unset, "length [m]",
                     "length of the lineouts along +x from the charge; unset: 1.3 x the largest "
                     "shock radius at that time",
                     greater_than(0.0)),
          string_param("output", "\"runs\"", "the report goes to <output>/compare-<name>/"),
      },
      {}};
  return spec;
}

std::string compare_reference_markdown() { return sections_markdown({&compare_section()}); }

}  // namespace blast
