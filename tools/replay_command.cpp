// `blast replay RUN_DIR [--field F] [--colormap C] [--range a:b] [--window x0:x1,y0:y1]
// [--steps a:b] [--lineout x0,y0:x1,y1]...`: re-render frames and lineouts from a run's saved
// states alone, without simulating. The scene is RUN_DIR/scene.toml with the options applied as
// [render] overrides, so they are validated like any scene key; each state is shown to the same
// renderer observer as in `blast run` through a read-only SavedState, so replaying with the
// run's own settings reproduces its frames.
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>

#include "commands.hpp"
#include "io/saved_state.hpp"
#include "io/state_directory.hpp"
#include "io/state_reader.hpp"
#include "render_observer_factory.hpp"
#include "resume.hpp"
#include "scene/scene_error.hpp"
#include "scene/scene_parser.hpp"
#include "scene/section_io.hpp"

namespace blast::tools {
namespace {

struct ReplayOptions {
  std::string run_dir;
  std::string field, colormap, range, window, steps, output;
  std::vector<std::string> lineouts;
};

/// Splits "a<sep>b" into two numbers; throws std::invalid_argument naming the option.
std::pair<std::string, std::string> split(const std::string& text, char separator,
                                          const std::string& option) {
  const std::size_t at = text.find(separator);
  if (at == std::string::npos || text.find(separator, at + 1) != std::string::npos) {
    throw std::invalid_argument(option + " " + text + ": expected two values separated by '" +
                                separator + "'");
  }
  return {text.substr(0, at), text.substr(at + 1)};
}

double number(const std::string& text, const std::string& option) {
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size()) {
    throw std::invalid_argument(option + ": '" + text + "' is not a number");
  }
  return value;
}

/// "[a, b]" from "a:b".
std::string pair_literal(const std::string& text, char separator, const std::string& option) {
  const auto [a, b] = split(text, separator, option);
  return "[" + toml_real(number(a, option)) + ", " + toml_real(number(b, option)) + "]";
}

/// The [render] overrides and the extra [[lineout]] tables the options ask for.
std::vector<std::string> overrides(const ReplayOptions& o, std::string& extra_toml) {
  std::vector<std::string> set{"render.frames=true"};
  if (!o.field.empty()) set.push_back("render.field=" + toml_quote(o.field));
  if (!o.colormap.empty()) set.push_back("render.colormap=" + toml_quote(o.colormap));
  if (!o.range.empty()) set.push_back("render.range=" + pair_literal(o.range, ':', "--range"));
  if (!o.window.empty()) {
    const auto [x, y] = split(o.window, ',', "--window");
    const std::string xs = pair_literal(x, ':', "--window"), ys = pair_literal(y, ':', "--window");
    set.push_back("render.view=[" + xs.substr(1, xs.size() - 2) + ", " +
                  ys.substr(1, ys.size() - 2) + "]");
  }
  for (const std::string& l : o.lineouts) {
    const auto [start, end] = split(l, ':', "--lineout");
    extra_toml += "\n[[lineout]]\nstart = " + pair_literal(start, ',', "--lineout") +
                  "\nend = " + pair_literal(end, ',', "--lineout") + "\n";
    if (!o.field.empty()) extra_toml += "field = " + toml_quote(o.field) + "\n";
  }
  return set;
}

/// The steps a:b (either end may be left out) as an inclusive range.
std::pair<long, long> step_range(const std::string& text) {
  if (text.empty()) return {0, std::numeric_limits<long>::max()};
  const auto [a, b] = split(text, ':', "--steps");
  const long low = a.empty() ? 0 : static_cast<long>(number(a, "--steps"));
  const long high =
      b.empty() ? std::numeric_limits<long>::max() : static_cast<long>(number(b, "--steps"));
  return {low, high};
}

int replay(const ReplayOptions& o) {
  const std::filesystem::path dir = normal_run_dir(o.run_dir);
  Scene scene;
  std::pair<long, long> steps;
  try {
    std::string extra;
    const std::vector<std::string> set = overrides(o, extra);
    steps = step_range(o.steps);
    std::ifstream in(dir / "scene.toml", std::ios::binary);
    if (!in) {
      std::cerr << "error: " << (dir / "scene.toml").string() << ": cannot open the scene\n";
      return 1;
    }
    std::ostringstream text;
    text << in.rdbuf();
    scene = parse_scene(text.str() + extra, (dir / "scene.toml").string(), set);
    // The frames record the scene that made the data, as the run's own frames do.
    scene.source_text = text.str();
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const SceneError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  std::vector<StateFileEntry> files;
  for (const StateFileEntry& f : list_state_files(dir / "states")) {
    if (f.step >= steps.first && f.step <= steps.second) files.push_back(f);
  }
  if (files.empty()) {
    std::cerr << "error: no states in " << (dir / "states").string()
              << (o.steps.empty() ? "" : " within --steps " + o.steps)
              << " (did the run have [states] enabled?)\n";
    return 1;
  }
  const std::filesystem::path out = o.output.empty() ? dir : std::filesystem::path(o.output);
  auto renderer = make_render_observer(scene, out);
  int exit_code = 0, shown = 0;
  std::unique_ptr<SavedState> last;
  for (const StateFileEntry& f : files) {
    try {
      auto saved = std::make_unique<SavedState>(read_state_file(f.path), scene.domain,
                                                scene.fvm.ghost_cells);
      const StateSnapshot& s = saved->state().snapshot;
      const RunView view{
          scene, *saved, s.time, s.step, s.dt, StepLimit::stable, 0.0, s.growth_reference_dt};
      if (shown++ == 0) renderer->on_start(view);
      renderer->on_output(view);
      last = std::move(saved);
    } catch (const StateFileError& e) {
      std::cerr << "error: " << e.what() << " (skipped)\n";
      exit_code = 1;
    }
  }
  if (last) {
    const StateSnapshot& s = last->state().snapshot;
    RunOutcome outcome;
    outcome.completed = true;
    renderer->on_finish(
        RunView{scene, *last, s.time, s.step, s.dt, StepLimit::stable, 0.0, s.growth_reference_dt},
        outcome);
  }
  std::cerr << "replayed " << shown << " states into " << out.string() << "/\n";
  return exit_code;
}

}  // namespace

void add_replay_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<ReplayOptions>();
  auto* command = app.add_subcommand(
      "replay", "Re-render frames and lineouts of a run from its saved states, without simulating");
  command->add_option("run", o->run_dir, "Run directory (runs/<scene>/)")
      ->required()
      ->check(CLI::ExistingDirectory);
  command->add_option("--field", o->field, "Field of the frames (and lineouts): density, ...");
  command->add_option("--colormap", o->colormap, "Colour map: viridis, inferno, ..., _r reverses");
  command->add_option("--range", o->range, "Fixed colour range a:b");
  command->add_option("--window", o->window, "Show only x0:x1,y0:y1");
  command->add_option("--steps", o->steps, "Only the states with steps a:b (either may be empty)");
  command->add_option("--lineout", o->lineouts, "A lineout from x0,y0 to x1,y1 (repeatable)");
  command->add_option("--output", o->output, "Write frames/ and lineouts/ here (default: RUN_DIR)");
  command->callback([o, &exit_code] { exit_code = replay(*o); });
}

}  // namespace blast::tools
