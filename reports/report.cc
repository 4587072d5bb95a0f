#include "reports/report.h"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "engine/error.h"
#include "reports/bop_export.h"
#include "reports/claims.h"
#include "reports/convergence.h"
#include "reports/distribution_figures.h"
#include "reports/findings.h"
#include "reports/fitness_tables.h"
#include "reports/gnuplot.h"
#include "reports/html_writer.h"
#include "reports/lab_twin_targets.h"
#include "reports/markdown_writer.h"
#include "reports/pose_accuracy.h"
#include "reports/recognition.h"
#include "reports/report_context.h"
#include "reports/settings_section.h"
#include "reports/simulated_lab.h"
#include "reports/timing.h"
#include "reports/trial_groups.h"

namespace photomodel {
namespace fs = std::filesystem;
namespace {

void WriteText(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.flush();
  if (!out) throw InputError(path.string(), "cannot write file (directory missing or read-only)");
}

Section OverviewSection(const RunData& run, const ReportContext& c, bool gnuplot) {
  Section s("overview", "Run");
  BulletList facts;
  facts.items.push_back("Run directory: `" + run.dir + "`");
  facts.items.push_back("State: " + run.status.state + " (" + std::to_string(run.status.done) +
                        " of " + std::to_string(run.status.total) + " trials done" +
                        (run.status.updated.empty() ? "" : ", updated " + run.status.updated) +
                        ")");
  facts.items.push_back("Trial records read: " + std::to_string(run.trials.size()) +
                        "; settings: " + std::to_string(Settings(run.trials).size()) +
                        "; light sources: " + std::to_string(LightSources(run.trials).size()) +
                        "; cloths: " + std::to_string(Cloths(run.trials).size()) +
                        "; lux levels: " + std::to_string(LuxLevels(run.trials).size()));
  facts.items.push_back("Distribution files: " + std::to_string(run.distributions.size()));
  for (const std::string& line : SimulatedLabFacts(run.spec)) facts.items.push_back(line);
  facts.items.push_back("Recognition threshold: " + FormatNumber(c.recognition_threshold));
  facts.items.push_back(std::string("Paper's reference values: ") +
                        (c.paper ? "`reports/data/paper_tables.json`" : "not found"));
  facts.items.push_back(gnuplot ? "Figures: drawn with gnuplot (PNG and SVG)"
                                : "Figures: **skipped because gnuplot is not installed** "
                                  "(apt-get install gnuplot-nox); their data and scripts are "
                                  "written to figures/");
  s.Add(facts);
  if (!run.warnings.empty()) {
    s.Add(Paragraph{"**Warnings**"});
    s.Add(BulletList{run.warnings});
  }
  return s;
}

// The BOP export into `dir` when the run directory holds what it needs; a sentence saying what
// was written, or why not (the report is written either way).
std::string WriteBopExport(const RunData& run, const fs::path& dir) {
  if (!run.rig || run.models.empty())
    return "BOP export: not written, the run directory has no rig.json or no models/.";
  try {
    const BopExportSummary s = ExportBop(run, dir.string(), BopDatasetNameOf(run));
    return "BOP export: dataset `bop/" + s.dataset + "/` with " + std::to_string(s.images) +
           " images (" + std::to_string(s.images_with_truth) + " with a ground truth) and " +
           std::to_string(s.result_files.size()) + " results files in `bop/results/` " +
           "(`bop/result_files.csv` says which setting and trial each holds).";
  } catch (const InputError& e) {
    return std::string("BOP export: not written: ") + e.what();
  }
}

}  // namespace

ReportDocument BuildReport(const RunData& run, const PaperTables* paper, bool gnuplot) {
  ReportContext c = MakeReportContext(run, paper);
  c.gnuplot = gnuplot;
  ReportDocument d;
  // The experiment's name, and the run directory when its name says something else (a shard, a
  // CI copy); a run without a readable name keeps the directory.
  std::string folder = fs::path(run.dir).lexically_normal().filename().string();
  if (folder.empty()) folder = run.dir;
  const std::string experiment = run.spec.is_object() && run.spec.contains("name") && run.spec["name"].is_string()
                                     ? run.spec["name"].get<std::string>()
                                     : "";
  d.title = "photomodel report: " + (experiment.empty() ? folder
                                     : experiment == folder ? experiment
                                                            : experiment + " (" + folder + ")");
  d.summary.push_back(std::to_string(run.trials.size()) + " trials, state " + run.status.state);
  if (!gnuplot) d.summary.push_back("Figures skipped: gnuplot is not installed");
  for (const auto& w : run.warnings) d.summary.push_back("Warning: " + w);
  d.sections.push_back(BuildFindingsSection(c));
  d.sections.push_back(OverviewSection(run, c, gnuplot));
  d.sections.push_back(BuildFitnessSection(c));
  d.sections.push_back(BuildClaimsSection(c));
  d.sections.push_back(BuildLabTwinSection(c));
  d.sections.push_back(BuildDistributionSection(c));
  d.sections.push_back(BuildPoseAccuracySection(c));
  d.sections.push_back(BuildRecognitionSection(c));
  d.sections.push_back(BuildConvergenceSection(c));
  d.sections.push_back(BuildTimingSection(c));
  d.sections.push_back(BuildSettingsSection(c));
  Section files;
  files.id = "files";
  files.title = "Files";
  files.Add(BulletList{{"`tables/*.csv`: every table above, numbers at full precision",
                        "`figures/<id>.{png,svg}`, with `<id>.dat` (data) and `<id>.gp` (gnuplot "
                        "script; rerun `gnuplot <id>.gp` in figures/ after restyling)",
                        "`bop/`: the run as a BOP dataset (`bop/<dataset>/`: cameras, ground "
                        "truths, object models) with results files for the BOP toolkit "
                        "(`bop/results/`), as `photomodel export-bop` writes it"}});
  d.sections.push_back(files);
  return d;
}

void WriteReport(const std::string& run_dir, const std::string& out_dir_arg,
                 const std::vector<std::string>& sections) {
  const RunData run = ReadRun(run_dir);
  std::optional<PaperTables> paper;
  const std::string paper_path = PaperTablesPath();
  if (fs::exists(paper_path)) paper = ReadPaperTables(paper_path);
  const bool gnuplot = GnuplotAvailable();
  ReportDocument d = BuildReport(run, paper ? &*paper : nullptr, gnuplot);
  if (!paper)
    d.summary.push_back("Paper's values not found at " + paper_path +
                        " (set PHOTOMODEL_DATA_DIR to the source tree)");
  if (!sections.empty()) {
    std::string known;
    for (const auto& s : d.sections) known += (known.empty() ? "" : ", ") + s.id;
    for (const auto& id : sections)
      if (std::none_of(d.sections.begin(), d.sections.end(),
                       [&](const Section& s) { return s.id == id; }))
        throw InputError("--sections", "unknown section \"" + id + "\", expected some of " + known);
    std::erase_if(d.sections, [&](const Section& s) {
      return std::find(sections.begin(), sections.end(), s.id) == sections.end();
    });
  }

  const fs::path out = out_dir_arg.empty() ? fs::path(run_dir) / "report" : fs::path(out_dir_arg);
  std::error_code ec;
  fs::create_directories(out / "tables", ec);
  fs::create_directories(out / "figures", ec);
  if (ec || !fs::is_directory(out / "tables"))
    throw InputError(out.string(), "cannot create the report directory: " + ec.message());
  for (auto& section : d.sections)
    for (auto& block : section.blocks) {
      if (auto* table = std::get_if<Table>(&block))
        WriteText(out / "tables" / (table->id + ".csv"), table->ToCsv());
      if (auto* figure = std::get_if<Figure>(&block))
        WriteFigure((out / "figures").string(), *figure, gnuplot);
    }
  for (auto& section : d.sections)
    if (section.id == "files") section.Add(Paragraph{WriteBopExport(run, out / "bop")});
  WriteText(out / "report.md", RenderMarkdown(d));
  WriteText(out / "index.html", RenderHtml(d));
}

}  // namespace photomodel
