// SIGINT to a running `blast run`: it stops after the step in progress with exit code 4, every
// state it wrote reads back completely (no half-written file, no temporary left), and `blast
// run --resume` takes it to the end, bit-identical to a run that was never interrupted.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <fstream>
#include <thread>

#include "io/state_directory.hpp"
#include "io/state_reader.hpp"
#include "io_test_util.hpp"

using namespace blast;
using namespace blast::test;

namespace {

/// Starts `blast ARGS...` with its output into `log`; returns the child's pid.
pid_t start_blast(const std::vector<std::string>& arguments, const fs::path& log) {
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    std::vector<char*> argv;
    std::string program = BLAST_EXECUTABLE;
    argv.push_back(program.data());
    std::vector<std::string> copies = arguments;
    for (auto& a : copies) argv.push_back(a.data());
    argv.push_back(nullptr);
    if (std::FILE* out = std::freopen(log.c_str(), "w", stdout)) ::dup2(::fileno(out), 2);
    ::execv(program.c_str(), argv.data());
    ::_exit(127);
  }
  return pid;
}

int wait_exit_code(pid_t pid) {
  int status = 0;
  REQUIRE(::waitpid(pid, &status, 0) == pid);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST_CASE("SIGINT stops blast run with complete states and --resume finishes it", "[io]") {
  const fs::path dir = fresh_directory("sigint");
  // The io-blast scene, finer (100 x 100) and with a state at every 1/30 of the run: long enough (a few
  // hundred steps) that the signal arrives mid-run, with outputs before and after it.
  std::string text = blast_scene_text();
  text.replace(text.find("cell_size = 0.025"), 17, "cell_size = 0.01");
  text.replace(text.find("times = [0.01, 0.02, 0.03, 0.045]"), 33, "interval = 0.002");
  std::ofstream(dir / "io-blast.toml") << text;
  const std::string scene = (dir / "io-blast.toml").string();

  const pid_t pid = start_blast({"run", scene, "--quiet", "--output", (dir / "parts").string()},
                                dir / "interrupted.log");
  const fs::path states = dir / "parts" / "io-blast" / "states";
  // Wait for the third state (the initial one and two outputs), then interrupt.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  while (std::chrono::steady_clock::now() < deadline &&
         (!fs::exists(states) || list_state_files(states).size() < 3)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  REQUIRE(::kill(pid, SIGINT) == 0);
  const int code = wait_exit_code(pid);
  const std::string log = read_text(dir / "interrupted.log");
  INFO(log);
  REQUIRE(code == 4);  // stopped by the signal, not finished (it would be 0)
  CHECK_THAT(log, Catch::Contains("interrupted at step"));

  // Every file in states/ is a complete state; nothing temporary is left behind.
  const auto written = list_state_files(states);
  REQUIRE(written.size() >= 3);
  for (const auto& entry : fs::directory_iterator(states)) {
    const std::string name = entry.path().filename().string();
    CHECK(name.find(".tmp") == std::string::npos);
  }
  double last_time = 0.0;
  for (const auto& state : written) {
    INFO(state.path.string());
    const LoadedState loaded = read_state_file(state.path);
    CHECK(loaded.snapshot.step == state.step);
    REQUIRE(loaded.snapshot.grid);
    CHECK(loaded.snapshot.grid->density.size() == 100u * 100u);
    last_time = loaded.snapshot.time;
  }
  CHECK(last_time < 0.06);  // the interrupted run did not reach the end

  // Resume to the end, and compare with a run that was never interrupted.
  const pid_t resumed =
      start_blast({"run", "--quiet", "--resume", (dir / "parts" / "io-blast").string()},
                  dir / "resumed.log");
  INFO(read_text(dir / "resumed.log"));
  REQUIRE(wait_exit_code(resumed) == 0);
  const pid_t whole = start_blast({"run", scene, "--quiet", "--output", (dir / "whole").string()},
                                  dir / "whole.log");
  REQUIRE(wait_exit_code(whole) == 0);
  const auto parts_end = list_state_files(states).back();
  const auto whole_end = list_state_files(dir / "whole" / "io-blast" / "states").back();
  CHECK(parts_end.step == whole_end.step);
  const LoadedState a = read_state_file(parts_end.path), b = read_state_file(whole_end.path);
  CHECK(a.snapshot.time == Approx(0.06).epsilon(1e-12));
  require_identical(a.snapshot, b.snapshot);
}
