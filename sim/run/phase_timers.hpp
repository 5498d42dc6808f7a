// Wall time spent in each phase of a run (method step, time-step estimate, health check, each
// observer), so that a slow run can be diagnosed from its log.
#pragma once

#include <chrono>
#include <string>
#include <utility>
#include <vector>

namespace blast {

class PhaseTimers {
 public:
  using Entry = std::pair<std::string, double>;  ///< phase name, seconds

  /// Adds `seconds` to the phase called `name` (phases keep the order they first appear in).
  void add(const std::string& name, double seconds) {
    for (Entry& e : entries_) {
      if (e.first == name) {
        e.second += seconds;
        return;
      }
    }
    entries_.emplace_back(name, seconds);
  }

  /// Runs `body` and charges its wall time to `name`.
  template <class Body>
  decltype(auto) time(const std::string& name, Body&& body) {
    const auto start = std::chrono::steady_clock::now();
    struct Charge {
      PhaseTimers& timers;
      const std::string& name;
      std::chrono::steady_clock::time_point start;
      ~Charge() {
        timers.add(name,
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      }
    } charge{*this, name, start};
    return body();
  }

  [[nodiscard]] const std::vector<Entry>& entries() const { return entries_; }

 private:
  std::vector<Entry> entries_;
};

}  // namespace blast
