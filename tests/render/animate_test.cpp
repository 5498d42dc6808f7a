// `blast animate`: frames are found per field and ordered by step (not by name), the ffconcat
// list repeats the last frame, ffmpeg gets an argument vector, and a missing ffmpeg gives a
// clear message and exit code 4 instead of a crash or a shell error.
#include "render/animate.hpp"

#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>

#include "render_fixtures.hpp"

using namespace blast::render;

namespace {

std::filesystem::path run_with_frames() {
  const auto run = blast::testing::fresh_folder("animate");
  std::filesystem::create_directories(run / "frames");
  for (const char* name : {"density_000010.png", "density_000002.png", "density_1000000.png",
                           "velocity_x_000002.png", "notes.txt"}) {
    std::ofstream(run / "frames" / name) << "x";
  }
  return run;
}

}  // namespace

TEST_CASE("frames are found per field and ordered by step", "[render]") {
  const auto run = run_with_frames();
  CHECK(frame_fields(run) == std::vector<std::string>{"density", "velocity_x"});
  const auto frames = frame_files(run, "density");
  REQUIRE(frames.size() == 3);
  CHECK(frames[0].filename() == "density_000002.png");
  CHECK(frames[1].filename() == "density_000010.png");
  CHECK(frames[2].filename() == "density_1000000.png");  // after 10, although it sorts before
  CHECK(frame_files(run, "velocity_x").size() == 1);
  const std::string list = ffconcat_list(frames, 4.0);
  CHECK(list.starts_with("ffconcat version 1.0\nfile 'density_000002.png'\nduration 0.250000\n"));
  CHECK(list.ends_with("duration 0.250000\nfile 'density_1000000.png'\n"));
}

TEST_CASE("ffmpeg gets an argument vector, a missing one is explained", "[render]") {
  const auto run = run_with_frames();
  AnimateOptions options{run, "density", 12.0, {}, "blast-test-no-such-ffmpeg"};
  const auto arguments = ffmpeg_arguments(options, run / "frames/density.ffconcat", run / "x.mp4");
  CHECK(arguments.front() == "blast-test-no-such-ffmpeg");
  CHECK(std::find(arguments.begin(), arguments.end(), "concat") != arguments.end());
  CHECK(arguments.back() == (run / "x.mp4").string());

  CHECK(run_program({"blast-test-no-such-ffmpeg"}) == -1);
  CHECK(run_program({"true"}) == 0);
  CHECK(run_program({"false"}) == 1);

  std::ostringstream out, err;
  CHECK(animate(options, out, err) == 4);
  CHECK(err.str().find("was not found") != std::string::npos);
  CHECK(err.str().find("apt-get install ffmpeg") != std::string::npos);
  CHECK(std::filesystem::exists(run / "frames" / "density.ffconcat"));

  std::ostringstream out2, err2;
  options.field = "";
  CHECK(animate(options, out2, err2) == 1);  // two fields: which one?
  CHECK(err2.str().find("--field") != std::string::npos);
}
