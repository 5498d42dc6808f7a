// The written results of a study: study.csv (one row per point, every measurement), study.md
// (the table, the measured convergence orders, the Pareto front, the failures) and the plot.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "study/study_runner.hpp"

namespace blast::tools {

/// A curve of the study: one method with one value of every further axis.
struct StudyCurve {
  std::string label;                 ///< "fvm", "hybrid hybrid.beta=2"
  std::vector<std::size_t> members;  ///< indices into StudyResults::points, by resolution
};
[[nodiscard]] std::vector<StudyCurve> study_curves(const StudyResults& results);

[[nodiscard]] std::string study_csv(const Study& study, const StudyResults& results);
[[nodiscard]] std::string study_markdown(const Study& study, const StudyResults& results,
                                         const std::string& plot_file);

/// Writes study.csv, study.md and study.png into `directory` (created).
void write_study(const std::filesystem::path& directory, const Study& study,
                 const StudyResults& results);

}  // namespace blast::tools
