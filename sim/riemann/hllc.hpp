// HLLC approximate Riemann solver (Toro, 3rd ed., chapter 10): pressure-based wave-speed
// estimates (sec. 10.5.2, eqs. 10.59-10.61) from the adaptive PVRS / two-rarefaction / two-shock
// star pressure (sec. 9.5.1), contact speed S* (eq. 10.37), star fluxes (eqs. 10.38-10.39).
#pragma once

#include "riemann/riemann_types.hpp"

namespace blast {

/// Star pressure estimate and contact speed S* as HLLC sees them (for GSPH's HLLC option).
[[nodiscard]] StarState hllc_star_state(const RiemannState& left, const RiemannState& right,
                                        double gamma);

/// HLLC numerical flux through the face.
[[nodiscard]] RiemannFlux hllc_flux(const RiemannState& left, const RiemannState& right,
                                    double gamma);

}  // namespace blast
