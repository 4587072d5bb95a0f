#include "reports/distribution_figures.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "reports/gnuplot.h"
#include "reports/palettes.h"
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
        SameLux(t.lux, d.lux) && (!d.repeat || t.repeat == *d.repeat))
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
std::pair<double, double> SharedFitnessRange(const std::vector<const Distribution*>& scans) {
  double low = 1e300, high = -1e300;
  for (const auto* d : scans)
    for (const auto& row : d->fitness)
      for (double v : row) {
        low = std::min(low, v);
        high = std::max(high, v);
      }
  if (low > high) return {0, 1};
  return {low, high > low ? high : low + 1e-9};
}

// The trials that searched the scanned frame: the scan's repeat when the file names it, else
// every repeat of the condition.
std::vector<const TrialRecord*> TrialsOfScan(const ReportContext& c, const Distribution& d) {
  return Select(c.run->trials, [&](const TrialRecord& t) {
    return t.cloth == d.cloth && SameLight(t.light_source, d.light_source) && SameLux(t.lux, d.lux) &&
           (!d.repeat || t.repeat == *d.repeat) && HasEstimate(t);
  });
}

std::string PaperFigureText(const std::string& cloth, const std::string& light, bool xy) {
  const int number = PaperDistributionFigure(cloth, light, xy);
  return number ? "Fig. " + std::to_string(number) : std::string();
}

std::string TurnsText(const std::vector<double>& turns) {
  std::string text;
  for (double t : turns) text += (text.empty() ? "" : ", ") + FormatNumber(t, 0);
  return text;
}

// Grid edges: half a step beyond the outer cell centres, so `with image` shows whole cells.
std::pair<double, double> AxisRange(const std::vector<double>& centres) {
  if (centres.empty()) return {-1, 1};
  const double half = centres.size() > 1 ? std::abs(centres[1] - centres[0]) / 2 : 1;
  return {std::min(centres.front(), centres.back()) - half,
          std::max(centres.front(), centres.back()) + half};
}

