// The scene-file reference, generated from the parameter lists of scene_sections(): plain text
// for `blast scene-help` and Markdown tables for the README.
#pragma once

#include <string>
#include <vector>

namespace blast {

/// Every section and key with its type, default, unit, constraint and description.
std::string scene_reference_text();

/// The same as one Markdown table per section.
std::string scene_reference_markdown();

struct SectionSpec;
/// One Markdown table per section of `sections` (the study file's keys use it too).
std::string sections_markdown(const std::vector<const SectionSpec*>& sections);

}  // namespace blast
