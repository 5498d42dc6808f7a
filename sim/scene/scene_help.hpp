// The scene-file reference, generated from the parameter lists of scene_sections(): plain text
// for `blast scene-help` and Markdown tables for the README.
#pragma once

#include <string>

namespace blast {

/// Every section and key with its type, default, unit, constraint and description.
std::string scene_reference_text();

/// The same as one Markdown table per section.
std::string scene_reference_markdown();

}  // namespace blast
