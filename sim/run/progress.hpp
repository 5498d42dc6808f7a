// The heartbeat: a progress line on stderr with step, time, dt, what limits dt, steps per second
// and the estimated time to finish; at most one line per `interval_seconds` of wall time.
#pragma once

#include <iosfwd>

#include "run/observer.hpp"

namespace blast {

class ProgressObserver final : public Observer {
 public:
  explicit ProgressObserver(std::ostream& out, double interval_seconds = 1.0);
  [[nodiscard]] std::string name() const override { return "progress"; }
  void on_step(const RunView& view) override;
  void on_finish(const RunView& view, const RunOutcome& outcome) override;

 private:
  void print(const RunView& view);
  std::ostream& out_;
  double interval_seconds_;
  double last_print_ = -1e300;
};

}  // namespace blast
