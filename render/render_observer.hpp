// The renderer as an observer of the run: at every output it writes frames/<field>_<step>.png
// and, for every [[lineout]], lineouts/<name>_<step>.png + .csv. It is built only when the
// scene asks for frames or lineouts (tools/render_observer_factory); the GL context is created
// at the first frame, so a scene with lineouts only never makes one. A failure to render is
// reported and the run goes on; frames stop after repeated failures or when no context can be
// made. At the end it reports its share of the run's wall time.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>

#include "render/frame_renderer.hpp"
#include "render/removed_particles.hpp"
#include "render/text/font.hpp"
#include "run/observer.hpp"

namespace blast::render {

/// Whether the scene asks for anything this observer draws.
[[nodiscard]] bool scene_wants_rendering(const Scene& scene);

struct RenderObserverOptions {
  std::filesystem::path run_directory;  ///< frames/ and lineouts/ go below it
  std::string code_version;             ///< for the PNG text chunks
  std::string build;
  GlContextFactory context_factory = create_gl_context;
  std::ostream* report = nullptr;  ///< failures and the summary; null: std::cerr
};

class RenderObserver final : public Observer {
 public:
  RenderObserver(const Scene& scene, RenderObserverOptions options);
  ~RenderObserver() override;

  [[nodiscard]] std::string name() const override { return "render"; }
  void on_start(const RunView& view) override;
  void on_output(const RunView& view) override;
  void on_finish(const RunView& view, const RunOutcome& outcome) override;

  [[nodiscard]] int frames_written() const { return frames_written_; }
  [[nodiscard]] int lineouts_written() const { return lineouts_written_; }
  [[nodiscard]] int failures() const { return failures_; }
  [[nodiscard]] double seconds() const { return seconds_; }

 private:
  void write_frame(const RunView& view);
  void write_lineouts(const RunView& view);
  std::ostream& report() const;

  const Scene& scene_;
  RenderObserverOptions options_;
  std::unique_ptr<FrameRenderer> frames_;  ///< null: no frames (not asked, or given up)
  RemovalTracker removals_;
  std::optional<Font> lineout_font_;
  int frames_written_ = 0, lineouts_written_ = 0, failures_ = 0, frame_failures_in_a_row_ = 0;
  double seconds_ = 0.0;
};

}  // namespace blast::render
