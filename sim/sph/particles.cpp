// See particles.hpp.
#include "sph/particles.hpp"

#include <type_traits>

namespace blast::sph {

void ParticleArrays::permute(const std::vector<std::uint32_t>& order) {
  PermuteScratch scratch;
  permute(order, scratch);
}

void ParticleArrays::permute(const std::vector<std::uint32_t>& order, PermuteScratch& scratch) {
  const std::size_t n = order.size();
  for_each_array([&](auto& a) {
    using T = typename std::decay_t<decltype(a)>::value_type;
    std::vector<T>& sorted = [&]() -> std::vector<T>& {
      if constexpr (std::is_same_v<T, double>) {
        return scratch.real;
      } else if constexpr (std::is_same_v<T, std::int64_t>) {
        return scratch.integer;
      } else {
        return scratch.tag;
      }
    }();
    sorted.resize(a.size());
#pragma omp parallel for schedule(static) if (static_cast <long>(n) >= kParallelSimpleLoops)
    for (std::size_t k = 0; k < n; ++k) sorted[k] = a[order[k]];
    for (std::size_t k = n; k < a.size(); ++k) sorted[k] = a[k];
    a.swap(sorted);
  });
}

void ParticleArrays::compact(const std::vector<char>& keep, std::size_t count) {
  for_each_array([&](auto& a) {
    std::size_t out = 0;
    for (std::size_t k = 0; k < count; ++k) {
      if (keep[k]) a[out++] = a[k];
    }
    a.resize(out);
  });
}

}  // namespace blast::sph
