// The written report of a comparison, in <output>/compare-<name>/: a CSV for every figure and
// the figure (PNG, by render/'s line plot), the error table, and report.md.
//
//   runtime.csv / .png        method,time,wall_seconds: wall time against simulated time
//   speedup.csv / .png        time,hybrid_over_sph,fvm_over_sph,hybrid_over_fvm (paper Fig. 7)
//   peak_density.csv / .png   series,time,peak_density (methods, reference, Sedov-Taylor)
//   shock_radius.csv / .png   series,time,shock_radius (methods, reference, Sedov-Taylor)
//   lineout_<k>_<t>us.csv / .png   series,radius,density at report time k (all methods + reference)
//   errors.csv                time,method,... : shock-radius and peak-density errors
//   report.md
#pragma once

#include <filesystem>
#include <string>

#include "compare/compare_data.hpp"

namespace blast::tools {

[[nodiscard]] std::string runtime_csv(const CompareData& data);
[[nodiscard]] std::string speedup_csv(const Compare& compare, const CompareData& data);
[[nodiscard]] std::string errors_csv(const Compare& compare, const CompareData& data);
[[nodiscard]] std::string report_markdown(const Compare& compare, const CompareRuns& runs,
                                          const CompareData& data);
/// "lineout_2_225us" for report time k.
[[nodiscard]] std::string lineout_stem(std::size_t k, double time);

/// Writes every file into `folder` (which exists).
void write_compare_report(const std::filesystem::path& folder, const Compare& compare,
                          const CompareRuns& runs, const CompareData& data);

}  // namespace blast::tools
