// The paper's start-up time-step schedule (Myers et al. 2024, sec. 5, Eq. 25):
//   dt_max = dt_initial * n^2   while t < 18 us   (n = 1, 2, ... the step being taken)
//   dt_max = dt_CFL             after,
// and in both cases dt <= dt_CFL. At the start the CFL step of the charge's gas is too large
// for the scheme to stay accurate (the paper, after CTH); the quadratic cap lets the step grow
// from dt_initial over the first ~100 steps.
#pragma once

#include <optional>

#include "timestep/timestep_params.hpp"

namespace blast {

/// The Eq. 25 cap on the step that starts at `time` and is the run's step number `step` + 1
/// (`step` counts the steps already taken, from 0). Empty when no cap applies: the rule is plain
/// CFL, or `time` has reached schedule_end.
[[nodiscard]] std::optional<double> scheduled_dt_cap(const TimestepParams& params, double time,
                                                     long step);

}  // namespace blast
