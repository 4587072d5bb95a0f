// Issue 15's targets (reports/lab_twin_targets.h): on the paper's own tables they give the figures
// the issue quotes for them (LED - fluorescent mean Spearman +0.57, within-cloth RMS 0.15 / 0.13),
// and on hand-made grids each target fails when its quantity leaves its bound.
#include "reports/lab_twin_targets.h"

#include <gtest/gtest.h>

#include "reports/paper_tables.h"

namespace photomodel {
namespace {

FitnessGrid Paper() { return GridOfPaper(ReadPaperTables(PaperTablesPath())); }

const LabTwinTarget& Find(const std::vector<LabTwinTarget>& targets, const std::string& start) {
  for (const auto& t : targets)
    if (t.name.rfind(start, 0) == 0) return t;
  ADD_FAILURE() << "no target " << start;
  return targets.front();
}

TEST(LabTwinTargets, ThePaperItselfMeetsEveryTargetWithTheIssuesFigures) {
  const FitnessGrid paper = Paper();
  ASSERT_EQ(paper.size(), 120u);
  const LightPattern fl = PatternOf(paper, "fluorescent"), led = PatternOf(paper, "LED");
  EXPECT_NEAR(fl.mean, 0.864, 5e-4);
  EXPECT_NEAR(led.mean, 0.637, 5e-4);
  EXPECT_NEAR(fl.within_cloth_rms, 0.149, 5e-4);
  EXPECT_NEAR(led.within_cloth_rms, 0.130, 5e-4);
  EXPECT_NEAR(led.mean_spearman - fl.mean_spearman, 0.571, 5e-4);
  EXPECT_EQ(fl.cloths, 12u);
  const LampDifference d = FluorescentMinusLed(paper);
  EXPECT_EQ(d.cells, 60u);
  EXPECT_NEAR(d.mean, 0.227, 5e-4);
  EXPECT_LT(d.p_value, 0.01);

  const auto targets = EvaluateLabTwinTargets(paper, paper, paper, 0.3);
  ASSERT_EQ(targets.size(), 7u);
  for (const auto& t : targets) EXPECT_TRUE(t.met) << t.name << ": " << t.value;
  EXPECT_EQ(Find(targets, "C1").value, "120 of 120");
  EXPECT_EQ(Find(targets, "mean F, fluorescent").target, "0.714 to 1.014 (the paper's +- 0.15)");
}

TEST(LabTwinTargets, EachTargetFailsOutsideItsBound) {
  const FitnessGrid paper = Paper();
  // Fluorescent 0.2 higher everywhere: its level and the lamp difference leave their bounds, the
  // trends and the within-cloth variation do not move.
  FitnessGrid means = paper;
  for (auto& v : means)
    if (v.light_source == "fluorescent") v.value += 0.2;
  FitnessGrid best = paper;
  best.front().value = 0.29;  // one cell below the threshold
  const auto t = EvaluateLabTwinTargets(means, best, paper, 0.3);
  EXPECT_FALSE(Find(t, "C1").met);
  EXPECT_EQ(Find(t, "C1").value, "119 of 120");
  EXPECT_FALSE(Find(t, "mean F, fluorescent").met);
  EXPECT_TRUE(Find(t, "mean F, LED").met);
  EXPECT_FALSE(Find(t, "fluorescent - LED").met);
  EXPECT_NEAR(Find(t, "fluorescent - LED").number, 0.427, 5e-4);
  EXPECT_TRUE(Find(t, "LED - fluorescent").met);
  EXPECT_TRUE(Find(t, "within-cloth RMS over lux, fluorescent").met);

  // Flat over lux: no within-cloth variation and no rank correlation to average.
  FitnessGrid flat = paper;
  for (auto& v : flat) v.value = v.light_source == "fluorescent" ? 0.9 : 0.65;
  const auto f = EvaluateLabTwinTargets(flat, flat, paper, 0.3);
  EXPECT_TRUE(Find(f, "mean F, fluorescent").met);
  EXPECT_TRUE(Find(f, "fluorescent - LED").met);  // 0.25 in every cell
  EXPECT_FALSE(Find(f, "within-cloth RMS over lux, LED").met);
  EXPECT_FALSE(Find(f, "LED - fluorescent").met);
}

// Trials on every cell of `grid`: 3 frames of 2 trials each, trial value = the cell's value plus
// `led_shift` and `frame_offsets[frame]` for LED cells.
std::vector<TrialRecord> TrialsOn(const FitnessGrid& grid, double led_shift,
                                  const std::vector<double>& frame_offsets) {
  std::vector<TrialRecord> trials;
  for (const GridValue& v : grid)
    for (int frame = 0; frame < 3; ++frame)
      for (int trial = 0; trial < 2; ++trial) {
        TrialRecord t;
        t.light_source = v.light_source == "fluorescent" ? "fluorescent" : "led";
        t.cloth = v.cloth;
        t.lux = v.lux;
        t.repeat = frame;
        t.trial = trial;
        t.fitness = v.value;
        if (t.light_source == "led")
          t.fitness += led_shift + frame_offsets[static_cast<size_t>(frame)];
        trials.push_back(t);
      }
  return trials;
}

std::vector<const TrialRecord*> Pointers(const std::vector<TrialRecord>& trials) {
  std::vector<const TrialRecord*> p;
  for (const auto& t : trials) p.push_back(&t);
  return p;
}

// Frames that agree leave nothing to resample: every interval is its estimate, every verdict sure.
TEST(LabTwinTargets, IdenticalFramesGiveSureVerdicts) {
  const FitnessGrid paper = Paper();
  const auto trials = TrialsOn(paper, 0, {0, 0, 0});
  const auto spread = LabTwinTargetSpread(Pointers(trials), paper, 0.3, 7, 200);
  const auto targets = EvaluateLabTwinTargets(paper, paper, paper, 0.3);
  ASSERT_EQ(spread.size(), targets.size());
  for (size_t k = 0; k < spread.size(); ++k) {
    EXPECT_DOUBLE_EQ(spread[k].value.estimate, targets[k].number) << targets[k].name;
    EXPECT_NEAR(spread[k].value.low, targets[k].number, 1e-12) << targets[k].name;
    EXPECT_NEAR(spread[k].value.high, targets[k].number, 1e-12) << targets[k].name;
    EXPECT_EQ(spread[k].share_met, 1.0) << targets[k].name;
  }
}

// The LED level just inside its bound (0.786 against 0.787) with frames 0.1 apart: its interval
// straddles the bound and about half the draws meet it; the fluorescent level, untouched, stays
// sure.
TEST(LabTwinTargets, FramesThatDisagreeNearABoundGiveAnUnsureVerdict) {
  const FitnessGrid paper = Paper();
  const auto trials = TrialsOn(paper, 0.149, {-0.1, 0.0, 0.1});
  const auto spread = LabTwinTargetSpread(Pointers(trials), paper, 0.3, 7, 400);
  const auto targets = EvaluateLabTwinTargets(paper, paper, paper, 0.3);
  ASSERT_EQ(spread.size(), 7u);
  const TargetSpread& led = spread[2];  // C1, mean fluorescent, mean LED, ...
  ASSERT_EQ(targets[2].name.rfind("mean F, LED", 0), 0u);
  EXPECT_NEAR(led.value.estimate, 0.637 + 0.149, 5e-4);
  EXPECT_LT(led.value.low, 0.787);
  EXPECT_GT(led.value.high, 0.787);
  EXPECT_GT(led.share_met, 0.2);
  EXPECT_LT(led.share_met, 0.95);
  EXPECT_EQ(spread[1].share_met, 1.0);
  EXPECT_EQ(spread[1].value.low, spread[1].value.high);
}

TEST(LabTwinTargets, PatternOfAHandMadeGrid) {
  const FitnessGrid g = {{"led", "A", 700, 3}, {"led", "A", 100, 1}, {"led", "A", 400, 2},
                         {"led", "B", 100, 3}, {"led", "B", 400, 2}, {"led", "B", 700, 1},
                         {"fluorescent", "A", 100, 9}};
  const LightPattern p = PatternOf(g, "LED");
  EXPECT_EQ(p.cells, 6u);
  EXPECT_DOUBLE_EQ(p.mean, 2);
  EXPECT_DOUBLE_EQ(p.within_cloth_rms, std::sqrt(4.0 / 6));
  EXPECT_EQ(p.cloths, 2u);
  EXPECT_DOUBLE_EQ(p.mean_spearman, 0);  // +1 and -1
  // Without both light sources there is nothing to evaluate.
  EXPECT_TRUE(EvaluateLabTwinTargets(g, g, g, 0.3).size() == 7u);
  const FitnessGrid led_only(g.begin(), g.begin() + 6);
  EXPECT_TRUE(EvaluateLabTwinTargets(led_only, led_only, led_only, 0.3).empty());
}

}  // namespace
}  // namespace photomodel
