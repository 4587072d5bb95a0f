#include "reports/pose_error_ecdf.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "reports/gnuplot.h"
#include "reports/palettes.h"
#include "reports/trial_groups.h"

namespace photomodel {
namespace {

struct ErrorMetric {
  const char* name;   // CSV and data comments
  const char* label;  // axis
  TrialValue error;
  double tolerance;
};

bool HasTruth(const TrialRecord& t) { return t.ground_truth || t.translation_error_mm; }

// Decade below the smallest positive error (at least 0.01), decade above the largest.
std::pair<double, double> LogRange(const std::vector<ErrorEcdf>& ecdfs, double tolerance) {
  double low = 1e300, high = tolerance;
  for (const auto& e : ecdfs)
    for (double v : e.errors) {
      if (v > 0) low = std::min(low, v);
      high = std::max(high, v);
    }
  if (low > high) low = tolerance / 100;
  low = std::max(0.01, std::pow(10.0, std::floor(std::log10(std::min(low, tolerance)))));
  return {low, std::pow(10.0, std::ceil(std::log10(high * 1.0001)))};
}

}  // namespace

ErrorEcdf MakeErrorEcdf(const std::vector<const TrialRecord*>& trials, const TrialValue& error) {
  ErrorEcdf out;
  for (const auto* t : trials) {
    if (!HasTruth(*t)) continue;
    ++out.trials_with_truth;
    if (!HasEstimate(*t)) continue;
    if (const auto e = error(*t); e && std::isfinite(*e)) out.errors.push_back(*e);
  }
  std::sort(out.errors.begin(), out.errors.end());
  return out;
}

double ErrorEcdfAt(const ErrorEcdf& ecdf, double x) {
  if (ecdf.trials_with_truth == 0) return NAN;
  const auto within = std::upper_bound(ecdf.errors.begin(), ecdf.errors.end(), x) - ecdf.errors.begin();
  return static_cast<double>(within) / static_cast<double>(ecdf.trials_with_truth);
}

void AddPoseErrorEcdf(const ReportContext& c, Section& s) {
  const std::vector<ErrorMetric> metrics = {
      {"te_mm", "translation error te (mm, log scale)", TranslationError, c.position_tolerance_mm},
      {"re_deg", "rotation error re (deg, log scale)", RotationError, c.rotation_tolerance_deg}};
  std::vector<CurveGroup> groups;
  for (auto& g : MethodCurveGroups(c.run->trials))
    if (std::any_of(g.trials.begin(), g.trials.end(), [](const TrialRecord* t) { return HasTruth(*t); }))
      groups.push_back(std::move(g));
  if (groups.empty()) return;
  Table values;  // every method, drawn or not
  values.id = "pose_error_ecdf";
  values.title = "ECDF of the pose errors per method";
  values.columns = {"curve", "metric", "error", "fraction_within", "trials_with_truth"};
  values.csv_only = true;
  for (const auto& m : metrics)
    for (const auto& g : groups) {
      const ErrorEcdf e = MakeErrorEcdf(g.trials, m.error);
      for (size_t i = 0; i < e.errors.size(); ++i)
        values.AddRow({g.name, m.name, Cell::Number(e.errors[i], 4),
                       Cell::Number(static_cast<double>(i + 1) / static_cast<double>(e.trials_with_truth), 4),
                       Cell::Integer(static_cast<long long>(e.trials_with_truth))});
    }
  // More methods than the palette has colours: the kSeriesColours methods with the most trials
  // within both tolerances (te and re ECDFs at the tolerance, averaged), best first; the CSV keeps them all.
  const size_t all_groups = groups.size();
  if (groups.size() > kSeriesColours) {
    const auto score = [&](const CurveGroup& g) {
      double sum = 0;
      for (const auto& m : metrics) {
        const double v = ErrorEcdfAt(MakeErrorEcdf(g.trials, m.error), m.tolerance);
        sum += std::isnan(v) ? 0 : v;
      }
      return sum;
    };
    std::vector<std::pair<double, size_t>> ranked;
    for (size_t k = 0; k < groups.size(); ++k) ranked.emplace_back(-score(groups[k]), k);
    std::stable_sort(ranked.begin(), ranked.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<CurveGroup> kept;
    for (size_t i = 0; i < kSeriesColours; ++i) kept.push_back(groups[ranked[i].second]);
    groups = std::move(kept);
  }

  std::ostringstream data, gp;
  data << "# index m * " << groups.size() << " + k: metric m (0 te_mm, 1 re_deg), curve k; "
          "error fraction_within (sorted errors, the ECDF's steps)\n";
  gp << "unset label\nunset arrow\n"
     << "set multiplot layout 1,2 margins screen 0.07,0.98,0.24,0.9 spacing screen 0.08 title "
        "'ECDF of the pose errors (symmetry-aware, as in the pose-accuracy tables)'\n"
     << "set logscale x\nset yrange [0:1.02]\nset grid\n"
     << "set ylabel 'fraction of trials with error <= x'\n";
  std::string tolerance_text;
  for (size_t m = 0; m < metrics.size(); ++m) {
    std::vector<ErrorEcdf> ecdfs;
    for (const auto& g : groups) ecdfs.push_back(MakeErrorEcdf(g.trials, metrics[m].error));
    const auto [low, high] = LogRange(ecdfs, metrics[m].tolerance);
    for (size_t k = 0; k < groups.size(); ++k) {
      const ErrorEcdf& e = ecdfs[k];
      data << "# " << metrics[m].name << " " << groups[k].name << "\n" << DatNumber(low) << " 0\n";
      for (size_t i = 0; i < e.errors.size(); ++i) {
        const double fraction = static_cast<double>(i + 1) / static_cast<double>(e.trials_with_truth);
        data << DatNumber(std::max(e.errors[i], low)) << " " << DatNumber(fraction) << "\n";
      }
      data << DatNumber(high) << " " << DatNumber(ErrorEcdfAt(e, high)) << "\n\n\n";
      if (groups[k].main)
        tolerance_text += (tolerance_text.empty() ? "" : "; ") + groups[k].name + ": " +
                          FormatNumber(ErrorEcdfAt(e, metrics[m].tolerance), 3) + " within " +
                          FormatNumber(metrics[m].tolerance, 0) + (m == 0 ? " mm" : " deg");
    }
    gp << "set xlabel " << GnuplotQuote(metrics[m].label) << "\nset xrange [" << DatNumber(low)
       << ":" << DatNumber(high) << "]\n"
       << "set arrow 1 from " << DatNumber(metrics[m].tolerance) << ", graph 0 to "
       << DatNumber(metrics[m].tolerance) << ", graph 1 nohead dt 3 lw 1.5 lc rgb '#555555'\n"
       << "set label 1 'tolerance' at " << DatNumber(metrics[m].tolerance)
       << ", graph 0.97 right offset -0.5, 0\n";
    if (m + 1 == metrics.size())
      gp << "set key at screen 0.5, 0.02 center bottom horizontal maxrows 1\n";
    else
      gp << "unset key\n";
    gp << "plot \\\n";
    size_t main_colour = 0, other_colour = 1;
    for (size_t k = 0; k < groups.size(); ++k) {
      const size_t colour = groups[k].main ? main_colour++ : other_colour++;
      gp << "  'pose_error_ecdf.dat' index " << m * groups.size() + k << " using 1:2 with steps "
         << (groups[k].main ? "lw 3 " : "lw 1.5 dt 2 ") << SeriesLineColour(colour) << " title "
         << GnuplotQuote(groups[k].name) << (k + 1 < groups.size() ? ", \\\n" : "\n");
    }
  }
  gp << "unset multiplot\n";
  std::string caption =
      "Per method, the fraction of its trials with a ground truth whose error is at most x (log "
      "axis): te = ||t_est - t_gt|| and re = the angle of R_est R_gt^T (BOP), both against the "
      "declared symmetric turn of the truth nearest the estimate. A trial without a pose never "
      "counts as within. Dotted: the spec's pose tolerance (" +
      tolerance_text + ").";
  if (groups.size() > 1 && !groups.back().main)
    caption += " Thick: all trials; dashed: the trials under one light source.";
  if (groups.size() < all_groups)
    caption += " Drawn: the " + std::to_string(groups.size()) + " of " +
               std::to_string(all_groups) +
               " settings with the most trials within the tolerances, best first.";
  caption += " Values: tables/pose_error_ecdf.csv.";
  Figure f("pose_error_ecdf", "ECDF of the translation and rotation errors per method", caption,
           data.str(), gp.str());
  f.width = 1100;
  f.height = 500;
  f.multiplot = true;
  s.Add(f);
  s.Add(values);
}

}  // namespace photomodel
