// See run_log.hpp.
#include "io/run_log.hpp"

#include <omp.h>
#include <unistd.h>

#include <chrono>
#include <ctime>
#include <sstream>

#include "io/run_directory.hpp"

#ifndef BLAST_PROJECT_VERSION
#define BLAST_PROJECT_VERSION "unknown"
#endif
#ifndef BLAST_BUILD_FLAGS
#define BLAST_BUILD_FLAGS ""
#endif

namespace blast {

const char* git_revision();  // generated at build time (sim/io/git_revision.cmake)

std::string code_version() { return std::string(BLAST_PROJECT_VERSION) + "-" + git_revision(); }

std::string build_description() {
  std::ostringstream out;
  out << "g++ " << __VERSION__ << ", flags " << BLAST_BUILD_FLAGS;
  return out.str();
}

RunLog::RunLog(std::filesystem::path path, std::vector<std::string> observer_names)
    : path_(std::move(path)), observer_names_(std::move(observer_names)) {}

std::string RunLog::header(const RunView& view) const {
  std::ostringstream out;
  char host[256] = "?";
  ::gethostname(host, sizeof host - 1);
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char date[64];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&now));
  out << "scene        " << view.scene.name << " (" << view.scene.source_path << ")\n"
      << "description  " << view.scene.description << "\n"
      << "started      " << date << " on " << host << "\n"
      << "code         " << code_version() << "\n"
      << "build        " << build_description() << "\n"
      << "threads      " << omp_get_max_threads() << " (OpenMP)\n"
      << "method       " << view.simulation.method_name() << "\n";
  for (const PlanItem& item : view.simulation.plan()) {
    out << "  " << item.what << ": " << item.detail << "\n";
  }
  out << "observers   ";
  for (const auto& n : observer_names_) out << " " << n;
  out << "\n";
  const auto& events = view.simulation.events();
  if (!events.empty()) {
    out << "events\n";
    for (const auto& e : events) out << "  " << e << "\n";
  }
  return out.str();
}

void RunLog::on_start(const RunView& view) {
  events_logged_ = view.simulation.events().size();
  write_file_atomically(path_, header(view) + "status       running\n");
}

void RunLog::on_step(const RunView& view) {
  // Events are rare (a growing domain grows a dozen times in a run): rewrite the log for each.
  if (view.simulation.events().size() == events_logged_) return;
  events_logged_ = view.simulation.events().size();
  write_file_atomically(path_, header(view) + "status       running\n");
}

void RunLog::on_finish(const RunView& view, const RunOutcome& outcome) {
  std::ostringstream out;
  out.precision(9);
  out << header(view);
  out << "status       "
      << (outcome.completed     ? "completed"
          : outcome.interrupted ? "interrupted"
          : outcome.failure.empty() ? "stopped at max_steps"
                                    : "FAILED")
      << "\n"
      << "final time   " << view.time << " after " << view.step << " steps\n"
      << "wall time    " << view.wall_seconds << " s\n";
  if (!outcome.failure.empty()) out << "failure      " << outcome.failure << "\n";
  out << "wall time by phase\n";
  const auto percent = [&](double seconds) {
    return view.wall_seconds > 0.0 ? 100.0 * seconds / view.wall_seconds : 0.0;
  };
  const std::string step_phase = view.simulation.step_phase_name();
  for (const auto& [phase, seconds] : outcome.phase_seconds) {
    out << "  " << phase << ": " << seconds << " s (" << percent(seconds) << "%)\n";
    if (phase != step_phase) continue;
    // Inside the step, as the method times it (per-phase timers, user-asks.md item 11).
    for (const auto& [part, part_seconds] : view.simulation.step_phases()) {
      out << "    " << part << ": " << part_seconds << " s (" << percent(part_seconds) << "%)\n";
    }
  }
  out << "counters\n";
  for (const auto& [what, value] : view.simulation.counters()) {
    out << "  " << what << ": " << value << "\n";
  }
  write_file_atomically(path_, out.str());
}

}  // namespace blast
