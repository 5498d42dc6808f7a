// The study's picture: error against wall time on log-log axes, one curve per method (and per
// value of any further axis), the Pareto front drawn under them; drawn by render/'s line plot.
#pragma once

#include <filesystem>

#include "render/image.hpp"
#include "study/study_runner.hpp"

namespace blast::tools {

/// One colour per method (FVM blue, SPH orange, hybrid green), the same in every plot.
[[nodiscard]] render::Rgba method_colour(Method m);

void write_study_plot(const std::filesystem::path& path, const Study& study,
                      const StudyResults& results);

}  // namespace blast::tools
