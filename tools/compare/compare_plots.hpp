// The figures of a comparison, drawn by render/'s line plot: wall time and speed-up against
// simulated time, peak density and shock radius against time, the density lineouts.
#pragma once

#include <filesystem>

#include "compare/compare_data.hpp"

namespace blast::tools {

void write_runtime_plot(const std::filesystem::path& path, const Compare& compare,
                        const CompareData& data);
void write_speedup_plot(const std::filesystem::path& path, const Compare& compare,
                        const CompareData& data);
/// `peak`: the peak-density plot (log axis), else the shock-radius plot.
void write_curve_plot(const std::filesystem::path& path, const Compare& compare,
                      const CompareData& data, bool peak);
void write_lineout_plot(const std::filesystem::path& path, const Compare& compare,
                        const LineoutAt& lineout);

}  // namespace blast::tools
