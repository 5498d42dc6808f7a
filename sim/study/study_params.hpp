// The keys of a study file ([study] and [[axis]]), declared once as parameter lists like the
// scene sections, so that the study parser reports unknown keys with file:line and a
// did-you-mean, and the README's table of study keys has one source.
#pragma once

#include <string>

#include "scene/param_spec.hpp"

namespace blast {

const SectionSpec& study_section();
const SectionSpec& study_axis_section();

/// The study keys as Markdown tables (`blast study --keys`, the README).
std::string study_reference_markdown();

}  // namespace blast