Figure XyPanelsFigure(const ReportContext& c, const std::vector<const Distribution*>& scans) {
  const Distribution& first = *scans.front();
  const std::string id = "dist_" + FileStem(first.cloth + "_" + first.light_source) + "_xy";
  const auto [low, high] = SharedFitnessRange(scans);
  const size_t n = scans.size(), columns = std::min<size_t>(n, 3), rows = (n + columns - 1) / columns;
  // Pixels: square panels of 320 with 75 between them, room for the labels, the colour box at the
  // right and the key at the bottom.
  const int panel = 320, gap = 75, vgap = 105, left = 75, right = 150, top_px = 65;
  const bool spare_cell = n < rows * columns;  // the key goes there, else below the panels
  const int bottom_px = spare_cell ? 60 : 110;
  // At least wide enough for the key's one row.
  const int width = std::max(
      760, left + static_cast<int>(columns) * panel + (static_cast<int>(columns) - 1) * gap + right);
  const int height = top_px + static_cast<int>(rows) * panel + (static_cast<int>(rows) - 1) * vgap + bottom_px;
  const double top = 1.0 - double(top_px) / height, bottom = double(bottom_px) / height;
  const std::vector<double> turns = ClothSymmetries(c.run->trials, first.cloth);

  std::ostringstream data, gp;
  data << "# per lux panel k (ascending lux): index 4k: grid x_mm y_mm fitness; 4k+1: the trials' "
          "estimates x_mm y_mm; 4k+2: true pose; 4k+3: peak\n";
  gp << "unset label\nunset arrow\n"
     << "set xlabel 'x (mm)'\nset ylabel 'y (mm)'\nset cblabel 'fitness F (one scale, all panels)'\n"
     << ViridisPaletteCommand() << "set cbrange [" << DatNumber(low) << ":" << DatNumber(high)
     << "]\nset size ratio -1\nset tics out\n"
     << "set multiplot layout " << rows << "," << columns << " margins screen "
     << DatNumber(double(left) / width) << "," << DatNumber(1.0 - double(right) / width) << ","
     << DatNumber(bottom) << "," << DatNumber(top) << " spacing screen "
     << DatNumber(double(gap) / width) << "," << DatNumber(double(vgap) / height) << " title "
     << GnuplotQuote((PaperFigureText(first.cloth, first.light_source, true).empty()
                          ? std::string()
                          : PaperFigureText(first.cloth, first.light_source, true) + " (paper): ") +
                     "F in the x-y plane, " + first.cloth + ", " + first.light_source + " light")
     << "\n";
  size_t estimates = 0, outside = 0;
  std::string truth_kind = "true pose";
  for (size_t k = 0; k < n; ++k) {
    const Distribution& d = *scans[k];
    const Truth truth = TruePose(c, d);
    if (!truth.from_ground_truth) truth_kind = "base pose of the scan";
    const auto [x0, x1] = AxisRange(d.x_mm);
    const auto [y0, y1] = AxisRange(d.y_mm);
    for (size_t iy = 0; iy < d.y_mm.size(); ++iy) {
      for (size_t ix = 0; ix < d.x_mm.size(); ++ix)
        data << DatNumber(d.x_mm[ix]) << " " << DatNumber(d.y_mm[iy]) << " "
             << DatNumber(d.fitness[iy][ix]) << "\n";
      data << "\n";
    }
    data << "\n# " << LuxText(d.lux) << " lx: estimates\n";
    const auto trials = TrialsOfScan(c, d);
    for (const auto* t : trials) {
      data << DatNumber(t->best_pose.x_mm) << " " << DatNumber(t->best_pose.y_mm) << "\n";
      outside += t->best_pose.x_mm < x0 || t->best_pose.x_mm > x1 || t->best_pose.y_mm < y0 ||
                 t->best_pose.y_mm > y1;
    }
    estimates += trials.size();
    if (trials.empty()) data << "NaN NaN\n";  // keeps the block, so the indices stay in step
    data << "\n\n"
         << DatNumber(truth.pose.x_mm) << " " << DatNumber(truth.pose.y_mm) << "\n\n\n"
         << DatNumber(d.PeakX()) << " " << DatNumber(d.PeakY()) << "\n\n\n";
    const bool last = k + 1 == n;
    gp << "set title " << GnuplotQuote(LuxText(d.lux) + " lx (peak F " + FormatNumber(d.PeakValue(), 3) + ")")
       << "\nset xrange [" << DatNumber(x0) << ":" << DatNumber(x1) << "]\nset yrange ["
       << DatNumber(y0) << ":" << DatNumber(y1) << "]\n";
    if (last)
      gp << "set colorbox user origin screen " << DatNumber(1.0 - 115.0 / width) << ","
         << DatNumber(bottom) << " size screen " << DatNumber(18.0 / width) << ","
         << DatNumber(top - bottom - 30.0 / height) << "\n"
         << (spare_cell
                 ? "set key at screen " +
                       DatNumber((left + (n % columns) * (panel + gap) + panel / 2.0) / width) +
                       "," + DatNumber((bottom_px + panel / 2.0) / height) + " center center vertical\n"
                 : std::string("set key at screen 0.46,0.012 center bottom horizontal\n"));
    else
      gp << "unset colorbox\nunset key\n";
    const std::string block = "'" + id + ".dat' index ";
    // Markers with a halo (a wide line under a narrow one) stay visible on dark and light cells;
    // the key shows the titled, dark one. The estimates come last: open rings, the truth shows
    // through them.
    gp << "plot " << block << 4 * k << " using 1:2:3 with image notitle, \\\n"
       << "  " << block << 4 * k + 2 << " using 1:2 with points pt 2 ps 2.6 lw 5 lc rgb 'white' "
       << "notitle, \\\n"
       << "  " << block << 4 * k + 2 << " using 1:2 with points pt 2 ps 2.6 lw 2 lc rgb 'black' title "
       << GnuplotQuote(truth_kind + (turns.empty() ? "" : " and its symmetric turns")) << ", \\\n"
       << "  " << block << 4 * k + 3 << " using 1:2 with points pt 12 ps 2.2 lw 4 lc rgb 'white' "
       << "notitle, \\\n"
       << "  " << block << 4 * k + 3 << " using 1:2 with points pt 12 ps 2.2 lw 2 "
       << SeriesLineColour(4) << " title 'peak of the scan', \\\n"
       << "  " << block << 4 * k + 1 << " using 1:2 with points pt 6 ps 1.4 lw 3.5 lc rgb 'black' "
       << "title 'estimates (trials)', \\\n"
       << "  " << block << 4 * k + 1 << " using 1:2 with points pt 6 ps 1.4 lw 1.2 lc rgb 'white' "
       << "notitle\n";
  }
  gp << "unset multiplot\n";

  const std::string paper = PaperFigureText(first.cloth, first.light_source, true);
  std::string caption =
      (paper.empty() ? "No counterpart in the paper (its Figs. 12-23 show No.2, No.3 and No.11). "
                     : "The paper's " + paper + ". ") +
      "Full search over x and y through the scan's base pose, one panel per lux (" +
      std::to_string(n) + "), all on one viridis colour scale (F from " + FormatNumber(low, 3) +
      " to " + FormatNumber(high, 3) +
      "), so the change of peak height with lux shows as a change of colour. Cross: the " +
      truth_kind + "; diamond: the scan's peak; rings: the " + std::to_string(estimates) +
      " estimates of the trials on the scanned frame" +
      (outside ? " (" + std::to_string(outside) + " outside the window, not drawn)" : "") + ".";
  if (!turns.empty())
    caption += " " + first.cloth + " declares symmetric turns of " + TurnsText(turns) +
               " deg about its own z axis: they turn the cloth about its origin and so share the "
               "truth's x-y position (the angle figure marks them).";
  caption += " Scans: distributions/" + first.cloth + "_" + first.light_source + "_*lx_xy.json.";
  Figure f(id,
           (paper.empty() ? std::string() : paper + ": ") + "fitness in x-y, " + first.cloth + ", " +
               first.light_source + " light, " + std::to_string(n) + (n == 1 ? " lux level" : " lux levels"),
           caption, data.str(), gp.str());
  f.width = width;
  f.height = height;
  f.multiplot = true;
  return f;
}

