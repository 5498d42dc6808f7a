// See progress.hpp.
#include "run/progress.hpp"

#include <cstdio>
#include <ostream>

namespace blast {
namespace {

std::string clock_text(double seconds) {
  if (!(seconds >= 0.0) || seconds > 1e8) return "?";
  const long s = static_cast<long>(seconds + 0.5);
  char text[32];
  std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  return text;
}

}  // namespace

ProgressObserver::ProgressObserver(std::ostream& out, double interval_seconds)
    : out_(out), interval_seconds_(interval_seconds) {}

void ProgressObserver::print(const RunView& view) {
  const double end = view.scene.time.end_time;
  const double fraction = end > 0.0 ? view.time / end : 1.0;
  const double steps_per_second = view.wall_seconds > 0.0 ? view.step / view.wall_seconds : 0.0;
  // ETA from the simulated-time rate so far: steps often grow, so this errs on the long side.
  const double eta = fraction > 0.0 ? view.wall_seconds * (1.0 - fraction) / fraction : -1.0;
  char line[256];
  std::snprintf(line, sizeof line,
                "[%s] step %ld  t = %.6g (%5.1f%%)  dt = %.3g (%s)  %.1f steps/s  elapsed %s  "
                "ETA %s\n",
                view.scene.name.c_str(), view.step, view.time, 100.0 * fraction, view.dt,
                to_string(view.limit).c_str(), steps_per_second, clock_text(view.wall_seconds).c_str(),
                clock_text(eta).c_str());
  out_ << line << std::flush;
}

void ProgressObserver::on_step(const RunView& view) {
  if (view.wall_seconds - last_print_ < interval_seconds_) return;
  last_print_ = view.wall_seconds;
  print(view);
}

void ProgressObserver::on_finish(const RunView& view, const RunOutcome& outcome) {
  print(view);
  out_ << "[" << view.scene.name << "] "
       << (outcome.completed     ? "finished"
           : outcome.interrupted ? "interrupted"
           : outcome.failure.empty() ? "stopped"
                                     : "FAILED")
       << " after " << view.step << " steps, " << clock_text(view.wall_seconds) << " wall\n";
}

}  // namespace blast
