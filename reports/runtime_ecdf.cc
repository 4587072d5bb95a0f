#include "reports/runtime_ecdf.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "reports/convergence.h"
#include "reports/gnuplot.h"
#include "reports/palettes.h"
#include "reports/statistics.h"
#include "reports/trial_groups.h"

namespace photomodel {
namespace {

constexpr int kBudgetSteps = 200;
// The summary table's budgets, as fractions of the largest.
constexpr double kSummaryFractions[] = {0.1, 0.5, 1.0};

std::string Problems(size_t n) { return std::to_string(n) + (n == 1 ? " problem" : " problems"); }

// A method that spends no fitness evaluations (the feature peer) has no runtime to draw.
bool SpendsEvaluations(const std::vector<const TrialRecord*>& trials) {
  return std::any_of(trials.begin(), trials.end(),
                     [](const TrialRecord* t) { return TotalEvaluations(*t) > 0; });
}

struct Curves {
  std::vector<RuntimeEcdf> curves;
  std::vector<bool> thick;  // one per method; thin: a method's trials under one light source
  std::vector<std::string> skipped;  // methods without evaluations
};

Curves MakeCurves(const std::vector<TrialRecord>& all, const std::vector<EcdfProblem>& problems) {
  Curves out;
  for (const auto& group : MethodCurveGroups(all)) {
    if (!SpendsEvaluations(group.trials)) {
      if (group.main) out.skipped.push_back(group.name);
      continue;
    }
    out.curves.push_back(MakeRuntimeEcdf(group.name, group.trials, problems));
    out.thick.push_back(group.main);
  }
  return out;
}

// Budgets log-spaced from the decade below the first recorded runtime to the largest budget.
std::vector<double> Budgets(const std::vector<TrialRecord>& all) {
  double first = 1e300, last = 0;
  for (const auto& t : all) {
    last = std::max(last, TotalEvaluations(t));
    if (!t.history.empty() && t.history.front().evaluations > 0)
      first = std::min(first, static_cast<double>(t.history.front().evaluations));
  }
  if (last <= 0) return {};
  if (first > last) first = last;
  const double low = std::pow(10.0, std::floor(std::log10(first)));
  std::vector<double> budgets;
  for (int i = 0; i <= kBudgetSteps; ++i)
    budgets.push_back(low * std::pow(last / low, static_cast<double>(i) / kBudgetSteps));
  budgets.back() = last;  // exactly, so the last row is the final state
  return budgets;
}

// More methods than the palette has colours do not make a readable figure: then the
// kSeriesColours curves with the largest area under the ECDF (its mean over the log-spaced
// budgets, COCO's way of summarising a runtime distribution), best first.
std::vector<size_t> DrawnCurves(const Curves& curves, const std::vector<double>& budgets) {
  std::vector<size_t> drawn(curves.curves.size());
  for (size_t k = 0; k < drawn.size(); ++k) drawn[k] = k;
  if (drawn.size() <= kSeriesColours) return drawn;
  std::vector<double> area(drawn.size(), 0);
  for (size_t k = 0; k < drawn.size(); ++k)
    for (double b : budgets) {
      const double v = EcdfAt(curves.curves[k], b);
      area[k] += (std::isnan(v) ? 0 : v) / static_cast<double>(budgets.size());
    }
  std::stable_sort(drawn.begin(), drawn.end(), [&](size_t a, size_t b) { return area[a] > area[b]; });
  drawn.resize(kSeriesColours);
  return drawn;
}

std::string TargetsText() {
  const auto& q = RelativeTargets();
  return FormatNumber(q[0], 2) + ", " + FormatNumber(q[1], 2) + ", ..., " +
         FormatNumber(q[q.size() - 2], 2) + ", " + FormatNumber(q.back(), 2);
}

Table ProblemsTable(const std::vector<EcdfProblem>& problems) {
  Table t;
  t.id = "runtime_ecdf_problems";
  t.title = "Problems of the runtime ECDF and their reference fitness F_ref";
  t.columns = {"problem",       "cloth",          "light_source", "lux",   "repeat",
               "reference_fitness", "reference", "f_at_true_pose", "best_found", "trials"};
  for (const auto& p : problems)
    t.AddRow({p.key, p.cloth, p.light_source, LuxText(p.lux), Cell::Integer(p.repeat),
              Cell::Number(p.reference, 4),
              p.reference_is_truth ? "F at the true pose" : "best found by any trial",
              Cell::Number(p.f_at_truth, 4), Cell::Number(p.best_found, 4),
              Cell::Integer(static_cast<long long>(p.trials))});
  t.csv_only = true;
  return t;
}

}  // namespace

const std::vector<double>& RelativeTargets() {
  static const std::vector<double> targets = {0.5,  0.55, 0.6, 0.65, 0.7, 0.75,
                                              0.8,  0.85, 0.9, 0.95, 0.99};
  return targets;
}

std::string ProblemKey(const TrialRecord& t) {
  return t.cloth + "/" + t.light_source + "/" + LuxText(t.lux) + "lx/r" + std::to_string(t.repeat);
}

std::vector<EcdfProblem> EcdfProblems(const RunData& run) {
  std::vector<EcdfProblem> problems;
  std::map<std::string, size_t> index;
  for (const auto& t : run.trials) {
    const std::string key = ProblemKey(t);
    auto [it, added] = index.emplace(key, problems.size());
    if (added) {
      EcdfProblem p;
      p.key = key;
      p.cloth = t.cloth;
      p.light_source = t.light_source;
      p.lux = t.lux;
      p.repeat = t.repeat;
      problems.push_back(p);
    }
    EcdfProblem& p = problems[it->second];
    ++p.trials;
    // The runner records F at the truth with every trial (older runs: only their scans have it).
    if (t.fitness_at_truth && std::isnan(p.f_at_truth)) p.f_at_truth = *t.fitness_at_truth;
    if (HasEstimate(t) && std::isfinite(t.fitness) && !(t.fitness <= p.best_found))
      p.best_found = t.fitness;
  }
  for (auto& p : problems) {
    for (const auto& d : run.distributions)
      if (std::isnan(p.f_at_truth) && d.base_kind == "ground_truth" && d.fitness_at_base && d.repeat == p.repeat &&
          d.cloth == p.cloth && SameLight(d.light_source, p.light_source) && SameLux(d.lux, p.lux)) {
        p.f_at_truth = *d.fitness_at_base;
        break;
      }
    p.reference_is_truth = !std::isnan(p.f_at_truth);
    p.reference = p.reference_is_truth ? p.f_at_truth : p.best_found;
  }
  return problems;
}

RuntimeEcdf MakeRuntimeEcdf(const std::string& name, const std::vector<const TrialRecord*>& trials,
                            const std::vector<EcdfProblem>& problems) {
  std::map<std::string, double> reference;
  for (const auto& p : problems) reference[p.key] = p.reference;
  RuntimeEcdf curve;
  curve.name = name;
  std::vector<double> budgets;
  for (const auto* t : trials) {
    const auto it = reference.find(ProblemKey(*t));
    // Relative targets need a positive reference (no trial of the problem gave a pose, or F <= 0).
    if (it == reference.end() || !(it->second > 0)) continue;
    ++curve.trials;
    budgets.push_back(TotalEvaluations(*t));
    for (double q : RelativeTargets()) {
      ++curve.pairs;
      if (const auto e = EvaluationsToTarget(*t, q * it->second)) curve.runtimes.push_back(*e);
    }
  }
  std::sort(curve.runtimes.begin(), curve.runtimes.end());
  if (!budgets.empty()) curve.median_budget = Median(budgets);
  return curve;
}

double EcdfAt(const RuntimeEcdf& curve, double budget) {
  if (curve.pairs == 0) return NAN;
  const auto reached = std::upper_bound(curve.runtimes.begin(), curve.runtimes.end(), budget) -
                       curve.runtimes.begin();
  return static_cast<double>(reached) / static_cast<double>(curve.pairs);
}

void AddRuntimeEcdf(const ReportContext& c, Section& s) {
  const auto& all = c.run->trials;
  const auto problems = EcdfProblems(*c.run);
  const Curves curves = MakeCurves(all, problems);
  const auto budgets = Budgets(all);
  size_t from_truth = 0, usable = 0;
  for (const auto& p : problems) {
    from_truth += p.reference_is_truth && p.reference > 0;
    usable += p.reference > 0;
  }

  std::ostringstream data, gp;
  data << "# evaluations, then per curve the fraction of (trial, target) pairs reached:";
  for (const auto& curve : curves.curves) data << " " << FileStem(curve.name);
  data << "\n";
  Table values;
  values.id = "runtime_ecdf";
  values.title = "Runtime ECDF: fraction of (trial, target) pairs reached within each budget";
  values.columns = {"evaluations"};
  for (const auto& curve : curves.curves) values.columns.push_back(curve.name);
  values.csv_only = true;
  for (double budget : budgets) {
    data << DatNumber(budget);
    std::vector<Cell> row = {Cell::Number(budget, 0)};
    for (const auto& curve : curves.curves) {
      data << " " << DatNumber(EcdfAt(curve, budget));
      row.push_back(Cell::Number(EcdfAt(curve, budget), 4));
    }
    data << "\n";
    values.AddRow(row);
  }
  data << "\n\n# index 1: per curve, its median budget and the ECDF there (COCO's cross)\n";
  for (const auto& curve : curves.curves)
    data << DatNumber(curve.median_budget) << " " << DatNumber(EcdfAt(curve, curve.median_budget))
         << "\n";

  const bool drawable = !curves.curves.empty() && !budgets.empty();
  const std::vector<size_t> drawn = DrawnCurves(curves, budgets);
  gp << "set title 'Runtime ECDF: fraction of (trial, target) pairs reached, targets q x F_ref'\n"
     << "set xlabel 'fitness evaluations (log scale)'\n"
     << "set ylabel 'fraction of (trial, target) pairs'\n"
     << "set yrange [0:1.02]\nset grid\nset key top left\n";
  if (!drawable) {
    gp << EmptyPlotScript(curves.curves.empty() ? "no method spends fitness evaluations"
                                                : "no trials");
  } else {
    gp << "set logscale x\nset xrange [" << DatNumber(budgets.front()) << ":"
       << DatNumber(budgets.back()) << "]\nplot \\\n";
    size_t thick = 0, thin = 0;
    std::vector<std::string> items;
    for (size_t k : drawn) {
      const bool is_thick = curves.thick[k];
      // Methods take the palette from its start; one method's light sources follow it.
      const std::string colour = SeriesLineColour(is_thick ? thick++ : 1 + thin++);
      items.push_back("'runtime_ecdf.dat' index 0 using 1:" + std::to_string(k + 2) +
                      " with steps " + (is_thick ? "lw 3 " : "lw 1.5 dt 2 ") + colour +
                      " title " + GnuplotQuote(curves.curves[k].name));
      if (is_thick && !std::isnan(curves.curves[k].median_budget))
        items.push_back("'runtime_ecdf.dat' index 1 every ::" + std::to_string(k) +
                        "::" + std::to_string(k) + " using 1:2 with points pt 2 ps 2.5 lw 2.5 " +
                        colour + " notitle");
    }
    for (size_t i = 0; i < items.size(); ++i)
      gp << "  " << items[i] << (i + 1 < items.size() ? ", \\\n" : "\n");
  }
  std::string caption =
      "In the manner of COCO's runtime ECDFs: the fraction of (trial, target) pairs whose "
      "target the trial's best fitness reached within a budget of evaluations (log axis), "
      "aggregated over " + Problems(usable) +
      " (one frame each: cloth x light x lux x repeat). Each problem has " +
      std::to_string(RelativeTargets().size()) + " targets q x F_ref, q = " + TargetsText() +
      ". F_ref is F at the true pose for " + Problems(from_truth) +
      " (from the distribution scans through the truth) and, for the other " +
      std::to_string(usable - std::min(usable, from_truth)) +
      ", the best F any trial of the run reached on the problem (the run records no F at their "
      "true pose; COCO's \"best known\" reference: on such a problem the run's best trial reaches "
      "every target).";
  if (drawn.size() < curves.curves.size())
    caption += " Drawn: the " + std::to_string(drawn.size()) + " of " +
               std::to_string(curves.curves.size()) +
               " settings with the largest area under the curve (the mean of the ECDF over the "
               "log-spaced budgets), best first; every setting's curve is in the CSV.";
  if (usable < problems.size())
    caption += " Left out: " + Problems(problems.size() - usable) +
               " whose F_ref is not positive (no trial found F > 0; relative targets need a "
               "positive reference).";
  if (curves.curves.size() > 1 && !curves.thick.back())
    caption += " Thick: all trials; dashed: the trials under one light source.";
  caption += " Crosses: the median of each curve's trials' evaluation counts (beyond it fewer than "
             "half the trials still search).";
  if (!curves.skipped.empty()) {
    std::string names;
    for (const auto& n : curves.skipped) names += (names.empty() ? "" : ", ") + n;
    caption += " Not drawn (no fitness evaluations): " + names + ".";
  }
  caption += " Values: tables/runtime_ecdf.csv; problems and F_ref: tables/runtime_ecdf_problems.csv.";
  Figure f("runtime_ecdf", "Runtime ECDF over all problems (targets relative to each problem's F_ref)",
           caption, data.str(), gp.str());
  f.width = 900;
  f.height = 560;
  s.Add(f);

  Table summary;
  summary.id = "runtime_ecdf_summary";
  summary.title = "Runtime ECDF at three budgets (fraction of (trial, target) pairs reached)";
  summary.columns = {"curve", "trials", "pairs"};
  if (!budgets.empty()) {
    const double last = budgets.back();
    for (double fraction : kSummaryFractions)
      summary.columns.push_back("at " + FormatNumber(last * fraction, 0) + " evaluations");
    for (const auto& curve : curves.curves) {
      std::vector<Cell> row = {curve.name, Cell::Integer(static_cast<long long>(curve.trials)),
                               Cell::Integer(static_cast<long long>(curve.pairs))};
      for (double fraction : kSummaryFractions)
        row.push_back(Cell::Number(EcdfAt(curve, last * fraction)));
      summary.AddRow(row);
    }
  }
  summary.note = "The full curves are in tables/runtime_ecdf.csv.";
  s.Add(summary);
  s.Add(values);
  s.Add(ProblemsTable(problems));
}

}  // namespace photomodel