// Wraps an angle to [-180, 180).
double Wrap180(double a) { return a - 360.0 * std::floor((a + 180.0) / 360.0); }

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
  // Turns about the model's own z axis show on a z scan only.
  const std::vector<double> turns =
      first.axis == "z" ? ClothSymmetries(c.run->trials, first.cloth) : std::vector<double>{};
  const std::string paper = PaperFigureText(first.cloth, first.light_source, false);
  gp << "set title "
     << GnuplotQuote((paper.empty() ? std::string() : paper + " (paper): ") +
                     "F against rotation about " + first.axis + ", " + first.cloth + ", " +
                     first.light_source + " light")
     << "\n"
     << "set xlabel 'angle (deg)'\nset ylabel 'fitness F'\nset grid\nset key outside right top\n"
     << "set arrow 1 from " << DatNumber(true_angle) << ", graph 0 to " << DatNumber(true_angle)
     << ", graph 1 nohead dt 2 lw 2 lc rgb 'black'\n"
     << "set label 1 " << GnuplotQuote(truth.from_ground_truth ? "true" : "base") << " at "
     << DatNumber(true_angle) << ", graph 0.04 left offset 0.5, 0\n";  // the curves peak above
  for (size_t i = 0; i < turns.size(); ++i) {
    const double at = Wrap180(true_angle + turns[i]);
    gp << "set arrow " << i + 2 << " from " << DatNumber(at) << ", graph 0 to " << DatNumber(at)
       << ", graph 1 nohead dt 3 lw 2 lc rgb '#555555'\n"
       << "set label " << i + 2 << " " << GnuplotQuote("turn " + FormatNumber(turns[i], 0))
       << " at " << DatNumber(at) << ", graph 0.04 left offset 0.5, 0\n";
  }
  gp << "plot \\\n";
  for (size_t k = 0; k < scans.size(); ++k)
    gp << "  '" << id << ".dat' index " << k << " using 1:2 with lines lw 2 " << SeriesLineColour(k)
       << " title '" << LuxText(scans[k]->lux) << " lx'" << (k + 1 < scans.size() ? ", \\\n" : "\n");
  std::string caption =
      (paper.empty() ? std::string("No counterpart in the paper. ") : "The paper's " + paper + ". ") +
      "One curve per lux; dashed line: the " +
      std::string(truth.from_ground_truth ? "true" : "base pose's") + " angle";
  if (!turns.empty())
    caption += "; dotted: its declared symmetric turns (" + TurnsText(turns) +
               " deg), where a peak is as true as at the truth";
  caption += ".";
  return Figure(id,
                (paper.empty() ? std::string() : paper + ": ") + "fitness against angle (" +
                    first.axis + "), " + first.cloth + ", " + first.light_source + " light",
                caption, data.str(), gp.str());
}

}  // namespace

