// See timestep_schedule.hpp.
#include "timestep/timestep_schedule.hpp"

namespace blast {

std::optional<double> scheduled_dt_cap(const TimestepParams& params, double time, long step) {
  if (params.rule != TimestepRule::paper || !(time < params.schedule_end)) return std::nullopt;
  // Eq. 25 with the step numbered from 1, so that the first step is dt_initial itself.
  const double n = static_cast<double>(step) + 1.0;
  return params.dt_initial * n * n;
}

}  // namespace blast
