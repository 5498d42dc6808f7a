// log.txt: provenance (code version, compiler, threads, host), the assembled plan, the method's
// events (e.g. each growth of a growing domain), the scheme's counters (positivity fallbacks)
// and the outcome. Rewritten atomically at the start, at each new event and at the end.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "run/observer.hpp"

namespace blast {

/// The code version (git revision at configure time) and build description.
[[nodiscard]] std::string code_version();
[[nodiscard]] std::string build_description();

class RunLog final : public Observer {
 public:
  RunLog(std::filesystem::path path, std::vector<std::string> observer_names);
  [[nodiscard]] std::string name() const override { return "log"; }
  void on_start(const RunView& view) override;
  void on_step(const RunView& view) override;
  void on_finish(const RunView& view, const RunOutcome& outcome) override;

 private:
  [[nodiscard]] std::string header(const RunView& view) const;
  std::filesystem::path path_;
  std::size_t events_logged_ = 0;
  std::vector<std::string> observer_names_;
};

}  // namespace blast
