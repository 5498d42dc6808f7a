// The [render] and [[lineout]] scene sections, owned by the renderer: their parameter lists
// (the single source of keys, defaults, units and docs), readers and writers. They live in the
// scene model (not in render/) because the scene parser validates every section and must not
// depend on OpenGL; render/ only reads the typed structs of scene/render_controls.hpp.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "scene/param_spec.hpp"
#include "scene/render_controls.hpp"
#include "scene/scene.hpp"
#include "scene/section_io.hpp"

namespace blast {

/// [render]: frames, field, scale, range, colormap, size, view, particles, overlay, back end.
const SectionSpec& render_section();
/// [[lineout]]: start, end, field, samples, log axis, particle distance, reference, size.
const SectionSpec& lineout_section();

/// Reads and validates [render]. `domain` is null when [domain] itself was invalid (the checks
/// against it are then skipped).
RenderControls read_render_controls(SectionReader& in, const Domain* domain);

/// Reads every [[lineout]] table (`tables` null when there are none) and gives the unnamed ones
/// a name: the field, numbered when several lineouts would share it.
std::vector<Lineout> read_lineouts(const toml::array* tables, const std::string& source,
                                   ProblemLog& log, const Domain* domain);

void write_render_controls(const RenderControls& render, SectionWriter& out);
/// Every lineout as a [[lineout]] table, blank-line separated; empty without lineouts.
std::string lineouts_text(const std::vector<Lineout>& lineouts);

/// Scene-file names: "density", "schlieren", "log", "first-frame", "region", "splat", "auto".
std::string_view render_field_name(RenderField field);
std::optional<RenderField> render_field_from_name(std::string_view name);
std::string_view colormap_scene_name(ColormapName name);

}  // namespace blast
