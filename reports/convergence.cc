#include "reports/convergence.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "reports/gnuplot.h"
#include "reports/palettes.h"
#include "reports/runtime_ecdf.h"
#include "reports/statistics.h"
#include "reports/trial_groups.h"

namespace photomodel {
namespace {

struct Curve {
  std::string name;
  std::vector<const TrialRecord*> trials;
};

std::vector<Curve> Curves(const std::vector<TrialRecord>& all) {
  std::vector<Curve> curves;
  const auto settings = Settings(all);
  for (const auto& setting : settings)
    for (const auto& light : LightSources(all)) {
      auto selected = Select(all, [&](const TrialRecord& t) {
        return t.setting == setting && t.light_source == light && !t.history.empty();
      });
      if (selected.empty()) continue;
      curves.push_back({(settings.size() > 1 ? setting + ", " : std::string()) + light, selected});
    }
  return curves;
}

Figure GenerationsFigure(const std::vector<Curve>& curves) {
  int max_generation = 0;
  for (const auto& c : curves)
    for (const auto* t : c.trials)
      max_generation = std::max(max_generation, t->history.back().generation);
  std::ostringstream data, gp;
  data << "# generation, then per curve: mean best fitness over trials (a finished trial keeps "
          "its last value), sd\n";
  for (int g = 0; g <= max_generation; ++g) {
    data << g;
    for (const auto& c : curves) {
      std::vector<double> values;
      for (const auto* t : c.trials) {
        double best = NAN;
        for (const auto& h : t->history)
          if (h.generation <= g) best = h.best_fitness;
        if (!std::isnan(best)) values.push_back(best);
      }
      data << " " << DatNumber(Mean(values)) << " "
           << DatNumber(values.size() > 1 ? SampleSd(values) : 0);
    }
    data << "\n";
  }
  gp << "set title 'Best fitness against generations (mean over trials, band = ±1 sd)'\n"
     << "set xlabel 'generation'\nset ylabel 'best fitness so far'\nset grid\n"
     << "set key bottom right\nset style fill transparent solid 0.15 noborder\nplot \\\n";
  for (size_t k = 0; k < curves.size(); ++k) {
    const size_t m = 2 + 2 * k;
    gp << "  'convergence_generations.dat' using 1:($" << m << "-$" << m + 1 << "):($" << m << "+$"
       << m + 1 << ") with filledcurves " << SeriesLineColour(k) << " notitle, \\\n"
       << "  'convergence_generations.dat' using 1:" << m << " with lines lw 2 "
       << SeriesLineColour(k) << " title " << GnuplotQuote(curves[k].name) << (k + 1 < curves.size() ? ", \\\n" : "\n");
  }
  return Figure("convergence_generations", "GA convergence: best fitness against generations",
                "Mean over trials of the best fitness found so far, per setting and light source.",
                data.str(), curves.empty() ? EmptyPlotScript("no history") : gp.str());
}

Figure EvaluationsFigure(const std::vector<Curve>& curves) {
  double max_evaluations = 0;
  for (const auto& c : curves)
    for (const auto* t : c.trials)
      max_evaluations =
          std::max(max_evaluations, static_cast<double>(t->history.back().evaluations));
  std::ostringstream data, gp;
  data << "# evaluations, then per curve: mean best fitness so far over trials\n";
  constexpr int kSteps = 100;
  for (int i = 0; i <= kSteps; ++i) {
    const double budget = max_evaluations * i / kSteps;
    data << DatNumber(budget);
    for (const auto& c : curves) {
      std::vector<double> values;
      for (const auto* t : c.trials) {
        const double v = BestAtEvaluations(*t, budget);
        if (!std::isnan(v)) values.push_back(v);
      }
      data << " " << DatNumber(Mean(values));
    }
    data << "\n";
  }
  gp << "set title 'Best fitness against evaluations (mean over trials)'\n"
     << "set xlabel 'fitness evaluations'\nset ylabel 'best fitness so far'\nset grid\n"
     << "set key bottom right\nplot \\\n";
  for (size_t k = 0; k < curves.size(); ++k)
    gp << "  'convergence_evaluations.dat' using 1:" << k + 2 << " with lines lw 2 "
       << SeriesLineColour(k) << " title " << GnuplotQuote(curves[k].name) << (k + 1 < curves.size() ? ", \\\n" : "\n");
  return Figure("convergence_evaluations", "GA convergence: best fitness against evaluations",
                "Mean over trials of the best fitness found within a budget of evaluations.",
                data.str(), curves.empty() ? EmptyPlotScript("no history") : gp.str());
}

}  // namespace

double TotalEvaluations(const TrialRecord& t) {
  if (t.evaluations > 0) return static_cast<double>(t.evaluations);
  return t.history.empty() ? 0 : static_cast<double>(t.history.back().evaluations);
}

double BestAtEvaluations(const TrialRecord& t, double evaluations) {
  double best = NAN;
  for (const auto& h : t.history)
    if (static_cast<double>(h.evaluations) <= evaluations) best = h.best_fitness;
  return best;
}

std::optional<double> EvaluationsToTarget(const TrialRecord& t, double target) {
  if (!HasEstimate(t)) return std::nullopt;  // a placeholder pose, not a result
  for (const auto& h : t.history)
    if (h.best_fitness >= target) return static_cast<double>(h.evaluations);
  if (t.history.empty() && t.fitness >= target) return TotalEvaluations(t);
  return std::nullopt;
}

double AverageRuntime(const std::vector<const TrialRecord*>& trials, double target) {
  double sum = 0;
  size_t successes = 0;
  for (const auto* t : trials) {
    if (auto e = EvaluationsToTarget(*t, target)) {
      sum += *e;
      ++successes;
    } else {
      sum += TotalEvaluations(*t);
    }
  }
  return successes ? sum / static_cast<double>(successes) : NAN;
}

Section BuildConvergenceSection(const ReportContext& c) {
  Section s("convergence", "GA convergence and settings benchmark");
  const auto& all = c.run->trials;
  Table effort;
  effort.id = "convergence";
  effort.title = "Search effort and termination";
  effort.columns = {"setting",
                    "light_source",
                    "trials",
                    "mean_generations",
                    "mean_evaluations",
                    "mean_initial_best",
                    "mean_final_fitness",
                    "terminations"};
  for (const auto& setting : Settings(all))
    for (const auto& light : LightSources(all)) {
      const auto trials = Select(all, [&](const TrialRecord& t) {
        return t.setting == setting && t.light_source == light;
      });
      if (trials.empty()) continue;
      std::map<std::string, int> terminations;
      std::vector<double> initial;
      for (const auto* t : trials) {
        ++terminations[t->termination.empty() ? "?" : t->termination];
        if (!t->history.empty()) initial.push_back(t->history.front().best_fitness);
      }
      std::string term;
      for (const auto& [name, n] : terminations)
        term += (term.empty() ? "" : " ") + name + ":" + std::to_string(n);
      effort.AddRow(
          {setting, light, Cell::Integer(static_cast<long long>(trials.size())),
           Cell::Number(
               Mean(Values(trials, [](const TrialRecord& t) { return double(t.generations); })), 1),
           Cell::Number(Mean(Values(trials, TotalEvaluations)), 0), Cell::Number(Mean(initial)),
           Cell::Number(Mean(Values(trials, [](const TrialRecord& t) { return t.fitness; }))),
           term});
    }
  s.Add(effort);
  const auto curves = Curves(all);
  s.Add(GenerationsFigure(curves));
  s.Add(EvaluationsFigure(curves));

  // COCO-style: aRT to fitness targets and to a correct pose; settings ranked.
  const std::vector<double> targets = {c.recognition_threshold, 0.5, 0.8, 1.0};
  Table art;
  art.id = "settings_benchmark";
  art.title = "Settings ranked by average runtime to target (aRT, evaluations; COCO's definition)";
  art.columns = {"rank", "setting", "trials"};
  for (double t : targets) {
    art.columns.push_back("success_F>=" + FormatNumber(t, 2));
    art.columns.push_back("aRT_F>=" + FormatNumber(t, 2));
  }
  art.columns.push_back("success_correct_pose");
  art.columns.push_back("aRT_correct_pose");
  art.columns.push_back("cpu_s_per_trial");
  art.columns.push_back("cpu_s_per_correct_pose");
  struct Row {
    std::string setting;
    std::vector<Cell> cells;
    double key;
  };
  std::vector<Row> rows;
  for (const auto& setting : Settings(all)) {
    const auto trials = Select(all, [&](const TrialRecord& t) { return t.setting == setting; });
    // A method that spends no fitness evaluations (the feature peer) has no runtime in
    // evaluations: it is listed, unranked, after the searches, and compared by CPU time.
    double evaluations = 0;
    for (const auto* t : trials) evaluations += TotalEvaluations(*t);
    const bool searches = evaluations > 0;
    std::vector<Cell> cells = {setting, Cell::Integer(static_cast<long long>(trials.size()))};
    for (double target : targets) {
      size_t ok = 0;
      for (const auto* t : trials) ok += EvaluationsToTarget(*t, target).has_value();
      cells.push_back(Cell::Number(static_cast<double>(ok) / static_cast<double>(trials.size())));
      cells.push_back(searches ? Cell::Number(AverageRuntime(trials, target), 0) : Cell("n/a"));
    }
    size_t correct = 0, known = 0;
    double cpu_seconds = 0;
    for (const auto* t : trials) {
      cpu_seconds += t->cpu_seconds;
      if (t->correct) {
        ++known;
        correct += *t->correct;
      }
    }
    cells.push_back(Cell::Number(known ? double(correct) / double(known) : NAN));
    cells.push_back(searches ? Cell::Number(correct ? evaluations / double(correct) : NAN, 0)
                             : Cell("n/a"));
    cells.push_back(Cell::Number(cpu_seconds / static_cast<double>(trials.size()), 4));
    cells.push_back(Cell::Number(correct ? cpu_seconds / double(correct) : NAN, 4));
    // Rank by the hardest target: a correct pose when known, else the highest fitness target.
    const double key = known ? (correct ? evaluations / double(correct) : NAN)
                             : AverageRuntime(trials, targets.back());
    rows.push_back({setting, cells, !searches ? 2e300 : std::isnan(key) ? 1e300 : key});
  }
  std::stable_sort(rows.begin(), rows.end(),
                   [](const Row& a, const Row& b) { return a.key < b.key; });
  for (size_t i = 0; i < rows.size(); ++i) {
    std::vector<Cell> cells = {rows[i].key > 1e300 ? Cell("-")
                                                   : Cell::Integer(static_cast<long long>(i + 1))};
    cells.insert(cells.end(), rows[i].cells.begin(), rows[i].cells.end());
    art.AddRow(cells);
  }
  art.note =
      "Ranked by aRT to a correct pose (when trials have ground truth), else to the "
      "highest fitness target; settings that never reach it come last. A fitness target is reached "
      "at the "
      "first history entry whose best fitness >= target; an unsuccessful trial adds all "
      "its evaluations. Pose targets use the final pose only (history has no poses): "
      "aRT_correct_pose = all evaluations / correct trials. A method that spends no fitness "
      "evaluations (the feature peer) has no aRT and no rank (n/a, -); cpu_s_per_correct_pose "
      "(the workers' CPU seconds of all trials / correct trials) compares every method.";
  s.Add(art);
  AddRuntimeEcdf(c, s);
  return s;
}

}  // namespace photomodel
