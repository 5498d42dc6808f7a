// The particle and cell region tags as the int8 values the hybrid's arrays hold, shared by the
// files of HybridSimulation (hybrid_simulation.cpp, hybrid_deposit.cpp, hybrid_regions.cpp).
#pragma once

#include <cstdint>

#include "run/simulation.hpp"

namespace blast::hybrid_codes {

inline constexpr auto kActive = static_cast<std::int8_t>(ParticleRegion::active);
inline constexpr auto kBoundary = static_cast<std::int8_t>(ParticleRegion::boundary);
inline constexpr auto kInjected = static_cast<std::int8_t>(ParticleRegion::injected);
inline constexpr auto kCellFvm = static_cast<std::int8_t>(CellRegion::fvm_only);
inline constexpr auto kCellActive = static_cast<std::int8_t>(CellRegion::sph_active);

}  // namespace blast::hybrid_codes
