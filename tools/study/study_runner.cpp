// See study_runner.hpp.
#include "study/study_runner.hpp"
#include "methods/simulation_factory.hpp"

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <map>
#include <memory>
#include <mutex>
#include <ostream>
#include <thread>

#include <omp.h>

#include "run/run_loop.hpp"
#include "scene/scene_error.hpp"

namespace blast::tools {
namespace {

/// Counts the particles after every step (the hybrid's number changes as the shock moves).
class ParticleCounter final : public Observer {
 public:
  [[nodiscard]] std::string name() const override { return "particle count"; }
  void on_start(const RunView& v) override { count(v); }
  void on_step(const RunView& v) override { count(v); }
  long most = 0;

 private:
  void count(const RunView& v) {
    if (auto p = v.simulation.particles()) most = std::max(most, static_cast<long>(p->count));
  }
};

/// Asks the run loop to stop once `limit` seconds have passed, unless cancelled first.
class Watchdog {
 public:
  explicit Watchdog(std::optional<double> limit) {
    if (!limit) return;
    thread_ = std::thread([this, seconds = *limit] {
      std::unique_lock lock(mutex_);
      if (!done_.wait_for(lock, std::chrono::duration<double>(seconds), [this] { return over_; })) {
        fired_ = true;
        request_stop();
      }
    });
  }
  ~Watchdog() { cancel(); }
  void cancel() {
    {
      std::lock_guard lock(mutex_);
      over_ = true;
    }
    done_.notify_all();
    if (thread_.joinable()) thread_.join();
  }
  [[nodiscard]] bool fired() const { return fired_; }

 private:
  std::mutex mutex_;
  std::condition_variable done_;
  bool over_ = false;
  bool fired_ = false;
  std::thread thread_;
};

std::string number(double v, const char* format = "%.3g") {
  char text[32];
  std::snprintf(text, sizeof text, format, v);
  return text;
}

/// The answer of a blast at `time`, computed once per end time (the radial solver is not free).
class Answers {
 public:
  explicit Answers(const Study& study) : study_(study) {}
  const RadialAnswer& at(const Scene& scene, double time, double& wall_seconds) {
    auto it = cache_.find(time);
    if (it != cache_.end()) return it->second;
    const auto start = std::chrono::steady_clock::now();
    RadialAnswer answer = study_.reference == StudyReference::radial
                              ? radial_solver_answer(scene, time, study_.radial_cells)
                              : sedov_answer(scene, time);
    wall_seconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return cache_.emplace(time, std::move(answer)).first->second;
  }

 private:
  const Study& study_;
  std::map<double, RadialAnswer> cache_;
};

}  // namespace

double PointResult::error(StudyError which) const {
  std::optional<double> e;
  switch (which) {
    case StudyError::density_l1:
      e = errors.density_l1;
      break;
    case StudyError::shock_radius:
      e = errors.shock_radius;
      break;
    case StudyError::profile_l1:
      e = errors.profile_l1;
      break;
  }
  return ok() && e ? *e : NAN;
}

namespace {

/// One run of a point: the simulation is built and run under the meter, and kept for the
/// error measurement. `interrupted` is set when SIGINT / SIGTERM stopped it.
struct Run {
  PointResult result;
  std::unique_ptr<Simulation> simulation;
  RunSummary summary;
  bool interrupted = false;
};

Run run_once(const Study& study, const Scene& scene, const StudyPoint& point) {
  Run run;
  run.result.point = point;
  PointResult& result = run.result;
  std::vector<std::unique_ptr<Observer>> observers;
  observers.push_back(std::make_unique<ParticleCounter>());
  const auto& counter = static_cast<const ParticleCounter&>(*observers.front());
  clear_stop_request();
  {
    const ResourceMeter meter;
    Watchdog watchdog(study.point_wall_limit);
    try {
      run.simulation = make_simulation(scene);
    } catch (const std::exception& e) {
      result.status = std::string("failed: set-up: ") + e.what();
    }
    if (run.simulation) try {
        run.summary = run_simulation(scene, *run.simulation, observers);
      } catch (const std::exception& e) {
        // The run loop reports non-physical states itself; this is what escaped it.
        result.status = std::string("failed: during the run: ") + e.what();
      }
    watchdog.cancel();
    result.cost = meter.finish();
    if (result.ok() && run.summary.outcome.interrupted) {
      result.status = watchdog.fired() ? "stopped: over the wall limit of " +
                                             number(*study.point_wall_limit, "%g") + " s"
                                       : "stopped: interrupted";
      run.interrupted = !watchdog.fired();
    }
  }
  result.steps = run.summary.steps;
  result.time = run.summary.time;
  result.particles_max = counter.most;
  if (run.simulation) {
    if (auto grid = run.simulation->grid()) {
      result.cells = static_cast<long>(grid->geometry->nx) * grid->geometry->ny;
    }
  }
  if (result.ok() && !run.summary.outcome.failure.empty()) {
    result.status = "failed: " + run.summary.outcome.failure;
  } else if (result.ok() && !run.summary.outcome.completed) {
    result.status = "failed: stopped at step " + std::to_string(run.summary.steps) +
                    " before the end time (max_steps)";
  }
  return run;
}

}  // namespace

StudyResults run_study(const Study& study, std::ostream& progress) {
  StudyResults results;
  Answers answers(study);
  omp_set_num_threads(study.threads);
  const std::vector<StudyPoint> points = study_points(study);
  for (std::size_t k = 0; k < points.size(); ++k) {
    PointResult result;
    result.point = points[k];
    progress << "[" << k + 1 << "/" << points.size() << "] " << result.point.label << " ..."
             << std::flush;
    try {
      const Scene scene = point_scene(study, result.point);
      Run best = run_once(study, scene, result.point);
      for (int r = 1; r < study.repeats && best.result.ok(); ++r) {
        Run again = run_once(study, scene, result.point);
        if (!again.result.ok()) {
          best = std::move(again);
          break;
        }
        if (again.result.cost.wall_seconds < best.result.cost.wall_seconds) best = std::move(again);
      }
      result = best.result;
      results.interrupted = best.interrupted;
      if (result.ok()) {
        const double time = best.summary.time;
        if (scene.reference.kind == ReferenceKind::riemann &&
            study.reference == StudyReference::scene) {
          result.errors.density_l1 = tube_density_l1(scene, *best.simulation, time);
          results.answer_name = "exact Riemann solution";
        } else {
          const RadialAnswer& answer = answers.at(scene, time, results.answer_wall_seconds);
          results.answer_name = answer.name;
          result.errors = blast_errors(scene, *best.simulation, answer);
        }
      }
    } catch (const std::exception& e) {
      result.status = std::string("failed: ") + e.what();
    }
    progress << " " << (result.ok() ? "" : result.status + ", ") << number(result.cost.wall_seconds)
             << " s wall, " << result.steps << " steps";
    if (result.cells) progress << ", " << result.cells << " cells";
    if (result.particles_max) progress << ", " << result.particles_max << " particles";
    if (result.ok()) {
      progress << ", " << study_error_name(study.error) << " " << number(result.error(study.error));
    }
    progress << std::endl;
    results.points.push_back(std::move(result));
    if (results.interrupted) break;
  }
  return results;
}

}  // namespace blast::tools
