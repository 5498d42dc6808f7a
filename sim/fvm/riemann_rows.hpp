// Riemann fluxes for a row of faces at a time, for the CTU sweeps (fvm/ctu_rows.hpp). A row
// call replaces a call per face through a function pointer, and lets HLLC vectorise.
#pragma once

#include "riemann/riemann_types.hpp"

namespace blast {

/// Primitive states of a row of faces (or cells) in the face frame, one array per variable;
/// [i] is face i of the row, and i may be negative (the arrays start before the row's first face).
struct FaceStateRow {
  double* density = nullptr;
  double* normal_velocity = nullptr;
  double* tangential_velocity = nullptr;
  double* pressure = nullptr;

  [[nodiscard]] RiemannState at(int i) const {
    return {density[i], normal_velocity[i], tangential_velocity[i], pressure[i]};
  }
  void set(int i, const RiemannState& s) const {
    density[i] = s.density;
    normal_velocity[i] = s.normal_velocity;
    tangential_velocity[i] = s.tangential_velocity;
    pressure[i] = s.pressure;
  }
  /// The same row seen from `shift` faces further on: shifted(1)[i] is this row's [i + 1].
  [[nodiscard]] FaceStateRow shifted(int shift) const {
    return {density + shift, normal_velocity + shift, tangential_velocity + shift,
            pressure + shift};
  }
};

/// Fluxes through a row of faces in the face frame (normal, tangential momentum).
struct FaceFluxRow {
  double* mass = nullptr;
  double* normal_momentum = nullptr;
  double* tangential_momentum = nullptr;
  double* energy = nullptr;

  void set(int i, const RiemannFlux& f) const {
    mass[i] = f.mass;
    normal_momentum[i] = f.normal_momentum;
    tangential_momentum[i] = f.tangential_momentum;
    energy[i] = f.energy;
  }
  [[nodiscard]] FaceFluxRow shifted(int shift) const {
    return {mass + shift, normal_momentum + shift, tangential_momentum + shift, energy + shift};
  }
};

/// out[i] = hllc_flux(left[i], right[i], gamma) for i in [begin, end), bit for bit. The common
/// case (PVRS star-pressure estimate, ordered wave fan) is computed here, branch-free, so that
/// it vectorises; every other face is passed to hllc_flux itself.
void hllc_flux_row(const FaceStateRow& left, const FaceStateRow& right, int begin, int end,
                   double gamma, const FaceFluxRow& out);

/// out[i] = exact_flux(left[i], right[i], gamma) for i in [begin, end).
void exact_flux_row(const FaceStateRow& left, const FaceStateRow& right, int begin, int end,
                    double gamma, const FaceFluxRow& out);

using FluxRowFunction = void (*)(const FaceStateRow&, const FaceStateRow&, int, int, double,
                                 const FaceFluxRow&);

/// The row function of a solver kind.
[[nodiscard]] FluxRowFunction flux_row_function(RiemannSolverKind kind);

}  // namespace blast
