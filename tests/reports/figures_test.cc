// The paper-style figures (issue 18 item 7): their data files and scripts, checked as text, so
// the tests need no gnuplot and cannot pass on a picture nobody looked at for the wrong reason.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "reports/distribution_figures.h"
#include "reports/fitness_tables.h"
#include "reports/gnuplot.h"
#include "reports/palettes.h"
#include "reports/paper_agreement.h"
#include "reports/pose_accuracy.h"
#include "reports/pose_error_ecdf.h"
#include "reports/report.h"
#include "reports/runtime_ecdf.h"
#include "reports/trial_groups.h"
#include "tests/reports/synthetic_run.h"
#include "tests/util/file_text.h"

namespace photomodel {
namespace {
namespace fs = std::filesystem;

size_t Count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + what.size())) ++n;
  return n;
}

// gnuplot's data blocks: separated by two blank lines.
std::vector<std::string> Blocks(const std::string& data) {
  std::vector<std::string> blocks;
  size_t start = data.find('\n') + 1;  // after the header comment
  for (size_t end; (end = data.find("\n\n\n", start)) != std::string::npos; start = end + 3)
    blocks.push_back(data.substr(start, end + 1 - start));
  return blocks;
}

const Figure* FindFigure(const Section& s, const std::string& id) {
  for (const auto& b : s.blocks)
    if (const auto* f = std::get_if<Figure>(&b); f && f->id == id) return f;
  return nullptr;
}

const Table* FindTable(const Section& s, const std::string& id) {
  for (const auto& b : s.blocks)
    if (const auto* t = std::get_if<Table>(&b); t && t->id == id) return t;
  return nullptr;
}

class FiguresTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::MakeTempDir("figures");
    options_.torn_last_line = false;
    testing::WriteSyntheticRun(dir_, options_);
    run_ = ReadRun(dir_);
    paper_ = ReadPaperTables(PaperTablesPath());
    context_ = MakeReportContext(run_, &paper_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  testing::SyntheticRunOptions options_;
  std::string dir_;
  RunData run_;
  PaperTables paper_;
  ReportContext context_;
};

TEST(Palettes, OkabeItoAndViridis) {
  EXPECT_EQ(SeriesColour(0), "#E69F00");
  EXPECT_EQ(SeriesColour(3), "#0072B2");
  EXPECT_EQ(SeriesColour(8), SeriesColour(0));  // eight colours, then they repeat
  EXPECT_EQ(SeriesLineColour(1), "lc rgb '#56B4E9'");
  const std::string viridis = ViridisPaletteCommand();
  EXPECT_EQ(viridis.rfind("set palette defined (0 '#440154', 1 '#472D7B'", 0), 0u) << viridis;
  EXPECT_NE(viridis.find("8 '#FDE725')"), std::string::npos) << viridis;
}

TEST(Distributions, PaperFigureNumbers) {
  EXPECT_EQ(PaperDistributionFigure("No.2", "fluorescent", true), 12);
  EXPECT_EQ(PaperDistributionFigure("No.2", "LED", false), 15);
  EXPECT_EQ(PaperDistributionFigure("No.3", "fluorescent", false), 17);
  EXPECT_EQ(PaperDistributionFigure("No.11", "fluorescent", true), 20);
  EXPECT_EQ(PaperDistributionFigure("No.11", "led", false), 23);
  EXPECT_EQ(PaperDistributionFigure("No.5", "fluorescent", true), 0);
  EXPECT_EQ(PaperDistributionFigure("No.2", "halogen", true), 0);
}

