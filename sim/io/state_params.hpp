// The [states] scene section, owned by the state writer: its parameter list (the single source
// of keys, defaults, docs and constraints), reader and writer. Pure scene-model code with no
// I/O, compiled into blast_sim (like fvm/fvm_params.cpp) because the scene parser validates
// every section; the HDF5 writer in blast_io reads only the typed StateControls.
#pragma once

#include "scene/param_spec.hpp"
#include "scene/scene.hpp"

namespace blast {

class SectionReader;
class SectionWriter;

/// The [states] keys: enabled, compression, primitives, every_outputs, wall_interval.
const SectionSpec& states_section();

/// Reads and validates [states]; problems go to the reader's log.
StateControls read_state_controls(SectionReader& in);

/// Writes every [states] key with its value.
void write_state_controls(const StateControls& states, SectionWriter& out);

}  // namespace blast
