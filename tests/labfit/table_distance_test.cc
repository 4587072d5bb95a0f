// The distances of a simulated table to a measured one (labfit/table_distance.h), on hand-made
// grids: the cloth-centred RMS removes exactly each cloth's own level, estimated on the fit cells
// and carried unchanged to the held-out cells, and keeps the overall level.
#include "labfit/table_distance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace photomodel {
namespace {

const std::vector<std::string> kCloths = {"No.1", "No.2", "No.3"};

// Measured values that vary over cloth, light and lux (no structure the offsets could absorb).
FitnessGrid Measured(const std::vector<double>& lux) {
  FitnessGrid g;
  int k = 0;
  for (const std::string light : {"fluorescent", "LED"})
    for (const auto& c : kCloths)
      for (double x : lux) g.push_back({light, c, x, 0.4 + 0.07 * (k++ % 9)});
  return g;
}

// `measured` with `offset(cloth)` added to every value.
FitnessGrid Shifted(const FitnessGrid& measured, const std::function<double(const GridValue&)>& offset) {
  FitnessGrid g = measured;
  for (auto& v : g) v.value += offset(v);
  return g;
}

double ClothOffset(const std::string& cloth) {
  return cloth == "No.1" ? 0.3 : cloth == "No.2" ? -0.2 : -0.1;  // sums to 0 over equal cells
}

TEST(ClothCentredDistance, PerClothOffsetsAloneGiveZeroOnFitAndHeldOutCells) {
  const FitnessGrid fit = Measured({100, 700, 1300}), held_out = Measured({400, 1000});
  FitnessGrid measured_all = fit;
  measured_all.insert(measured_all.end(), held_out.begin(), held_out.end());
  // Simulated keys use the simulator's light name ("led"): matched case-insensitively.
  FitnessGrid simulated = Shifted(measured_all, [](const GridValue& v) { return ClothOffset(v.cloth); });
  for (auto& v : simulated)
    if (v.light_source == "LED") v.light_source = "led";

  const SplitDistance d = DistanceOnSplit(simulated, fit, held_out);
  ASSERT_EQ(d.offsets.size(), 3u);
  for (const auto& c : kCloths) EXPECT_NEAR(d.offsets.at(c), ClothOffset(c), 1e-12) << c;
  EXPECT_EQ(d.fit.cells, 18u);
  EXPECT_EQ(d.held_out.cells, 12u);
  EXPECT_NEAR(d.fit.centred_rms, 0.0, 1e-12);
  EXPECT_NEAR(d.held_out.centred_rms, 0.0, 1e-12);
  EXPECT_NEAR(d.all.centred_rms, 0.0, 1e-12);
  // The plain RMS sees the offsets: sqrt(mean(0.09, 0.04, 0.01)).
  EXPECT_NEAR(d.fit.rms, std::sqrt(0.14 / 3), 1e-12);
  EXPECT_NEAR(d.fit.Of(DistanceKind::kPlain), d.fit.rms, 0);
  EXPECT_NEAR(d.fit.Of(DistanceKind::kClothCentred), d.fit.centred_rms, 0);
}

TEST(ClothCentredDistance, TheOverallLevelStillCounts) {
  const FitnessGrid fit = Measured({100, 700, 1300});
  const FitnessGrid simulated =
      Shifted(fit, [](const GridValue& v) { return ClothOffset(v.cloth) + 0.15; });
  const ClothOffsets offsets = EstimateClothOffsets(simulated, fit);
  for (const auto& c : kCloths) EXPECT_NEAR(offsets.at(c), ClothOffset(c), 1e-12) << c;
  EXPECT_NEAR(Distance(simulated, fit, offsets).centred_rms, 0.15, 1e-12);
}

TEST(ClothCentredDistance, HeldOutCellsUseTheFitCellsOffsetsUnchanged) {
  const FitnessGrid fit = Measured({100, 700, 1300}), held_out = Measured({400, 1000});
  // On the held-out cells No.1 is 0.2 further off than on the fit cells: re-estimating its offset
  // there would hide that; the fit's offsets do not.
  FitnessGrid simulated = Shifted(fit, [](const GridValue& v) { return ClothOffset(v.cloth); });
  for (const auto& v : Shifted(held_out, [](const GridValue& v) {
         return ClothOffset(v.cloth) + (v.cloth == "No.1" ? 0.2 : 0.0);
       }))
    simulated.push_back(v);
  const SplitDistance d = DistanceOnSplit(simulated, fit, held_out);
  EXPECT_NEAR(d.fit.centred_rms, 0.0, 1e-12);
  // 4 of the 12 held-out cells are No.1's, each 0.2 off.
  EXPECT_NEAR(d.held_out.centred_rms, std::sqrt(4 * 0.04 / 12), 1e-12);
}

TEST(ClothCentredDistance, AClothWithoutFitCellsHasNoOffset) {
  const FitnessGrid fit = {{"fluorescent", "No.1", 100, 0.5}, {"fluorescent", "No.2", 100, 0.7}};
  const FitnessGrid held_out = {{"fluorescent", "No.3", 100, 0.6}};
  const FitnessGrid simulated = {{"fluorescent", "No.1", 100, 0.6},
                                 {"fluorescent", "No.2", 100, 0.6},
                                 {"fluorescent", "No.3", 100, 0.9}};
  const SplitDistance d = DistanceOnSplit(simulated, fit, held_out);
  EXPECT_EQ(d.offsets.count("No.3"), 0u);
  EXPECT_NEAR(d.offsets.at("No.1"), 0.1, 1e-12);  // residuals +0.1, -0.1: mean 0
  EXPECT_NEAR(d.offsets.at("No.2"), -0.1, 1e-12);
  EXPECT_NEAR(d.held_out.centred_rms, 0.3, 1e-12);  // its whole residual
  EXPECT_NEAR(d.held_out.rms, 0.3, 1e-12);
}

TEST(ClothCentredDistance, NamesParseAndRoundTrip) {
  for (const DistanceKind k : {DistanceKind::kPlain, DistanceKind::kClothCentred})
    EXPECT_EQ(ParseDistanceKind(DistanceKindName(k)), k);
  EXPECT_EQ(DistanceKindName(DistanceKind::kClothCentred), "cloth-centred");
  EXPECT_FALSE(ParseDistanceKind("centred").has_value());
  EXPECT_FALSE(ParseDistanceKind("").has_value());
}

TEST(ClothCentredDistance, RecordedBesideThePlainOne) {
  const TableDistance d{4, 0.25, 0.125, 0.5, 0.8, 0.7};
  const Json j = TableDistanceToJson(d);
  EXPECT_DOUBLE_EQ(j["rms"].get<double>(), 0.25);
  EXPECT_DOUBLE_EQ(j["cloth_centred_rms"].get<double>(), 0.125);
  EXPECT_NE(DescribeDistance(d).find("RMS 0.250 (cloth-centred 0.125)"), std::string::npos)
      << DescribeDistance(d);
}

}  // namespace
}  // namespace photomodel