// One figure per cloth x light: a panel per lux, one colour scale, the estimates on top.
TEST_F(FiguresTest, XyDistributionsArePanelsOnOneScale) {
  const Section s = BuildDistributionSection(context_);
  EXPECT_EQ(FindFigure(s, "dist_No_11_led_100lx_xy"), nullptr);  // no figure per lux any more
  const Figure* f = FindFigure(s, "dist_No_11_led_xy");
  ASSERT_NE(f, nullptr);
  EXPECT_TRUE(f->multiplot);
  EXPECT_EQ(Count(f->script, "with image"), 3u);  // 100, 700, 1300 lx
  EXPECT_EQ(Count(f->script, "set multiplot layout 1,3"), 1u);
  EXPECT_EQ(Count(f->script, "set cbrange"), 1u);  // set once, before the panels
  // The synthetic scans: F = 1 - (x^2 + y^2) / 1000 - lux / 5000 on x = -20..20, y = -10..10:
  // lowest at a corner at 1300 lx, highest at the centre at 100 lx.
  EXPECT_NE(f->script.find("set cbrange [" + DatNumber(1 - 500 / 1000.0 - 1300 / 5000.0) + ":" +
                           DatNumber(1 - 100 / 5000.0) + "]"),
            std::string::npos)
      << f->script;
  EXPECT_NE(f->script.find(ViridisPaletteCommand()), std::string::npos);
  EXPECT_EQ(Count(f->script, "unset colorbox"), 2u);  // one colour box, on the last panel
  EXPECT_EQ(Count(f->script, "set colorbox user"), 1u);
  EXPECT_NE(f->title.find("Fig. 22"), std::string::npos) << f->title;
  EXPECT_NE(f->caption.find("The paper's Fig. 22."), std::string::npos) << f->caption;
  // Blocks 4k..4k+3: grid, estimates, truth, peak. The 100 lx estimates are the synthetic
  // trials' x = te = 2 + 3 t, y = 0.
  const auto blocks = Blocks(f->data);
  ASSERT_EQ(blocks.size(), 12u);
  EXPECT_EQ(blocks[1], "# 100 lx: estimates\n2 0\n5 0\n8 0\n");
  EXPECT_EQ(blocks[2], "0 0\n");  // the true pose
  std::istringstream grid(blocks[0]);
  size_t points = 0;
  for (std::string line; std::getline(grid, line);) points += !line.empty();
  EXPECT_EQ(points, 15u);  // 5 x 3
  // Drawn twice (PNG, SVG) by running the whole script again: replot repeats only one panel.
  const std::string full = FullGnuplotScript(*f);
  EXPECT_EQ(full.find("replot"), std::string::npos);
  EXPECT_EQ(Count(full, "unset multiplot"), 2u);
}

TEST_F(FiguresTest, AngleFigureMarksTheDeclaredTurns) {
  for (auto& t : run_.trials)
    if (t.cloth == "No.11") t.symmetries_deg = {180};
  const Section s = BuildDistributionSection(MakeReportContext(run_, &paper_));
  const Figure* f = FindFigure(s, "dist_No_11_fluorescent_angle_z");
  ASSERT_NE(f, nullptr);
  EXPECT_NE(f->title.find("Fig. 21"), std::string::npos) << f->title;
  EXPECT_NE(f->script.find("set arrow 2 from -180, graph 0"), std::string::npos) << f->script;
  EXPECT_NE(f->script.find("'turn 180'"), std::string::npos);
  EXPECT_NE(f->caption.find("declared symmetric turns (180 deg)"), std::string::npos);
  const Figure* xy = FindFigure(s, "dist_No_11_fluorescent_xy");
  ASSERT_NE(xy, nullptr);
  EXPECT_NE(xy->caption.find("share the truth's x-y position"), std::string::npos) << xy->caption;
}

