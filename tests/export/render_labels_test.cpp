#include "rrsim/export/render_labels.hpp"

#include <gtest/gtest.h>

#include <random>

namespace rrsim {
namespace {

TEST(RenderLabels, RandomLabelSetsNeverOverlap) {
  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> x(0.0, 800.0), y(0.0, 600.0), w(10.0, 120.0), h(8.0, 30.0);
  for (int trial = 0; trial < 200; ++trial) {
    const LabelBox area{0, 0, 800, 600};
    LabelPlacer placer(area);
    for (int k = 0; k < 10; ++k) placer.block({x(rng), y(rng), x(rng), y(rng)});
    int placed = 0;
    for (int k = 0; k < 80; ++k) {
      const auto box = placer.place({x(rng), y(rng)}, {w(rng), h(rng)}, 5.0);
      if (box) {
        ++placed;
        EXPECT_TRUE(box->inside(area));
      }
    }
    const auto& labels = placer.labels();
    EXPECT_EQ(static_cast<int>(labels.size()), placed);
    for (std::size_t i = 0; i < labels.size(); ++i) {
      for (std::size_t j = i + 1; j < labels.size(); ++j) {
        ASSERT_FALSE(labels[i].overlaps(labels[j])) << "trial " << trial << " labels " << i << " and " << j;
      }
    }
  }
}

TEST(RenderLabels, PlacesNearTheAnchorWhenFree) {
  LabelPlacer placer({0, 0, 500, 500});
  const auto box = placer.place({250, 250}, {40, 12}, 6.0);
  ASSERT_TRUE(box);
  const double cx = 0.5 * (box->x0 + box->x1), cy = 0.5 * (box->y0 + box->y1);
  EXPECT_LT(std::hypot(cx - 250, cy - 250), 40.0);
}

TEST(RenderLabels, ClaimRefusesAnOverlap) {
  LabelPlacer placer({0, 0, 100, 100});
  EXPECT_TRUE(placer.claim({10, 10, 50, 30}));
  EXPECT_FALSE(placer.claim({40, 20, 80, 40}));
  EXPECT_TRUE(placer.claim({50, 10, 90, 30}));  // touching edges do not overlap
}

}  // namespace
}  // namespace rrsim
