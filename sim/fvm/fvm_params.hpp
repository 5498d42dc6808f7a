// The [fvm] scene section, owned by the finite-volume module: its parameter list (the single
// source of the keys, defaults, docs and constraints), its reader and its writer. Registered in
// scene_sections() by the scene module.
#pragma once

#include <string_view>

#include "scene/param_spec.hpp"
#include "scene/scene.hpp"

namespace blast {

class SectionReader;
class SectionWriter;

/// The [fvm] keys: riemann, limiter, cfl, flattening*, artificial_viscosity, ...
const SectionSpec& fvm_section();

/// Reads and validates [fvm]; problems go to the reader's log.
FvmParams read_fvm_params(SectionReader& in);

/// Writes every [fvm] key with its value.
void write_fvm_params(const FvmParams& params, SectionWriter& out);

/// Scene-file names of the choices: "hllc" / "exact", "mc" / "mc4".
std::string_view riemann_solver_name(RiemannSolverKind kind);
std::string_view slope_limiter_name(SlopeLimiter limiter);

}  // namespace blast
