#include "reports/run_comparison.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <sstream>

#include "engine/error.h"
#include "engine/rng.h"
#include "reports/markdown_writer.h"
#include "reports/multiple_testing.h"
#include "reports/paired_tests.h"
#include "reports/table.h"
#include "reports/trial_groups.h"
#include "reports/trial_pairs.h"

namespace photomodel {
namespace {

// Fixed: the same two runs give the same intervals every time.
constexpr uint64_t kBootstrapSeed = 0x636f6d7061726531ull;
constexpr size_t kMaxCellRows = 40;

enum class Kind { kSuccess, kFitness, kEvaluations, kCpuPerEvaluation, kWallSeconds };

struct GatedMetric {
  Kind kind;
  std::string name;
  std::function<double(const TrialRecord&)> value;  // NaN: not measurable for this trial
  bool relative;  // effect B / A - 1 (else B - A)
  bool higher_is_worse;
  double tolerance;
  bool gated;
};

bool AllHaveCorrect(const std::vector<TrialRecord>& trials) {
  if (trials.empty()) return false;
  return std::all_of(trials.begin(), trials.end(), [](const TrialRecord& t) { return t.correct; });
}

std::vector<GatedMetric> Metrics(bool use_correct, const ComparisonOptions& o) {
  const ComparisonTolerances& tol = o.tolerances;
  return {
      {Kind::kSuccess, "success rate",
       [use_correct](const TrialRecord& t) {
         return (use_correct ? t.correct.value_or(false) : t.recognized) ? 1.0 : 0.0;
       },
       false, false, tol.success_rate, true},
      {Kind::kFitness, "fitness", [](const TrialRecord& t) { return t.fitness; }, false, false,
       tol.fitness, true},
      {Kind::kEvaluations, "evaluations",
       [](const TrialRecord& t) { return static_cast<double>(t.evaluations); }, true, true,
       tol.evaluations, true},
      {Kind::kCpuPerEvaluation, "CPU s / evaluation",
       [](const TrialRecord& t) {
         return t.evaluations > 0 && t.cpu_seconds > 0
                    ? t.cpu_seconds / static_cast<double>(t.evaluations)
                    : NAN;
       },
       true, true, tol.time, o.gate_time},
      {Kind::kWallSeconds, "wall s / trial",
       [](const TrialRecord& t) { return t.wall_seconds > 0 ? t.wall_seconds : NAN; }, true, true,
       tol.time, false},
  };
}

uint64_t SeedOf(const std::string& scope, const std::string& metric) {
  return DeriveSeed(kBootstrapSeed, scope + "/" + metric);
}

MetricComparison Paired(const std::string& scope, const std::vector<TrialPair>& pairs,
                        const GatedMetric& metric) {
  MetricComparison m;
  m.scope = scope;
  m.metric = metric.name;
  m.gated = metric.gated;
  std::vector<double> va, vb;
  for (const auto& p : pairs) {
    const double x = metric.value(*p.a), y = metric.value(*p.b);
    if (std::isnan(x) || std::isnan(y)) continue;
    va.push_back(x);
    vb.push_back(y);
  }
  m.n_a = m.n_b = m.pairs = va.size();
  m.a = Mean(va);
  m.b = Mean(vb);
  const uint64_t seed = SeedOf(scope, metric.name);
  if (metric.kind == Kind::kSuccess) {
    size_t only_a = 0, only_b = 0;
    for (size_t i = 0; i < va.size(); ++i) {
      only_a += va[i] > vb[i];
      only_b += vb[i] > va[i];
    }
    m.informative = only_a + only_b;
    m.test = "exact McNemar";
    m.result = ExactMcNemarTest(only_a, only_b);
  } else {
    std::vector<double> d;
    for (size_t i = 0; i < va.size(); ++i)
      d.push_back(metric.kind == Kind::kFitness || metric.kind == Kind::kEvaluations
                      ? vb[i] - va[i]
                      : std::log(vb[i] / va[i]));
    m.informative = static_cast<size_t>(std::count_if(d.begin(), d.end(), [](double x) { return x != 0; }));
    m.test = metric.kind == Kind::kFitness || metric.kind == Kind::kEvaluations
                 ? "Wilcoxon signed-rank"
                 : "Wilcoxon signed-rank of log(B/A)";
    m.result = WilcoxonSignedRankTest(d);
  }
  // The effect over resampled pairs: B - A of the means, or their ratio - 1.
  m.effect = BootstrapInterval(
      va.size(),
      [&](const std::vector<size_t>& index) {
        double sa = 0, sb = 0;
        for (size_t i : index) {
          sa += va[i];
          sb += vb[i];
        }
        if (!metric.relative) return (sb - sa) / static_cast<double>(index.size());
        return sa > 0 ? sb / sa - 1.0 : NAN;
      },
      seed);
  return m;
}

MetricComparison Unpaired(const std::string& scope, const std::vector<const TrialRecord*>& a,
                          const std::vector<const TrialRecord*>& b, const GatedMetric& metric) {
  MetricComparison m;
  m.scope = scope;
  m.metric = metric.name;
  m.gated = metric.gated;
  m.paired = false;
  std::vector<double> va, vb;
  for (const auto* t : a)
    if (const double v = metric.value(*t); !std::isnan(v)) va.push_back(v);
  for (const auto* t : b)
    if (const double v = metric.value(*t); !std::isnan(v)) vb.push_back(v);
  m.n_a = va.size();
  m.n_b = vb.size();
  m.informative = std::min(va.size(), vb.size());
  m.a = Mean(va);
  m.b = Mean(vb);
  const double effect = metric.relative ? (m.a > 0 ? m.b / m.a - 1 : NAN) : m.b - m.a;
  m.effect = {effect, NAN, NAN};
  if (metric.kind == Kind::kSuccess) {
    const auto count = [](const std::vector<double>& v) {
      return static_cast<size_t>(std::count(v.begin(), v.end(), 1.0));
    };
    m.test = "two-proportion z (unpaired)";
    m.result = TwoProportionZTest(count(va), va.size(), count(vb), vb.size());
  } else {
    m.test = "Mann-Whitney U (unpaired)";
    m.result = MannWhitneyTest(va, vb);
  }
  return m;
}

// Verdicts after Holm within the family. `family_size` counts the family's tests: a comparison
// whose most extreme outcome could not survive Holm's first step cannot decide anything.
void Judge(MetricComparison& m, const GatedMetric& metric, size_t family_size, double alpha) {
  if (!m.gated) {
    m.verdict = "listed, not gated";
    return;
  }
  const double worse_by =
      metric.higher_is_worse ? m.effect.estimate : -m.effect.estimate;
  const double smallest_p = m.paired ? SmallestAttainablePValue(m.informative)
                                     : (m.informative >= 2 ? 0.0 : 1.0);
  if (m.paired && m.pairs > 0 && m.informative == 0) {
    m.verdict = "identical";
  } else if (!m.result.valid || smallest_p * static_cast<double>(family_size) >= alpha) {
    m.verdict = "too few samples to decide";
  } else if (m.adjusted_p >= alpha) {
    m.verdict = "no significant change";
  } else if (worse_by > metric.tolerance) {
    m.verdict = "regression";
    m.regression = true;
  } else {
    m.verdict = worse_by > 0 ? "worse (within tolerance)" : "better";
  }
}

// Holm over the gated comparisons of one family, then verdicts.
void DecideFamily(std::vector<MetricComparison>& family, const std::vector<const GatedMetric*>& metrics,
                  double alpha) {
  std::vector<double> p;
  for (const auto& m : family) p.push_back(m.gated && m.result.valid ? m.result.p_value : NAN);
  const std::vector<double> adjusted = HolmAdjust(p);
  const size_t size = static_cast<size_t>(std::count_if(p.begin(), p.end(), [](double x) { return !std::isnan(x); }));
  for (size_t i = 0; i < family.size(); ++i) {
    family[i].adjusted_p = std::isnan(adjusted[i]) ? 1.0 : adjusted[i];
    Judge(family[i], *metrics[i], std::max<size_t>(size, 1), alpha);
  }
}

std::string CellName(const TrialRecord& t, bool with_setting) {
  return t.cloth + " " + t.light_source + " " + LuxText(t.lux) + " lx" +
         (with_setting ? " " + t.setting : "");
}

std::string EffectText(const MetricComparison& m) {
  const bool relative = m.metric != "success rate" && m.metric != "fitness";
  if (!relative) return FormatInterval(m.effect, 3);
  Interval percent{100 * m.effect.estimate, 100 * m.effect.low, 100 * m.effect.high};
  return FormatInterval(percent, 1) + " %";
}

// A p-value with 4 decimals, "< 0.0001" below (the exact value stays in the cell's number).
Cell PValue(double p) {
  Cell cell = Cell::Number(p, 4);
  if (p < 1e-4) cell.text = "< 0.0001";
  return cell;
}

void AddRows(Table& t, const std::vector<MetricComparison>& list, bool with_scope) {
  for (const auto& m : list) {
    const int digits = m.metric == "CPU s / evaluation" ? 8 : m.metric == "wall s / trial" ? 4 : 3;
    std::vector<Cell> row;
    if (with_scope) row.push_back(m.scope);
    row.push_back(m.metric);
    row.push_back(m.paired ? Cell::Integer(static_cast<long long>(m.pairs))
                           : Cell(std::to_string(m.n_a) + " / " + std::to_string(m.n_b)));
    row.push_back(m.paired ? Cell::Integer(static_cast<long long>(m.informative)) : Cell("-"));
    row.push_back(Cell::Number(m.a, digits));
    row.push_back(Cell::Number(m.b, digits));
    row.push_back(EffectText(m));
    row.push_back(m.test);
    row.push_back(PValue(m.result.valid ? m.result.p_value : NAN));
    row.push_back(m.gated ? PValue(m.adjusted_p) : Cell("-"));
    row.push_back(m.regression ? "**regression**" : m.verdict);
    t.AddRow(std::move(row));
  }
}

}  // namespace

void ComparisonTolerances::Parse(const std::string& text, const std::string& where) {
  std::stringstream in(text);
  std::string item;
  const std::string keys = "success, fitness, evaluations, time, alpha";
  while (std::getline(in, item, ',')) {
    if (item.empty()) continue;
    const size_t eq = item.find('=');
    if (eq == std::string::npos)
      throw InputError(where, "\"" + item + "\": expected KEY=VALUE with KEY one of " + keys);
    const std::string key = item.substr(0, eq), value_text = item.substr(eq + 1);
    char* end = nullptr;
    const double value = std::strtod(value_text.c_str(), &end);
    if (end == value_text.c_str() || *end != '\0' || !std::isfinite(value))
      throw InputError(where, "\"" + item + "\": expected a number after '='");
    if (key == "success")
      success_rate = value;
    else if (key == "fitness")
      fitness = value;
    else if (key == "evaluations")
      evaluations = value;
    else if (key == "time")
      time = value;
    else if (key == "alpha")
      alpha = value;
    else
      throw InputError(where, "unknown tolerance \"" + key + "\", expected one of " + keys);
  }
  Validate(where);
}

void ComparisonTolerances::Validate(const std::string& where) const {
  if (success_rate < 0 || success_rate > 1)
    throw InputError(where, "success tolerance must be in [0, 1]");
  if (fitness < 0) throw InputError(where, "fitness tolerance must be >= 0");
  if (evaluations < 0)
    throw InputError(where, "evaluations tolerance must be >= 0 (relative increase)");
  if (time < 0) throw InputError(where, "time tolerance must be >= 0 (relative increase)");
  if (alpha <= 0 || alpha >= 1) throw InputError(where, "alpha must be in (0, 1)");
}

RunComparison CompareRuns(const RunData& a, const RunData& b, const ComparisonOptions& options) {
  RunComparison c;
  c.run_a = a.dir;
  c.run_b = b.dir;
  c.options = options;
  const bool use_correct = AllHaveCorrect(a.trials) && AllHaveCorrect(b.trials);
  c.success_definition = use_correct ? "correct pose (within the spec's pose tolerance)"
                                     : "recognized (fitness >= recognition threshold)";
  const auto all = [](const TrialRecord&) { return true; };
  const auto trials_a = Select(a.trials, all), trials_b = Select(b.trials, all);
  const std::vector<TrialPair> pairs = PairTrials(trials_a, trials_b);
  c.comparability = CheckComparability(a, b, pairs.size());
  const std::vector<GatedMetric> metrics = Metrics(use_correct, options);
  const double alpha = options.tolerances.alpha;

  std::vector<const GatedMetric*> overall_metrics;
  for (const auto& metric : metrics) {
    c.overall.push_back(pairs.empty() ? Unpaired("all", trials_a, trials_b, metric)
                                      : Paired("all", pairs, metric));
    overall_metrics.push_back(&metric);
  }
  DecideFamily(c.overall, overall_metrics, alpha);

  // Cells: the deterministic metrics per cloth x light x lux x setting of the shared trials.
  const bool with_setting = Settings(a.trials).size() > 1;
  std::vector<std::string> order;
  std::map<std::string, std::vector<TrialPair>> by_cell;
  for (const auto& p : pairs) {
    const std::string name = CellName(*p.a, with_setting);
    if (!by_cell.count(name)) order.push_back(name);
    by_cell[name].push_back(p);
  }
  std::vector<const GatedMetric*> cell_metrics;
  if (by_cell.size() > 1)
    for (const auto& name : order)
      for (const auto& metric : metrics) {
        if (metric.kind != Kind::kSuccess && metric.kind != Kind::kFitness &&
            metric.kind != Kind::kEvaluations)
          continue;
        c.cells.push_back(Paired(name, by_cell[name], metric));
        cell_metrics.push_back(&metric);
      }
  DecideFamily(c.cells, cell_metrics, alpha);

  for (const auto* family : {&c.overall, &c.cells})
    for (const auto& m : *family) c.regression = c.regression || m.regression;
  return c;
}

std::string ComparisonMarkdown(const RunComparison& c) {
  std::ostringstream out;
  const Comparability& k = c.comparability;
  const bool refused = !k.comparable && !c.options.allow_different;
  out << "## photomodel run comparison: "
      << (refused ? "NOT COMPARABLE" : c.regression ? "REGRESSION" : "no regression") << "\n\n";
  if (!k.comparable) {
    for (const auto& problem : k.problems)
      out << "> **" << (refused ? "Not comparable" : "Warning") << ":** " << problem << ".\n";
    out << (refused ? "> No verdict; `--allow-different` compares them anyway.\n\n"
                    : "> Compared anyway (`--allow-different`): read the verdicts with care.\n\n");
  }
  out << "- baseline A: `" << c.run_a << "`\n- candidate B: `" << c.run_b << "`\n\n";
  Table comparability;
  comparability.columns = {"", "A (baseline)", "B (candidate)", ""};
  for (const auto& row : k.rows)
    comparability.AddRow({row.item, row.a, row.b,
                          row.blocking ? "**not comparable**" : row.same ? "same" : "differs (listed)"});
  out << MarkdownTable(comparability) << "\n";
  if (refused) return out.str();

  const ComparisonTolerances& tol = c.options.tolerances;
  out << "- success = " << c.success_definition << "\n";
  if (k.shared_trials > 0)
    out << "- paired over the " << k.shared_trials
        << " trial ids both runs have (the same frame searched from the same seed)";
  else
    out << "- **unpaired**: the runs share no trial id";
  out << "; " << k.only_a << " trials only in A, " << k.only_b << " only in B\n";
  out << "- regression = Holm-adjusted p < " << FormatNumber(tol.alpha)
      << " (overall and cells are two families) and worse than the tolerance: success -"
      << FormatNumber(tol.success_rate) << ", fitness -" << FormatNumber(tol.fitness)
      << ", evaluations +" << FormatNumber(tol.evaluations * 100, 0) << "%"
      << (c.options.gate_time ? ", CPU s / evaluation +" + FormatNumber(tol.time * 100, 0) +
                                    "% (noise margin)"
                              : "; time is listed, not gated (--gate-time gates CPU s / evaluation)")
      << "\n- B vs A: B - A (success, fitness) or B / A - 1 (evaluations, time) with its 95% "
         "percentile-bootstrap interval (2000 resamples of the pairs)\n\n";
  Table overall;
  overall.columns = {"metric", "pairs", "differing", "A", "B", "B vs A [95% CI]", "test", "p",
                     "Holm p", "verdict"};
  AddRows(overall, c.overall, false);
  out << "### Overall\n\n" << MarkdownTable(overall) << "\n";
  if (!c.cells.empty()) {
    std::map<std::string, size_t> counts;
    for (const auto& m : c.cells) ++counts[m.verdict];
    out << "### Cells (" << c.cells.size() / 3 << " cells x success, fitness, evaluations)\n\n";
    std::string summary;
    for (const auto& [verdict, n] : counts)
      summary += (summary.empty() ? "" : ", ") + std::to_string(n) + " " + verdict;
    out << summary << ".\n\n";
    std::vector<MetricComparison> shown;
    for (const auto& m : c.cells)
      if (m.verdict != "identical" && m.verdict != "no significant change" &&
          m.verdict != "too few samples to decide")
        shown.push_back(m);
    if (!shown.empty()) {
      Table cells;
      cells.columns = {"cell", "metric", "pairs", "differing", "A", "B", "B vs A [95% CI]",
                       "test", "p", "Holm p", "verdict"};
      const size_t total = shown.size();
      if (shown.size() > kMaxCellRows) shown.resize(kMaxCellRows);
      AddRows(cells, shown, true);
      out << MarkdownTable(cells);
      if (total > shown.size())
        out << "\n... and " << total - shown.size() << " more cells with a decided change.\n";
    }
  }
  return out.str();
}

}  // namespace photomodel
