// The state writer as an observer of the run: at the outputs the scene's [states] block asks
// for, it writes runs/<scene>/states/state_<step>.h5 and rewrites states.xdmf, both atomically.
// Always written: the initial state, the final one, the state at an interruption (SIGINT /
// SIGTERM) and, with wall_interval, a restart state whenever that much wall time has passed.
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include "io/state_writer.hpp"
#include "io/xdmf_writer.hpp"
#include "run/observer.hpp"
#include "run/time_control.hpp"

namespace blast {

class StateObserver final : public Observer {
 public:
  /// Writes into `states_dir` (created if needed). For a resumed run, `resumed_from` is the
  /// step it continues from: the states already there up to that step stay in states.xdmf.
  StateObserver(std::filesystem::path states_dir, const Scene& scene,
                std::optional<long> resumed_from = std::nullopt);

  [[nodiscard]] std::string name() const override { return "states"; }
  void on_start(const RunView& view) override;
  void on_step(const RunView& view) override;
  void on_output(const RunView& view) override;
  void on_finish(const RunView& view, const RunOutcome& outcome) override;

  [[nodiscard]] int states_written() const { return written_; }

 private:
  void write(const RunView& view);
  /// Whether the output at view.time is one that every_outputs asks for.
  [[nodiscard]] bool wanted(const RunView& view) const;

  std::filesystem::path dir_;
  StateControls controls_;
  StateWriteOptions options_;
  OutputSchedule schedule_;
  double end_time_;
  std::optional<long> resumed_from_;
  std::vector<XdmfState> series_;
  long last_step_ = -1;
  double last_wall_ = 0.0;
  int written_ = 0;
};

}  // namespace blast
