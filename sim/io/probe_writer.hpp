// probes.csv: one row per `every_steps` steps and at every output time, with the time, step, dt
// and what limited it, wall time, conserved totals, peak density and its radius, shock radius
// (measured on the grid; SPH alone on its active particles).
// Rows are flushed at each output, so an interrupted run keeps every row written so far.
#pragma once

#include <array>
#include <filesystem>
#include <fstream>

#include "run/observer.hpp"

namespace blast {

class ProbeWriter final : public Observer {
 public:
  /// `append`: a resumed run adds its rows to the existing file (no second header).
  ProbeWriter(const std::filesystem::path& csv_path, const Scene& scene, bool append = false);
  [[nodiscard]] std::string name() const override { return "probes"; }
  void on_start(const RunView& view) override;
  void on_step(const RunView& view) override;
  void on_output(const RunView& view) override;
  void on_finish(const RunView& view, const RunOutcome& outcome) override;

  /// The centre used for radii: the probes' centre, else the first circle, else the domain's.
  [[nodiscard]] static std::array<double, 2> blast_center(const Scene& scene);

 private:
  void write_row(const RunView& view);
  std::filesystem::path path_;
  std::ofstream out_;
  std::array<double, 2> center_;
  long every_steps_;
  long last_row_step_ = -1;
  bool append_ = false;
};

}  // namespace blast
