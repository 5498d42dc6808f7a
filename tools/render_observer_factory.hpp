// Builds the renderer observer for `blast run` when, and only when, the scene asks for frames or
// lineouts: a scene without them gets no renderer object and so never creates a GL context.
#pragma once

#include <filesystem>
#include <memory>

#include "run/observer.hpp"
#include "scene/scene.hpp"

namespace blast::tools {

/// Null when the scene asks for neither [render] frames nor any [[lineout]].
[[nodiscard]] std::unique_ptr<Observer> make_render_observer(const Scene& scene,
                                                             const std::filesystem::path& run);

}  // namespace blast::tools
