// The [timestep] section: the single source of its keys, defaults (equal to TimestepParams'
// initialisers) and docs.
#include "timestep/timestep_params.hpp"

#include <optional>

#include "scene/section_io.hpp"

namespace blast {

const SectionSpec& timestep_section() {
  static const SectionSpec spec{
      "timestep",
      "The rule that caps the time step before the method's CFL limit: plain CFL, or the "
      "paper's start-up schedule (Myers et al. 2024, Eq. 25).",
      false,
      {string_param("schedule", "\"cfl\"",
                    "cfl: the CFL step with [fvm] first_step_factor and max_dt_growth; paper: "
                    "dt <= dt_initial * n^2 on step n = 1, 2, ... while t < schedule_end, then CFL "
                    "(always at most the CFL step)",
                    {"cfl", "paper"}),
       real_param("dt_initial", k_unset, "time [s]",
                  "paper: the first step (6.25e-11 s for 1 kt, 3.125e-11 s for 10 kt)",
                  greater_than(0.0, "required with schedule = \"paper\", only then; < schedule_end")),
       real_param("schedule_end", "1.8e-05", "time [s]",
                  "paper: the n^2 cap applies to steps that start before this time (18 us)",
                  greater_than(0.0))},
      {}};
  return spec;
}

std::string_view timestep_rule_name(TimestepRule rule) {
  return rule == TimestepRule::paper ? "paper" : "cfl";
}

TimestepParams read_timestep_params(SectionReader& in) {
  TimestepParams p;
  p.rule = in.string("schedule") == "paper" ? TimestepRule::paper : TimestepRule::cfl;
  const std::optional<double> dt_initial = in.optional_real("dt_initial");
  p.schedule_end = in.real("schedule_end");
  if (p.rule != TimestepRule::paper) {
    // A dt_initial that would be ignored is a mistake (schedule forgotten), not a no-op.
    if (dt_initial) in.problem("dt_initial", "dt_initial applies only to schedule = \"paper\"");
    return p;
  }
  if (!dt_initial) {
    if (in.valid("dt_initial")) in.section_problem("schedule = \"paper\" needs dt_initial");
    return p;
  }
  p.dt_initial = *dt_initial;
  if (in.valid("schedule_end") && !(p.dt_initial < p.schedule_end)) {
    in.problem("dt_initial", "dt_initial = " + format_real(p.dt_initial) +
                                 " must be < schedule_end = " + format_real(p.schedule_end));
  }
  return p;
}

void write_timestep_params(const TimestepParams& p, SectionWriter& out) {
  out.string("schedule", timestep_rule_name(p.rule));
  if (p.rule == TimestepRule::paper) out.real("dt_initial", p.dt_initial);
  out.real("schedule_end", p.schedule_end);
}

}  // namespace blast
