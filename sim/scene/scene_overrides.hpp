// Command-line overrides of scene values (--set section.key=value), applied to the parsed TOML
// table before validation. Internal to the scene parser.
#pragma once

#include <toml++/toml.h>

#include <string>
#include <vector>

#include "scene/section_io.hpp"

namespace blast {

/// Applies each override to `root`. Values are parsed with the source path "--set <override>",
/// so that later validation problems name the override. Malformed overrides are logged.
void apply_overrides(toml::table& root, const std::vector<std::string>& overrides, ProblemLog& log);

/// The scene table as TOML text: sections in registry order, keys in spec order, reals in their
/// shortest exact form (toml++'s own formatter prints 1.4 as 1.3999999999999999).
std::string scene_table_text(const toml::table& root);

}  // namespace blast
