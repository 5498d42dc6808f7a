// The [states] section: when HDF5 states are written and how. The list below is the single
// source of the keys, their defaults (which must agree with StateControls' member
// initialisers; a test checks it) and docs.
#include "io/state_params.hpp"

#include "scene/section_io.hpp"

namespace blast {

const SectionSpec& states_section() {
  static const SectionSpec spec{
      "states",
      "HDF5 states (runs/<name>/states/state_<step>.h5 + states.xdmf) for ParaView, "
      "`blast replay` and `blast run --resume`.",
      false,
      {boolean_param("enabled", "false", "write a state at the outputs"),
       integer_param("compression", "0", "-",
                     "0: none; 1-9: shuffle + gzip at that level (smaller, ~10x slower to write)",
                     in_range({0.0, true}, {9.0, true})),
       boolean_param("primitives", "false", "also write velocity_x, velocity_y and pressure"),
       integer_param("every_outputs", "1", "-",
                     "a state at every n-th output time; the first, the last, those at the "
                     "[output] times and an interrupted run's are always written",
                     at_least(1.0)),
       real_param("wall_interval", k_unset, "time [s]",
                  "also a restart state whenever this much wall-clock time has passed since the "
                  "last one",
                  greater_than(0.0))},
      {}};
  return spec;
}

StateControls read_state_controls(SectionReader& in) {
  StateControls s;
  s.enabled = in.boolean("enabled");
  s.compression = in.small_integer("compression");
  s.primitives = in.boolean("primitives");
  s.every_outputs = in.small_integer("every_outputs");
  s.wall_interval = in.optional_real("wall_interval");
  return s;
}

void write_state_controls(const StateControls& s, SectionWriter& out) {
  out.boolean("enabled", s.enabled);
  out.integer("compression", s.compression);
  out.boolean("primitives", s.primitives);
  out.integer("every_outputs", s.every_outputs);
  if (s.wall_interval) out.real("wall_interval", *s.wall_interval);
}

}  // namespace blast
