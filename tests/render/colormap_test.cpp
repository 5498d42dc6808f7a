// Colour maps: the sampled matplotlib tables at their ends and samples, perceptual order
// (CIE L* rises monotonically along viridis, inferno, magma and grey; the cool-warm map is dark
// at both ends and lightest in the middle), reversal, and the t -> entry rule.
#include "render/colormap.hpp"

#include <catch2/catch.hpp>

using namespace blast;
using namespace blast::render;

TEST_CASE("colour tables start and end on the published colours", "[render]") {
  const Colormap viridis(ColormapName::viridis);
  CHECK(viridis.at(0.0) == Rgba{68, 1, 84, 255});     // #440154
  CHECK(viridis.at(1.0) == Rgba{253, 231, 37, 255});  // #fde725
  const Colormap inferno(ColormapName::inferno);
  CHECK(inferno.at(0.0) == Rgba{0, 0, 4, 255});
  CHECK(inferno.at(1.0) == Rgba{252, 255, 164, 255});
  const Colormap magma(ColormapName::magma);
  CHECK(magma.at(1.0) == Rgba{252, 253, 191, 255});
  const Colormap grey(ColormapName::grey);
  CHECK(grey.at(0.0) == Rgba{0, 0, 0, 255});
  CHECK(grey.at(1.0) == Rgba{255, 255, 255, 255});
  // Moreland's cool-warm: blue (59, 76, 192), white-ish (221, 221, 221), red (180, 4, 38).
  const Colormap coolwarm(ColormapName::coolwarm);
  CHECK(coolwarm.at(0.0) == Rgba{59, 76, 192, 255});
  CHECK(coolwarm.at(1.0) == Rgba{180, 4, 38, 255});
  const Rgba middle = coolwarm.table()[127];
  CHECK(std::abs(middle.r - 221) <= 3);
  CHECK(std::abs(middle.g - 221) <= 3);
  CHECK(std::abs(middle.b - 221) <= 3);
}

TEST_CASE("sequential maps rise in lightness, cool-warm peaks in the middle", "[render]") {
  for (ColormapName name :
       {ColormapName::viridis, ColormapName::inferno, ColormapName::magma, ColormapName::grey}) {
    INFO(colormap_name(name));
    const Colormap map(name);
    for (int k = 1; k < Colormap::k_size; ++k) {
      // 8-bit rounding allows tiny dips between neighbouring entries.
      CHECK(lightness(map.table()[k]) >= lightness(map.table()[k - 1]) - 0.3);
    }
    CHECK(lightness(map.table().back()) - lightness(map.table().front()) > 60.0);
  }
  const Colormap coolwarm(ColormapName::coolwarm);
  double lightest = 0.0;
  int where = 0;
  for (int k = 0; k < Colormap::k_size; ++k) {
    if (lightness(coolwarm.table()[k]) > lightest) {
      lightest = lightness(coolwarm.table()[k]);
      where = k;
    }
  }
  CHECK(std::abs(where - 127) <= 3);
}

TEST_CASE("reversed maps run backwards, t maps to the nearest entry", "[render]") {
  const Colormap forward(ColormapName::magma), backward(ColormapName::magma, true);
  for (int k = 0; k < Colormap::k_size; ++k) {
    CHECK(forward.table()[k] == backward.table()[Colormap::k_size - 1 - k]);
  }
  CHECK(Colormap::index(-1.0) == 0);
  CHECK(Colormap::index(std::nan("")) == 0);
  CHECK(Colormap::index(0.5) == 128);  // round(127.5)
  CHECK(Colormap::index(100.0 / 255.0) == 100);
  CHECK(Colormap::index(2.0) == 255);
}
