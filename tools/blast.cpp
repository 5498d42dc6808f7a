// blast: simulate strong blast waves with a hybrid FVM-SPH method (Myers et al. 2024) and
// render them headless. See README.md.
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "scene/scene_help.hpp"

namespace blast::tools {

void add_scene_help_command(CLI::App& app) {
  auto* command = app.add_subcommand("scene-help", "Print every scene key with its type, default, "
                                                   "unit and meaning");
  auto markdown = std::make_shared<bool>(false);
  command->add_flag("--markdown", *markdown, "Markdown tables (as in the README)");
  command->callback([markdown] {
    std::cout << (*markdown ? scene_reference_markdown() : scene_reference_text());
  });
}

}  // namespace blast::tools

int main(int argc, char** argv) {
  CLI::App app{"blast: a headless hybrid finite-volume / SPH blast simulator"};
  app.require_subcommand(1);
  int exit_code = 0;
  blast::tools::add_run_command(app, exit_code);
  blast::tools::add_inspect_command(app, exit_code);
  blast::tools::add_replay_command(app, exit_code);
  blast::tools::add_animate_command(app, exit_code);
  blast::tools::add_study_command(app, exit_code);
  blast::tools::add_compare_command(app, exit_code);
  blast::tools::add_scene_help_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  return exit_code;
}
