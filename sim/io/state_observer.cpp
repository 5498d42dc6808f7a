// See state_observer.hpp.
#include "io/state_observer.hpp"

#include <algorithm>
#include <stdexcept>

#include "io/state_directory.hpp"
#include "io/state_reader.hpp"

namespace blast {

StateObserver::StateObserver(std::filesystem::path states_dir, const Scene& scene,
                             std::optional<long> resumed_from)
    : dir_(std::move(states_dir)),
      controls_(scene.states),
      options_{scene.states.compression, scene.states.primitives, true},
      schedule_(scene.output, scene.time.end_time),
      end_time_(scene.time.end_time),
      resumed_from_(resumed_from) {
  std::error_code error;
  std::filesystem::create_directories(dir_, error);
  if (error) {
    throw std::runtime_error("cannot create " + dir_.string() + ": " + error.message());
  }
}

void StateObserver::on_start(const RunView& view) {
  last_wall_ = view.wall_seconds;
  if (!resumed_from_) return;
  // Keep the earlier states of the run in the series; newer files (from a state that did not
  // read back) are replaced as the run reaches their steps again.
  for (const StateFileEntry& f : list_state_files(dir_)) {
    if (f.step > *resumed_from_) continue;
    try {
      series_.push_back({f.path.filename().string(), read_state_header(f.path)});
    } catch (const StateFileError&) {
      // A damaged older state is left out of states.xdmf rather than stopping the run.
    }
  }
  last_step_ = *resumed_from_;
}

bool StateObserver::wanted(const RunView& view) const {
  if (view.time >= end_time_) return true;
  const auto& times = schedule_.times();
  const auto at = std::find(times.begin(), times.end(), view.time);
  // Not an output time: the start or an interruption, always written.
  if (at == times.end()) return true;
  // The listed output times (the paper's lineout times) are wanted whatever the thinning.
  if (schedule_.listed(view.time)) return true;
  const long number = static_cast<long>(at - times.begin()) + 1;
  return number % controls_.every_outputs == 0;
}

void StateObserver::on_step(const RunView& view) {
  if (controls_.wall_interval && view.wall_seconds - last_wall_ >= *controls_.wall_interval) {
    write(view);
  }
}

void StateObserver::on_output(const RunView& view) {
  if (view.step != last_step_ && wanted(view)) write(view);
}

void StateObserver::on_finish(const RunView& view, const RunOutcome& outcome) {
  // A run stopped by max_steps ends between outputs: its last state is still a restart point.
  // A failed run's state is not physical and must not become one.
  if (outcome.failure.empty() && view.step != last_step_) write(view);
}

void StateObserver::write(const RunView& view) {
  const std::string name = state_file_name(view.step);
  const std::filesystem::path path = dir_ / name;
  write_state_file(path, state_record(view), options_);
  // The series describes the file as it reads back, so states.xdmf never names a dataset
  // that is not there.
  XdmfState entry{name, read_state_header(path)};
  std::erase_if(series_, [&](const XdmfState& s) { return s.header.step >= view.step; });
  series_.push_back(std::move(entry));
  write_xdmf(dir_ / "states.xdmf", series_);
  last_step_ = view.step;
  last_wall_ = view.wall_seconds;
  ++written_;
}

}  // namespace blast
