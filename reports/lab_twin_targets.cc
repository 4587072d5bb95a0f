#include "reports/lab_twin_targets.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "reports/paired_tests.h"
#include "reports/statistics.h"
#include "reports/trial_groups.h"

namespace photomodel {
namespace {

// Issue 15's "done when" bounds (its text; the mean levels are relative to the paper's tables).
constexpr double kMeanTolerance = 0.15;
constexpr double kDifferenceLow = 0.12, kDifferenceHigh = 0.35, kDifferenceAlpha = 0.01;
constexpr double kTrendDifferenceAbove = 0.2;
constexpr double kWithinLow = 0.07, kWithinHigh = 0.25;
constexpr uint64_t kLabTwinSeed = 0x6c61627477696eull;  // fixed: the same run, the same intervals

// The cells of `grid` that `other` also has.
FitnessGrid Common(const FitnessGrid& grid, const FitnessGrid& other) {
  FitnessGrid out;
  for (const auto& v : grid)
    if (GridLookup(other, v.light_source, v.cloth, v.lux)) out.push_back(v);
  return out;
}

std::string Fmt(double v, int digits = 3) { return FormatNumber(v, digits); }
std::string Signed(double v, int digits = 3) {
  std::string text = v >= 0 ? "+" : "";
  text += Fmt(v, digits);
  return text;
}
std::string RangeText(const Interval& i, int digits) {
  std::string text("[");
  text.append(Fmt(i.low, digits)).append(", ").append(Fmt(i.high, digits)).append("]");
  return text;
}
std::string PercentText(double share) { return Fmt(100.0 * share, 0).append(" %"); }
std::string PText(double p) { return p < 1e-4 ? "p < 0.0001" : "p = " + FormatNumber(p, 4); }
std::string DifferenceText(const LampDifference& d) {
  return Signed(d.mean) + " over " + std::to_string(d.cells) + " cells, Wilcoxon " + PText(d.p_value);
}

}  // namespace

LightPattern PatternOf(const FitnessGrid& grid, const std::string& light_source) {
  std::map<std::string, std::vector<std::pair<double, double>>> by_cloth;  // lux, F
  std::vector<double> all;
  for (const auto& v : grid)
    if (SameLight(v.light_source, light_source)) {
      by_cloth[v.cloth].emplace_back(v.lux, v.value);
      all.push_back(v.value);
    }
  LightPattern p;
  p.cells = all.size();
  if (all.empty()) return p;
  p.mean = Mean(all);
  p.min = Min(all);
  std::vector<double> squared_deviations, rhos;
  for (auto& [cloth, cells] : by_cloth) {
    std::sort(cells.begin(), cells.end());
    std::vector<double> lux, f;
    for (const auto& [l, v] : cells) {
      lux.push_back(l);
      f.push_back(v);
    }
    const double m = Mean(f);
    for (double v : f) squared_deviations.push_back((v - m) * (v - m));
    const double rho = SpearmanRho(lux, f);
    if (std::isfinite(rho)) rhos.push_back(rho);
  }
  p.within_cloth_rms = std::sqrt(Mean(squared_deviations));
  p.cloths = rhos.size();
  p.mean_spearman = Mean(rhos);
  return p;
}

LampDifference FluorescentMinusLed(const FitnessGrid& grid) {
  std::vector<double> d;
  for (const auto& v : grid)
    if (SameLight(v.light_source, "fluorescent"))
      if (const auto led = GridLookup(grid, "led", v.cloth, v.lux)) d.push_back(v.value - *led);
  LampDifference out;
  out.cells = d.size();
  if (d.empty()) return out;
  out.mean = Mean(d);
  out.p_value = WilcoxonSignedRankTest(d).p_value;
  return out;
}

std::vector<LabTwinTarget> EvaluateLabTwinTargets(const FitnessGrid& means_all,
                                                  const FitnessGrid& best_all,
                                                  const FitnessGrid& paper_all, double threshold) {
  const FitnessGrid means = Common(means_all, paper_all), best = Common(best_all, paper_all);
  const FitnessGrid paper = Common(paper_all, means);
  const LightPattern fl = PatternOf(means, "fluorescent"), led = PatternOf(means, "led");
  const LightPattern paper_fl = PatternOf(paper, "fluorescent"), paper_led = PatternOf(paper, "led");
  if (fl.cells == 0 || led.cells == 0) return {};
  std::vector<LabTwinTarget> targets;

  const auto reached = [&](const FitnessGrid& g) {
    return static_cast<size_t>(
        std::count_if(g.begin(), g.end(), [&](const GridValue& v) { return v.value >= threshold; }));
  };
  const size_t c1 = reached(best);
  targets.push_back({"C1: cells whose best of trials reaches " + Fmt(threshold, 2), "all " +
                         std::to_string(best.size()),
                     std::to_string(reached(paper)) + " of " + std::to_string(paper.size()),
                     std::to_string(c1) + " of " + std::to_string(best.size()),
                     static_cast<double>(c1), c1 == best.size(), 0});

  for (const auto& [name, ours, theirs] :
       {std::tuple{"fluorescent", fl, paper_fl}, std::tuple{"LED", led, paper_led}}) {
    const double low = theirs.mean - kMeanTolerance, high = theirs.mean + kMeanTolerance;
    targets.push_back({std::string("mean F, ") + name + " (" + std::to_string(ours.cells) + " cells)",
                       Fmt(low) + " to " + Fmt(high) + " (the paper's +- " + Fmt(kMeanTolerance, 2) + ")",
                       Fmt(theirs.mean), Fmt(ours.mean), ours.mean,
                       ours.mean >= low && ours.mean <= high});
  }

  const LampDifference diff = FluorescentMinusLed(means), paper_diff = FluorescentMinusLed(paper);
  targets.push_back({"fluorescent - LED, paired over the matched cells",
                     Fmt(kDifferenceLow, 2) + " to " + Fmt(kDifferenceHigh, 2) + ", p < " +
                         Fmt(kDifferenceAlpha, 2),
                     DifferenceText(paper_diff), DifferenceText(diff), diff.mean,
                     diff.mean >= kDifferenceLow && diff.mean <= kDifferenceHigh &&
                         diff.p_value < kDifferenceAlpha});

  const double trend = led.mean_spearman - fl.mean_spearman;
  const auto trend_text = [](const LightPattern& l, const LightPattern& f) {
    return Signed(l.mean_spearman - f.mean_spearman, 2) + " (LED " + Signed(l.mean_spearman, 2) +
           ", fluorescent " + Signed(f.mean_spearman, 2) + ")";
  };
  targets.push_back({"LED - fluorescent: mean over cloths of Spearman's rho(F, lux)",
                     "> " + Signed(kTrendDifferenceAbove, 1), trend_text(paper_led, paper_fl),
                     trend_text(led, fl), trend, trend > kTrendDifferenceAbove});

  for (const auto& [name, ours, theirs] :
       {std::tuple{"fluorescent", fl, paper_fl}, std::tuple{"LED", led, paper_led}})
    targets.push_back({std::string("within-cloth RMS over lux, ") + name,
                       Fmt(kWithinLow, 2) + " to " + Fmt(kWithinHigh, 2), Fmt(theirs.within_cloth_rms),
                       Fmt(ours.within_cloth_rms), ours.within_cloth_rms,
                       ours.within_cloth_rms >= kWithinLow && ours.within_cloth_rms <= kWithinHigh});
  return targets;
}

std::vector<TargetSpread> LabTwinTargetSpread(const std::vector<const TrialRecord*>& trials,
                                              const FitnessGrid& paper, double threshold,
                                              uint64_t seed, int resamples) {
  // Cells (light source, cloth, lux) of frames (repeats) of trials' best fitness.
  std::map<std::tuple<std::string, std::string, double>, std::map<int, std::vector<double>>>
      by_cell;
  for (const TrialRecord* t : trials)
    by_cell[{t->light_source, t->cloth, t->lux}][t->repeat].push_back(t->fitness);
  std::vector<std::tuple<std::string, std::string, double>> keys;
  Nested<double> groups;
  for (const auto& [key, frames] : by_cell) {
    keys.push_back(key);
    groups.emplace_back();
    for (const auto& [repeat, values] : frames) groups.back().push_back(values);
  }
  const auto evaluate = [&](const Nested<double>& drawn) {
    FitnessGrid means, best;
    for (size_t g = 0; g < drawn.size(); ++g) {
      const auto& [light, cloth, lux] = keys[g];
      double sum = 0, top = -INFINITY;
      size_t n = 0;
      for (const auto& frame : drawn[g])
        for (double f : frame) {
          sum += f;
          top = std::max(top, f);
          ++n;
        }
      means.push_back({light, cloth, lux, sum / static_cast<double>(n)});
      best.push_back({light, cloth, lux, top});
    }
    return EvaluateLabTwinTargets(means, best, paper, threshold);
  };
  const std::vector<LabTwinTarget> observed = evaluate(groups);
  if (observed.empty()) return {};
  std::vector<std::vector<double>> numbers(observed.size());
  std::vector<size_t> met(observed.size(), 0);
  TwoLevelDraws<double>(
      groups,
      [&](const Nested<double>& drawn) {
        const std::vector<LabTwinTarget> targets = evaluate(drawn);
        for (size_t k = 0; k < targets.size(); ++k) {
          numbers[k].push_back(targets[k].number);
          met[k] += targets[k].met;
        }
      },
      seed, resamples);
  std::vector<TargetSpread> spread;
  for (size_t k = 0; k < observed.size(); ++k)
    spread.push_back({PercentileInterval(observed[k].number, numbers[k]),
                      static_cast<double>(met[k]) / static_cast<double>(resamples)});
  return spread;
}

Section BuildLabTwinSection(const ReportContext& c) {
  Section s("lab_twin", "The lab twin against the paper (issue 15's targets)");
  if (!c.paper) {
    s.Add(Paragraph{"Needs the paper's Tables 1-2 (reports/data/paper_tables.json): not found."});
    return s;
  }
  s.Add(Paragraph{
      "Issue 15's \"done when\" list for a simulated lab that reproduces the paper's Tables 1-2, "
      "on the cells this run shares with them (docs/lab_fit.md, \"The targets\"). C1 is read from "
      "the best of each cell's trials; every other row from the cell means over trials (the "
      "expected value of one GA run, which is what a cell of the paper holds). The within-cloth "
      "RMS is that of each cell about its cloth x light mean over lux; Spearman's rho of F with "
      "lux is averaged over all cloths of a light (no exceptions), the LED's minus the "
      "fluorescent's. The column \"the paper's tables\" is the same computation on the paper. How "
      "sure a verdict is: each row's 95% interval and the share of 1000 bootstrap draws that meet "
      "it, a draw taking each cell's frames with replacement and then the trials of each drawn "
      "frame (the photo-models stay as they are, so another simulator seed can move a row "
      "further: docs/lab_fit.md, \"How sure the targets are\")."});
  const FitnessGrid paper = GridOfPaper(*c.paper);
  const auto settings = Settings(c.run->trials);
  for (const auto& setting : settings) {
    const auto trials =
        Select(c.run->trials, [&](const TrialRecord& t) { return t.setting == setting; });
    const auto cells = FitnessCells(trials, c.recognition_threshold);
    const auto targets =
        EvaluateLabTwinTargets(GridOfMeans(cells), GridOfBest(cells), paper, c.recognition_threshold);
    if (targets.empty()) {
      s.Add(Paragraph{"Setting " + setting + ": needs cells of the paper's under both fluorescent "
                      "and LED light; not evaluated."});
      continue;
    }
    Table t;
    t.id = "lab_twin_targets";
    if (settings.size() > 1) t.id += "_" + FileStem(setting);
    t.title = "Issue 15's targets (setting " + setting + ")";
    const auto spread = LabTwinTargetSpread(trials, paper, c.recognition_threshold,
                                            DeriveSeed(kLabTwinSeed, setting));
    t.columns = {"target",       "bound", "the paper's tables",
                 "this run",     "met",   "95% interval (frames, trials)",
                 "met in draws", "value"};
    t.csv_only_columns = 1;  // "value": the run's figure as a number, for scripts
    size_t met = 0;
    for (size_t k = 0; k < targets.size(); ++k) {
      const LabTwinTarget& target = targets[k];
      met += target.met;
      t.AddRow({target.name, target.target, target.paper, target.value, target.met ? "yes" : "no",
                RangeText(spread[k].value, target.digits), PercentText(spread[k].share_met),
                Cell::Number(target.number, target.digits)});
    }
    t.note = std::to_string(met) + " of " + std::to_string(targets.size()) +
             " targets met. The issue's last targets (the main job within 2 minutes on 2 cores, "
             "the one-change table) are not properties of a run's trials: see the Timing section "
             "and datasets/README.md.";
    s.Add(t);
  }
  if (settings.empty()) s.Add(Paragraph{"No trials: no target is testable."});
  return s;
}

}  // namespace photomodel
