#include "reports/distribution_figures.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "reports/gnuplot.h"
#include "reports/trial_groups.h"

namespace photomodel {
namespace {

struct Truth {
  Pose pose;
  bool from_ground_truth = false;
};

Truth TruePose(const ReportContext& c, const Distribution& d) {
  if (d.base_kind == "ground_truth") return {d.base_pose, true};
  for (const auto& t : c.run->trials)
    if (t.ground_truth && t.cloth == d.cloth && SameLight(t.light_source, d.light_source) &&
        SameLux(t.lux, d.lux))
      return {*t.ground_truth, true};
  return {d.base_pose, false};
}

// Angle of the true pose on the scan's axis, relative to the base pose (0 when base == truth).
double TrueAngle(const Distribution& d, const Truth& truth) {
  if (d.axis != "z") return 0;
  return InPlaneErrorDeg(truth.pose, d.base_pose);
}

// One colour scale for every lux level of a cloth under a light source, so the change of peak
// height with lux (the point of Figs. 12-23) shows as a change of colour.
std::pair<double, double> SharedFitnessRange(const ReportContext& c, const Distribution& d) {
  double low = 1e300, high = -1e300;
  for (const auto& other : c.run->distributions)
    if (other.kind == Distribution::Kind::kXy && other.cloth == d.cloth &&
        SameLight(other.light_source, d.light_source))
      for (const auto& row : other.fitness)
        for (double v : row) {
          low = std::min(low, v);
          high = std::max(high, v);
        }
  if (low > high) return {0, 1};
  return {low, high > low ? high : low + 1e-9};
}

Figure XyFigure(const ReportContext& c, const Distribution& d) {
  const Truth truth = TruePose(c, d);
  const auto [low, high] = SharedFitnessRange(c, d);
  const std::string id =
      "dist_" + FileStem(d.cloth + "_" + d.light_source + "_" + LuxText(d.lux)) + "lx_xy";
  std::ostringstream data, gp;
  data << "# x_mm y_mm fitness (index 0: grid; index 1: true pose; index 2: peak)\n";
  for (size_t iy = 0; iy < d.y_mm.size(); ++iy) {
    for (size_t ix = 0; ix < d.x_mm.size(); ++ix)
      data << DatNumber(d.x_mm[ix]) << " " << DatNumber(d.y_mm[iy]) << " "
           << DatNumber(d.fitness[iy][ix]) << "\n";
    data << "\n";
  }
  data << "\n"
       << DatNumber(truth.pose.x_mm) << " " << DatNumber(truth.pose.y_mm) << "\n\n\n"
       << DatNumber(d.PeakX()) << " " << DatNumber(d.PeakY()) << "\n";
  gp << "set title "
     << GnuplotQuote("Fitness in the x-y plane: " + d.cloth + ", " + d.light_source + ", " +
                     LuxText(d.lux) + " lx")
     << "\n"
     << "set xlabel 'x (mm)'\nset ylabel 'y (mm)'\nset cblabel 'fitness'\n"
     << "set size ratio -1\nset autoscale fix\n"
     // viridis (perceptually uniform, colour-blind safe) at five of its stops
     << "set palette defined (0 '#440154', 1 '#3b528b', 2 '#21918c', 3 '#5ec962', 4 '#fde725')\n"
     << "set cbrange [" << DatNumber(low) << ":" << DatNumber(high) << "]\n"
     << "set key outside bottom center horizontal\nset bmargin 6\n"  // room for key and label
     << "plot '" << id << ".dat' index 0 using 1:2:3 with image notitle, \\\n"
     << "  '' index 1 using 1:2 with points pt 2 ps 3 lw 3 lc rgb 'black' title "
     << GnuplotQuote(truth.from_ground_truth ? "true pose" : "base pose of the scan") << ", \\\n"
     << "  '' index 2 using 1:2 with points pt 6 ps 3 lw 2 lc rgb 'magenta' title 'peak'\n";
  Figure f(id,
           "Fitness distribution in x-y: " + d.cloth + ", " + d.light_source + ", " +
               LuxText(d.lux) + " lx",
           "Full search over x and y through the scan's base pose (distributions/" + d.file +
               "); cross: " + (truth.from_ground_truth ? "true pose" : "base pose") +
               ", circle: peak. Colour scale (viridis) shared by every lux level of " + d.cloth +
               " under " + d.light_source + ", so peak heights compare across lux.",
           data.str(), gp.str());
  f.width = 700;
  f.height = 560;
  return f;
}

Figure AngleFigure(const ReportContext& c, const std::vector<const Distribution*>& scans) {
  const Distribution& first = *scans.front();
  const std::string id =
      "dist_" + FileStem(first.cloth + "_" + first.light_source) + "_angle_" + first.axis;
  std::ostringstream data, gp;
  data << "# one block per lux (index k): angle_deg fitness\n";
  for (size_t k = 0; k < scans.size(); ++k) {
    data << "# " << LuxText(scans[k]->lux) << " lx\n";
    for (size_t i = 0; i < scans[k]->angle_deg.size(); ++i)
      data << DatNumber(scans[k]->angle_deg[i]) << " " << DatNumber(scans[k]->fitness[0][i])
           << "\n";
    data << "\n\n";
  }
  const Truth truth = TruePose(c, first);
  const double true_angle = TrueAngle(first, truth);
  gp << "set title "
     << GnuplotQuote("Fitness against rotation about " + first.axis + ": " + first.cloth + ", " +
                     first.light_source)
     << "\n"
     << "set xlabel 'angle (deg)'\nset ylabel 'fitness'\nset grid\nset key outside right top\n"
     << "set arrow 1 from " << DatNumber(true_angle) << ", graph 0 to " << DatNumber(true_angle)
     << ", graph 1 nohead dt 2 lw 2 lc rgb 'black'\n"
     << "set label 1 " << GnuplotQuote(truth.from_ground_truth ? "true" : "base") << " at "
     << DatNumber(true_angle) << ", graph 0.04 left offset 0.5, 0\n"  // the curves peak above
     << "plot \\\n";
  for (size_t k = 0; k < scans.size(); ++k)
    gp << "  '" << id << ".dat' index " << k << " using 1:2 with lines lw 2 lc " << k + 1
       << " title '" << LuxText(scans[k]->lux) << " lx'"
       << (k + 1 < scans.size() ? ", \\\n" : "\n");
  return Figure(
      id, "Fitness against angle (" + first.axis + "): " + first.cloth + ", " + first.light_source,
      "One curve per lux; dashed line: the " +
          std::string(truth.from_ground_truth ? "true" : "base pose's") + " angle.",
      data.str(), gp.str());
}

}  // namespace

Section BuildDistributionSection(const ReportContext& c) {
  Section s("distributions", "Fitness distributions (Figs. 12-23)");
  if (c.run->distributions.empty()) {
    s.Add(Paragraph{"Not in this run: distributions/ is empty or missing."});
    return s;
  }
  // People read them by cloth, light source and ascending lux (file names sort "1000" < "400").
  std::vector<const Distribution*> all;
  for (const auto& d : c.run->distributions) all.push_back(&d);
  std::stable_sort(all.begin(), all.end(), [](const Distribution* a, const Distribution* b) {
    if (a->cloth != b->cloth) return NaturalLess(a->cloth, b->cloth);
    if (a->light_source != b->light_source) return a->light_source < b->light_source;
    return a->lux < b->lux;
  });
  Table peaks;
  peaks.id = "distribution_peaks";
  peaks.title = "Peaks of the fitness distributions";
  peaks.columns = {"file",
                   "cloth",
                   "light_source",
                   "lux",
                   "kind",
                   "peak_fitness",
                   "peak_x_mm_or_deg",
                   "peak_y_mm",
                   "true_x_mm_or_deg",
                   "true_y_mm",
                   "peak_offset"};
  for (const Distribution* p : all) {
    const Distribution& d = *p;
    const Truth truth = TruePose(c, d);
    const bool xy = d.kind == Distribution::Kind::kXy;
    const double tx = xy ? truth.pose.x_mm : TrueAngle(d, truth);
    const double ty = xy ? truth.pose.y_mm : NAN;
    const double offset =
        xy ? std::hypot(d.PeakX() - tx, d.PeakY() - ty) : std::abs(d.PeakX() - tx);
    peaks.AddRow({d.file, d.cloth, d.light_source, LuxText(d.lux), xy ? "xy" : "angle_" + d.axis,
                  Cell::Number(d.PeakValue()), Cell::Number(d.PeakX(), 1),
                  Cell::Number(xy ? d.PeakY() : NAN, 1), Cell::Number(tx, 1), Cell::Number(ty, 1),
                  Cell::Number(offset, 1)});
  }
  peaks.note =
      "peak_offset: distance of the peak from the true pose (mm for x-y, degrees for angle).";
  s.Add(peaks);
  // Angle scans: one figure per cloth, light and axis, a curve per lux.
  std::map<std::string, std::vector<const Distribution*>> angle_groups;
  std::vector<std::string> order;
  for (const Distribution* d : all) {
    if (d->kind == Distribution::Kind::kXy) {
      s.Add(XyFigure(c, *d));
      continue;
    }
    const std::string key = d->cloth + "|" + d->light_source + "|" + d->axis;
    if (!angle_groups.count(key)) order.push_back(key);
    angle_groups[key].push_back(d);  // in ascending lux, as `all` is
  }
  for (const auto& key : order) s.Add(AngleFigure(c, angle_groups[key]));
  return s;
}

}  // namespace photomodel