// Figs. 10-11: cloths are categories, so grouped points with error bars, no lines across them.
TEST_F(FiguresTest, FitnessPerClothIsGroupedPoints) {
  const Section s = BuildFitnessSection(context_);
  const Figure* f = FindFigure(s, "fitness_per_cloth_led");
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(Count(f->script, "lines"), 1u) << f->script;  // the threshold, the only line
  EXPECT_NE(f->script.find("threshold with lines"), std::string::npos);
  EXPECT_EQ(Count(f->script, "with yerrorbars"), 3u);  // one per lux
  EXPECT_EQ(Count(f->script, "with points pt"), 3u);   // the paper's values
  EXPECT_NE(f->script.find("set xtics ('No.2' 1, 'No.11' 2) scale 0"), std::string::npos);
  for (size_t k = 0; k < 3; ++k)
    EXPECT_EQ(Count(f->script, SeriesLineColour(k)), 2u) << k;  // ours and the paper's
  // Dodged within a cloth: 100 lx left, 1300 lx right of the cloth's position.
  EXPECT_NE(f->script.find("using ($1-0.36):3:4"), std::string::npos) << f->script;
  EXPECT_NE(f->script.find("using ($1+0.36):11:12"), std::string::npos) << f->script;
}

// A paper run: ours against the paper's cells, with the y = x line and the numbers.
TEST_F(FiguresTest, PaperScatterHasTheNumbers) {
  std::vector<const TrialRecord*> trials;
  for (const auto& t : run_.trials) trials.push_back(&t);
  const auto a = ComparePaper(context_, trials);
  ASSERT_TRUE(a.has_value());
  // Recomputed here: best of the 3 synthetic trials (t = 2) against the paper, every cell.
  std::vector<double> x, y;
  for (const std::string light : {"fluorescent", "led"})
    for (size_t c = 0; c < 2; ++c)
      for (double lux : {100.0, 700.0, 1300.0}) {
        const auto p = paper_.Fitness(light, lux, c == 0 ? "No.2" : "No.11");
        ASSERT_TRUE(p.has_value());
        x.push_back(*p);
        y.push_back(testing::SyntheticFitness(light, c, lux, 2, 0));
      }
  ASSERT_EQ(a->cells.size(), x.size());
  double mx = 0, my = 0, sq = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    mx += x[i] / x.size();
    my += y[i] / y.size();
    sq += (x[i] - y[i]) * (x[i] - y[i]);
  }
  double sxy = 0, sxx = 0, syy = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
  }
  EXPECT_NEAR(a->pearson_r, sxy / std::sqrt(sxx * syy), 1e-12);
  EXPECT_NEAR(a->rms, std::sqrt(sq / x.size()), 1e-12);
  EXPECT_NEAR(a->mean_paper, mx, 1e-12);
  ASSERT_EQ(a->by_light.size(), 2u);
  EXPECT_EQ(a->by_light[0].cells, 6u);
  const Figure f = PaperScatterFigure(*a);
  EXPECT_NE(f.script.find("x with lines dt 2 lw 1.5 lc rgb '#555555' title 'y = x'"),
            std::string::npos);
  EXPECT_NE(f.script.find("set size ratio -1"), std::string::npos);
  EXPECT_NE(f.caption.find("RMS difference " + FormatNumber(a->rms, 3)), std::string::npos);
  EXPECT_NE(f.caption.find("per light source (ours vs paper): fluorescent "), std::string::npos);
  EXPECT_EQ(Blocks(f.data).size(), 2u);
}

TrialRecord HistoryTrial(const std::string& cloth, int repeat,
                         const std::vector<std::pair<int64_t, double>>& history) {
  TrialRecord t;
  t.cloth = cloth;
  t.light_source = "fluorescent";
  t.lux = 700;
  t.repeat = repeat;
  for (size_t g = 0; g < history.size(); ++g)
    t.history.push_back({static_cast<int>(g), history[g].first, history[g].second, 0});
  t.evaluations = history.back().first;
  t.fitness = history.back().second;
  return t;
}

