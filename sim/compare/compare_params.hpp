// The keys of a compare file ([compare]), declared once as a parameter list like the scene
// sections, so that the parser reports unknown keys with file:line and a did-you-mean, and
// `blast compare --keys` and the README's table have one source.
#pragma once

#include <string>

#include "scene/param_spec.hpp"

namespace blast {

const SectionSpec& compare_section();

/// The compare keys as a Markdown table (`blast compare --keys`, the README).
std::string compare_reference_markdown();

}  // namespace blast
