// `blast animate RUN_DIR [--field F] [--fps N] [--output FILE]`: the run's frames as an MP4,
// made by ffmpeg when it is installed (render/animate).
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "render/animate.hpp"

namespace blast::tools {

void add_animate_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<render::AnimateOptions>();
  auto* command =
      app.add_subcommand("animate", "Assemble a run's frames into an MP4 video with ffmpeg");
  command->add_option("run", options->run_directory, "Run directory, e.g. runs/blast-1kt-fvm")
      ->required()
      ->check(CLI::ExistingDirectory);
  command->add_option("--field", options->field,
                      "Field of the frames (default: the only field with frames)");
  command->add_option("--fps", options->frames_per_second, "Frames per second (default 10)")
      ->check(CLI::PositiveNumber);
  command->add_option("--output,-o", options->output, "Video file (default: RUN_DIR/<field>.mp4)");
  command->add_option("--ffmpeg", options->ffmpeg, "The ffmpeg program (default: ffmpeg on PATH)");
  command->callback([options, &exit_code] {
    try {
      exit_code = render::animate(*options, std::cout, std::cerr);
    } catch (const std::exception& e) {
      std::cerr << "error: " << e.what() << "\n";
      exit_code = 1;
    }
  });
}

}  // namespace blast::tools