// Targets q x F_ref: F at the truth where a scan of the frame records it, else the best found.
TEST(RuntimeEcdf, TargetsRelativeToEachProblem) {
  RunData run;
  run.trials.push_back(HistoryTrial("No.1", 0, {{60, 0.5}, {120, 0.8}, {180, 0.96}}));
  run.trials.push_back(HistoryTrial("No.2", 0, {{60, 0.3}, {120, 0.6}, {180, 0.6}}));
  run.trials.push_back(HistoryTrial("No.9", 0, {{60, -0.2}, {120, -0.1}}));  // F_ref <= 0: left out
  Distribution scan;
  scan.cloth = "No.1";
  scan.light_source = "fluorescent";
  scan.lux = 700;
  scan.repeat = 0;
  scan.base_kind = "ground_truth";
  scan.fitness_at_base = 1.0;
  run.distributions.push_back(scan);
  const auto problems = EcdfProblems(run);
  ASSERT_EQ(problems.size(), 3u);
  EXPECT_DOUBLE_EQ(problems[2].reference, -0.1);
  EXPECT_EQ(problems[0].key, "No.1/fluorescent/700lx/r0");
  EXPECT_TRUE(problems[0].reference_is_truth);
  EXPECT_DOUBLE_EQ(problems[0].reference, 1.0);
  EXPECT_FALSE(problems[1].reference_is_truth);
  EXPECT_DOUBLE_EQ(problems[1].reference, 0.6);
  // Another repeat of the frame has no F at the truth.
  run.distributions[0].repeat = 1;
  EXPECT_FALSE(EcdfProblems(run)[0].reference_is_truth);
  run.distributions[0].repeat = 0;
  // A record's own F at the truth comes first, scan or not.
  {
    RunData recorded = run;
    recorded.trials[1].fitness_at_truth = 0.75;
    recorded.trials[0].fitness_at_truth = 0.9;
    const auto with_records = EcdfProblems(recorded);
    EXPECT_TRUE(with_records[1].reference_is_truth);
    EXPECT_DOUBLE_EQ(with_records[1].reference, 0.75);
    EXPECT_DOUBLE_EQ(with_records[0].reference, 0.9);
  }

  ASSERT_EQ(RelativeTargets().size(), 11u);  // 0.50, 0.55, ..., 0.95, 0.99
  std::vector<const TrialRecord*> trials = {&run.trials[0], &run.trials[1], &run.trials[2]};
  const RuntimeEcdf curve = MakeRuntimeEcdf("all", trials, problems);
  EXPECT_EQ(curve.pairs, 22u);  // No.9 has no relative targets
  EXPECT_EQ(curve.trials, 2u);
  EXPECT_DOUBLE_EQ(curve.median_budget, 180);  // COCO's cross: the median of 180 and 180
  // No.1 reaches q <= 0.5 at 60, q <= 0.8 (7 targets) at 120, q <= 0.95 (10) at 180; No.2 (F_ref
  // 0.6) reaches 0.3 = 0.5 F_ref at 60 and all 11 targets at 120.
  EXPECT_DOUBLE_EQ(EcdfAt(curve, 59), 0.0);
  EXPECT_DOUBLE_EQ(EcdfAt(curve, 60), 2.0 / 22);
  EXPECT_DOUBLE_EQ(EcdfAt(curve, 120), 18.0 / 22);
  EXPECT_DOUBLE_EQ(EcdfAt(curve, 1e9), 21.0 / 22);
}

