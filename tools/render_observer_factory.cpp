// See render_observer_factory.hpp. The provenance written into every PNG (code version and
// build flags) comes from sim/io, which render/ does not depend on.
#include "render_observer_factory.hpp"

#include "io/run_log.hpp"
#include "render/render_observer.hpp"

namespace blast::tools {

std::unique_ptr<Observer> make_render_observer(const Scene& scene,
                                               const std::filesystem::path& run) {
  if (!render::scene_wants_rendering(scene)) return nullptr;
  render::RenderObserverOptions options;
  options.run_directory = run;
  options.code_version = code_version();
  options.build = build_description();
  return std::make_unique<render::RenderObserver>(scene, std::move(options));
}

}  // namespace blast::tools
