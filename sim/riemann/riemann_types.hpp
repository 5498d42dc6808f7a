// The one-dimensional Riemann problem normal to a face (or along a particle pair), shared by the
// finite-volume solver and GSPH. A state carries a passive tangential velocity that is advected
// with the contact (Toro, sec. 4.8).
#pragma once

namespace blast {

/// State on one side of a face, in the face's frame: normal velocity along +n.
struct RiemannState {
  double density = 0.0;
  double normal_velocity = 0.0;
  double tangential_velocity = 0.0;
  double pressure = 0.0;
};

/// The star region between the left and right non-linear waves (Toro, sec. 4.2).
struct StarState {
  double pressure = 0.0;
  double velocity = 0.0;  ///< contact speed u*
};

/// Flux of (mass, normal momentum, tangential momentum, total energy) through the face.
struct RiemannFlux {
  double mass = 0.0;
  double normal_momentum = 0.0;
  double tangential_momentum = 0.0;
  double energy = 0.0;
};

enum class RiemannSolverKind { exact, hllc };

}  // namespace blast