// A sweep of 10 settings: the figure draws the 8 best (the palette has 8 colours), the CSV all.
TEST(RuntimeEcdf, ManySettingsDrawTheEightBest) {
  RunData run;
  for (int k = 0; k < 10; ++k)
    for (int repeat = 0; repeat < 2; ++repeat) {
      // Setting sK reaches F = 1 after 60 (K + 1) evaluations; all reach it, the later the worse.
      TrialRecord t = HistoryTrial("No.1", repeat, {{60, 0.1}, {60 * (k + 1), 1.0}, {1000, 1.0}});
      // std::string on both sides: gcc 12 warns falsely on a literal here in a unity build.
      t.setting = std::string("s") + std::to_string(k);
      t.ground_truth = Pose{};
      t.translation_error_mm = 1.0 + k;  // worse settings, larger errors
      t.rotation_error_deg = 1.0;
      run.trials.push_back(t);
    }
  ReportContext c = MakeReportContext(run, nullptr);
  Section s;
  AddRuntimeEcdf(c, s);
  const Figure* f = FindFigure(s, "runtime_ecdf");
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(Count(f->script, "with steps"), 8u);
  EXPECT_EQ(f->script.find("title 's8'"), std::string::npos);
  EXPECT_EQ(f->script.find("title 's9'"), std::string::npos);
  EXPECT_LT(f->script.find("title 's0'"), f->script.find("title 's1'"));  // best first
  EXPECT_NE(f->caption.find("Drawn: the 8 of 10 settings"), std::string::npos) << f->caption;
  EXPECT_EQ(FindTable(s, "runtime_ecdf")->columns.size(), 11u);
  Section pose;
  AddPoseErrorEcdf(c, pose);
  const Figure* p = FindFigure(pose, "pose_error_ecdf");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(Count(p->script, "with steps"), 16u);  // 8 per panel
  EXPECT_EQ(p->script.find("title 's9'"), std::string::npos);
  EXPECT_NE(p->caption.find("Drawn: the 8 of 10 settings"), std::string::npos) << p->caption;
  EXPECT_EQ(FindTable(pose, "pose_error_ecdf")->rows.size(), 2u * 10 * 2);  // metrics x settings x trials
}

TEST_F(FiguresTest, RuntimeEcdfFigureAndCsv) {
  Section s;
  AddRuntimeEcdf(context_, s);
  const Figure* f = FindFigure(s, "runtime_ecdf");
  ASSERT_NE(f, nullptr);
  EXPECT_NE(f->script.find("set logscale x"), std::string::npos);
  // One setting under two lights: the aggregate (thick) and one dashed curve per light.
  EXPECT_EQ(Count(f->script, "with steps lw 3"), 1u);
  EXPECT_EQ(Count(f->script, "with steps lw 1.5 dt 2"), 2u);
  EXPECT_EQ(Count(f->script, "index 1 every ::0::0 using 1:2 with points pt 2"), 1u);  // its cross
  // The synthetic run: 12 frames, the 6 of No.11 with a scan through the truth.
  EXPECT_NE(f->caption.find("aggregated over 12 problems"), std::string::npos) << f->caption;
  EXPECT_NE(f->caption.find("F at the true pose for 6 problems"), std::string::npos) << f->caption;
  const Table* problems = FindTable(s, "runtime_ecdf_problems");
  ASSERT_NE(problems, nullptr);
  EXPECT_TRUE(problems->csv_only);
  EXPECT_EQ(problems->rows.size(), 12u);
  const Table* values = FindTable(s, "runtime_ecdf");
  ASSERT_NE(values, nullptr);
  EXPECT_TRUE(values->csv_only);
  EXPECT_EQ(values->columns.size(), 4u);  // evaluations, all trials, fluorescent, led
}

TEST(PoseErrorEcdf, CountsTrialsWithoutAPoseAsNeverWithin) {
  std::vector<TrialRecord> trials(5);
  const double errors[] = {1, 4, 10, 2};
  for (size_t i = 0; i < 4; ++i) {
    trials[i].ground_truth = Pose{};
    trials[i].translation_error_mm = errors[i];
  }
  trials[3].termination = "no_estimate";  // its error is of a placeholder pose
  // trials[4]: no ground truth, not counted
  std::vector<const TrialRecord*> all;
  for (const auto& t : trials) all.push_back(&t);
  const ErrorEcdf e = MakeErrorEcdf(all, TranslationError);
  EXPECT_EQ(e.trials_with_truth, 4u);
  EXPECT_EQ(e.errors, (std::vector<double>{1, 4, 10}));
  EXPECT_DOUBLE_EQ(ErrorEcdfAt(e, 0.5), 0.0);
  EXPECT_DOUBLE_EQ(ErrorEcdfAt(e, 4), 0.5);
  EXPECT_DOUBLE_EQ(ErrorEcdfAt(e, 100), 0.75);
}

