// Reading a TOML scene file into the typed model blast::Scene, with validation against the
// parameter lists of scene_sections(). Every problem is reported with the file, line, section
// and key, all of them together in one SceneError (see scene_error.hpp):
//   scenes/sod-x.toml:12: [domain] unknown key 'cell_sise' (did you mean 'cell_size'?)
//   --set fvm.cfl=2: [fvm] cfl = 2 must be in (0, 1]
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "scene/scene.hpp"
#include "scene/scene_error.hpp"

namespace blast {

/// Reads and validates the scene file at `path`. `overrides` are "section.key=value" or
/// "region.N.key=value" (N counts the [[region]] tables from 0); the value is TOML
/// (fvm.cfl=0.5, fvm.riemann="exact") or, if it does not parse as TOML, a bare string
/// (fvm.riemann=exact). Overrides are applied before validation. Throws SceneError.
Scene load_scene(const std::string& path, const std::vector<std::string>& overrides = {});

/// As load_scene, from text; `source_name` names it in messages and becomes Scene::source_path.
Scene parse_scene(std::string_view toml_text, const std::string& source_name,
                  const std::vector<std::string>& overrides = {});

/// The fully resolved scene as TOML: every section and key with its value, defaults included
/// (optional keys without a value appear as comments). parse_scene() of it gives back `scene`
/// (apart from source_path and source_text).
std::string resolved_scene_toml(const Scene& scene);

}  // namespace blast
