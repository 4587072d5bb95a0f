#include "engine/scan.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "tests/engine/test_scene.h"

namespace photomodel {
namespace {

TEST(ScanTest, XyScanPeaksAtTheTruePosition) {
  const auto& s = testing::SharedScene();
  const FitnessEvaluator fitness(s.model, s.prepared, FitnessOptions{});
  const XyScan scan = ScanXy([&](const Pose& p) { return fitness.F(p); }, s.truth,
                             Axis{s.truth.x_mm - 40, s.truth.x_mm + 40, 4},
                             Axis{s.truth.y_mm - 40, s.truth.y_mm + 40, 4});
  ASSERT_EQ(scan.x_mm.size(), 21u);
  ASSERT_EQ(scan.y_mm.size(), 21u);
  size_t best_x = 0, best_y = 0;
  for (size_t iy = 0; iy < scan.y_mm.size(); ++iy)
    for (size_t ix = 0; ix < scan.x_mm.size(); ++ix)
      if (scan.values[iy][ix] > scan.values[best_y][best_x]) {
        best_x = ix;
        best_y = iy;
      }
  EXPECT_NEAR(scan.x_mm[best_x], s.truth.x_mm, 4.01);
  EXPECT_NEAR(scan.y_mm[best_y], s.truth.y_mm, 4.01);
}

TEST(ScanTest, AngleScanPeaksAtZeroAndIsLowAtTheFlip) {
  const auto& s = testing::SharedScene();
  const FitnessEvaluator fitness(s.model, s.prepared, FitnessOptions{});
  const AngleScan scan =
      ScanAngle([&](const Pose& p) { return fitness.F(p); }, s.truth, RotationAxis::kZ, Axis{-180, 180, 5});
  const size_t best = std::max_element(scan.values.begin(), scan.values.end()) - scan.values.begin();
  EXPECT_NEAR(scan.angle_deg[best], 0.0, 1e-9);
  // The demo shirt is not symmetric under a half turn: the flipped pose scores far lower.
  EXPECT_LT(scan.values.front(), 0.6 * scan.values[best]);
}

}  // namespace
}  // namespace photomodel