// Without a recorded error, re is computed against the nearest declared turn of the truth.
TEST(PoseErrorEcdf, RotationErrorIsSymmetryAware) {
  TrialRecord t;
  t.ground_truth = PoseFromEulerDeg(0, 0, 685, 0);
  t.best_pose = PoseFromEulerDeg(0, 0, 685, 178);
  EXPECT_NEAR(*RotationError(t), 178, 1e-6);
  t.symmetries_deg = {180};
  EXPECT_NEAR(*RotationError(t), 2, 1e-6);
}

TEST_F(FiguresTest, PoseErrorEcdfHasTwoLogPanels) {
  Section s;
  AddPoseErrorEcdf(context_, s);
  const Figure* f = FindFigure(s, "pose_error_ecdf");
  ASSERT_NE(f, nullptr);
  EXPECT_TRUE(f->multiplot);
  EXPECT_EQ(Count(f->script, "set multiplot layout 1,2"), 1u);
  EXPECT_EQ(Count(f->script, "set xlabel 'translation error te (mm, log scale)'"), 1u);
  EXPECT_EQ(Count(f->script, "set xlabel 'rotation error re (deg, log scale)'"), 1u);
  EXPECT_NE(f->script.find("set logscale x"), std::string::npos);
  // 2 metrics x 3 curves (all trials, fluorescent, led).
  ASSERT_EQ(Blocks(f->data).size(), 6u);
  // The synthetic te = 2 + 3 t (t = 0, 1, 2) in each of the 36 trials: a third each at 2, 5, 8.
  const std::string all_te = Blocks(f->data)[0];
  EXPECT_NE(all_te.find("\n2 0.0277"), std::string::npos) << all_te;  // 1 of 36 at the first step
  EXPECT_NE(all_te.find("\n8 1\n"), std::string::npos) << all_te;
  // The tolerance: 10 mm and 5 deg in the synthetic spec; te <= 10 for every trial.
  EXPECT_NE(f->caption.find("all trials: 1.000 within 10 mm"), std::string::npos) << f->caption;
}

TEST_F(FiguresTest, ReportWritesTheNewFiguresAndCsvOnlyTables) {
  WriteReport(dir_, dir_ + "/out");
  const fs::path out = fs::path(dir_) / "out";
  for (const char* figure : {"runtime_ecdf", "pose_error_ecdf", "paper_scatter",
                             "dist_No_11_led_xy", "dist_No_11_fluorescent_xy"}) {
    EXPECT_TRUE(fs::exists(out / "figures" / (std::string(figure) + ".dat"))) << figure;
    EXPECT_TRUE(fs::exists(out / "figures" / (std::string(figure) + ".gp"))) << figure;
  }
  for (const char* table : {"runtime_ecdf", "runtime_ecdf_problems", "runtime_ecdf_summary",
                            "pose_error_ecdf"})
    EXPECT_TRUE(fs::exists(out / "tables" / (std::string(table) + ".csv"))) << table;
  const std::string html = testing::ReadFileText(out / "index.html");
  // CSV-only tables are a line with the link, not a table on the page.
  EXPECT_EQ(html.find("<table id=\"runtime_ecdf\">"), std::string::npos);
  EXPECT_NE(html.find("<a href=\"tables/runtime_ecdf.csv\">"), std::string::npos);
  EXPECT_NE(html.find("<table id=\"runtime_ecdf_summary\">"), std::string::npos);
  // The scatter follows the findings box.
  const size_t findings = html.find("<section id=\"findings\">");
  const size_t scatter = html.find("fig-paper_scatter");
  const size_t fitness = html.find("<section id=\"fitness\">");
  EXPECT_LT(findings, scatter);
  EXPECT_LT(scatter, fitness);
}

}  // namespace
}  // namespace photomodel
