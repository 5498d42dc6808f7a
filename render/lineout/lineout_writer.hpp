// A lineout's two files: <stem>.csv (every series, one row per point, so that the plot can be
// remade elsewhere) and <stem>.png (the plot with its provenance in text chunks).
#pragma once

#include <filesystem>
#include <string>

#include "render/lineout/lineout_sampler.hpp"
#include "render/png_io.hpp"
#include "render/text/font.hpp"

namespace blast::render {

/// The CSV text: a header "series,distance,x,y,<field>" and one row per point of the FVM
/// profile, the SPH particles, the exact curve and the shock crossings (value empty).
[[nodiscard]] std::string lineout_csv(const Lineout& lineout, const LineoutData& data);

/// The plot of one lineout; the title names the scene, the lineout, the time and the step.
[[nodiscard]] Image lineout_plot(const Lineout& lineout, const LineoutData& data,
                                 const std::string& scene_name, double time, long step,
                                 const Font& font);

/// Writes <stem>.csv and <stem>.png atomically.
void write_lineout_files(const std::filesystem::path& stem, const Lineout& lineout,
                         const LineoutData& data, const Image& plot, const PngOptions& png);

}  // namespace blast::render
