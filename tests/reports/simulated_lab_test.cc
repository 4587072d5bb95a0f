// The report's lines on the lab a simulated run came from (issue 15 item 7).
#include "reports/simulated_lab.h"

#include <gtest/gtest.h>

namespace photomodel {
namespace {

bool AnyContains(const std::vector<std::string>& lines, const std::string& text) {
  for (const auto& l : lines)
    if (l.find(text) != std::string::npos) return true;
  return false;
}

TEST(SimulatedLabFacts, FittedPresetShowsItsValuesObjectiveAndBothDistances) {
  const Json provenance = {
      {"fitted_by", "photomodel fit-lab (docs/lab_fit.md)"},
      {"date", "2026-12-16T18:40:00Z"},
      {"table", "reports/data/paper_tables.json"},
      {"objective", "RMS of (the best F of one GA run per frame - measured best fitness)"},
      {"parameters", {{{"name", "deformation"}, {"value", 22.5}}, {{"name", "LED"}, {"value", "LED-B4"}}}},
      {"split", {{"fit", "lux 100, 700, 1300"}}},
      {"fit", {{"rms", 0.21}, {"pearson_r", 0.3}, {"cells", 72}, {"mean_simulated", 0.8}, {"mean_measured", 0.75}}},
      {"held_out", {{"rms", 0.25}, {"cloth_centred_rms", 0.12}, {"pearson_r", 0.2}, {"cells", 48}, {"mean_simulated", 0.79}, {"mean_measured", 0.76}}}};
  const auto lines = PresetFacts("paper_lab_fitted", "The paper's lab, fitted.", provenance);
  EXPECT_TRUE(AnyContains(lines, "preset `paper_lab_fitted`"));
  EXPECT_TRUE(AnyContains(lines, "deformation 22.5; LED LED-B4"));
  EXPECT_TRUE(AnyContains(lines, "one GA run per frame"));
  EXPECT_TRUE(AnyContains(lines, "fit cells (lux 100, 700, 1300) RMS 0.210, Pearson r 0.30 over 72 cells"));
  // A fit of the cloth-centred era records both RMS; an older one only the plain.
  EXPECT_TRUE(AnyContains(lines, "held-out cells RMS 0.250 (cloth-centred 0.120), Pearson r 0.20 over 48 cells"));
}

TEST(SimulatedLabFacts, HandSetPresetSaysSoAndPlainLabsAndDatasetsAreNamed) {
  EXPECT_TRUE(AnyContains(PresetFacts("paper_lab", "Hand-set.", Json{{"camera", "datasheet"}}),
                          "set by hand"));
  EXPECT_TRUE(SimulatedLabFacts(Json{{"dataset", {{"path", "data/x"}}}}).empty());
  EXPECT_TRUE(AnyContains(SimulatedLabFacts(Json{{"dataset", {{"simulate", Json::object()}}}}),
                          "no preset"));
  // The shipped hand-set preset, read from the checkout.
  const auto shipped = SimulatedLabFacts(Json{{"dataset", {{"simulate", {{"preset", "paper_lab"}}}}}});
  EXPECT_TRUE(AnyContains(shipped, "preset `paper_lab`")) << (shipped.empty() ? "" : shipped[0]);
  EXPECT_FALSE(AnyContains(shipped, "cannot read"));
  EXPECT_TRUE(AnyContains(SimulatedLabFacts(Json{{"dataset", {{"simulate", {{"preset", "no_such_lab"}}}}}}),
                          "cannot read"));
}

}  // namespace
}  // namespace photomodel