int PaperDistributionFigure(const std::string& cloth, const std::string& light_source, bool xy) {
  const std::vector<std::string> cloths = {"No.2", "No.3", "No.11"};
  const auto it = std::find(cloths.begin(), cloths.end(), cloth);
  const int light = SameLight(light_source, "fluorescent") ? 0 : SameLight(light_source, "led") ? 1 : -1;
  if (it == cloths.end() || light < 0) return 0;
  return 12 + 4 * static_cast<int>(it - cloths.begin()) + 2 * light + (xy ? 0 : 1);
}

Section BuildDistributionSection(const ReportContext& c) {
  Section s("distributions", "Fitness distributions (Figs. 12-23)");
  if (c.run->distributions.empty()) {
    s.Add(Paragraph{"Not in this run: distributions/ is empty or missing."});
    return s;
  }
  // People read them by cloth, light source, x-y before angle (the paper's order) and ascending
  // lux (file names sort "1000" < "400").
  std::vector<const Distribution*> all;
  for (const auto& d : c.run->distributions) all.push_back(&d);
  std::stable_sort(all.begin(), all.end(), [](const Distribution* a, const Distribution* b) {
    if (a->cloth != b->cloth) return NaturalLess(a->cloth, b->cloth);
    if (a->light_source != b->light_source) return a->light_source < b->light_source;
    if (a->kind != b->kind) return a->kind == Distribution::Kind::kXy;
    if (a->axis != b->axis) return a->axis < b->axis;
    return a->lux < b->lux;
  });
  Table peaks;
  peaks.id = "distribution_peaks";
  peaks.title = "Peaks of the fitness distributions";
  peaks.columns = {"cloth",
                   "light_source",
                   "lux",
                   "kind",
                   "peak_fitness",
                   "f_at_true_pose",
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
    const double at_truth =
        d.base_kind == "ground_truth" && d.fitness_at_base ? *d.fitness_at_base : NAN;
    peaks.AddRow({d.cloth, d.light_source, LuxText(d.lux), xy ? "xy" : "angle_" + d.axis,
                  Cell::Number(d.PeakValue()), Cell::Number(at_truth), Cell::Number(d.PeakX(), 1),
                  Cell::Number(xy ? d.PeakY() : NAN, 1), Cell::Number(tx, 1), Cell::Number(ty, 1),
                  Cell::Number(offset, 1)});
  }
  peaks.note =
      "peak_offset: distance of the peak from the true pose (mm for x-y, degrees for angle); "
      "f_at_true_pose: F at the scan's base pose when that is the ground truth. Each row is the "
      "file distributions/<cloth>_<light>_<lux>lx_<kind>.json.";
  s.Add(peaks);
  // One x-y figure (a panel per lux) and one angle figure (a curve per lux) per cloth, light and
  // axis, in the order of `all`.
  std::map<std::string, std::vector<const Distribution*>> groups;
  std::vector<std::string> order;
  for (const Distribution* d : all) {
    const std::string key = d->cloth + "|" + d->light_source + "|" +
                            (d->kind == Distribution::Kind::kXy ? std::string("xy") : d->axis);
    if (!groups.count(key)) order.push_back(key);
    groups[key].push_back(d);  // in ascending lux, as `all` is
  }
  for (const auto& key : order) {
    const auto& scans = groups[key];
    s.Add(scans.front()->kind == Distribution::Kind::kXy ? XyPanelsFigure(c, scans)
                                                         : AngleFigure(c, scans));
  }
  return s;
}

}  // namespace photomodel
