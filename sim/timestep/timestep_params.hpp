// The [timestep] scene section, owned by the timestep room: which rule caps the step before the
// method's CFL limit (plain CFL, or the start-up schedule of Myers et al. 2024, sec. 5, Eq. 25),
// its parameter list (single source of the keys, defaults and docs), reader and writer.
// Registered in scene_sections() by the scene module.
//
// Included by scene/scene.hpp (Scene::timestep), so it must not include scene.hpp.
#pragma once

#include <string_view>

#include "scene/param_spec.hpp"

namespace blast {

enum class TimestepRule {
  cfl,    ///< the method's CFL step, with [fvm] first_step_factor and max_dt_growth
  paper,  ///< Eq. 25: dt <= dt_initial * n^2 on step n (from 1) while t < schedule_end
};

struct TimestepParams {
  TimestepRule rule = TimestepRule::cfl;
  double dt_initial = 0.0;       ///< paper: the first step (6.25e-11 s for 1 kt, 3.125e-11 s for 10 kt)
  double schedule_end = 1.8e-5;  ///< paper: the cap applies while t < this (18 us)
  friend bool operator==(const TimestepParams&, const TimestepParams&) = default;
};

class SectionReader;
class SectionWriter;

/// The [timestep] keys: schedule, dt_initial, schedule_end.
const SectionSpec& timestep_section();

/// Reads and validates [timestep]; problems go to the reader's log.
TimestepParams read_timestep_params(SectionReader& in);

/// Writes every [timestep] key (dt_initial only with the paper's rule).
void write_timestep_params(const TimestepParams& params, SectionWriter& out);

/// Scene-file name of the rule: "cfl" / "paper".
std::string_view timestep_rule_name(TimestepRule rule);

}  // namespace blast
