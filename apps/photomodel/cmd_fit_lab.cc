// photomodel fit-lab: fit at most 6 unknown physical parameters of the simulated lab to a
// measured fitness table (the paper's Tables 1-2 by default), validate on held-out cells, write
// the fitted lab as a simulation preset. The work is in labfit/ (docs/lab_fit.md).
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>

#include "apps/photomodel/cli_app.h"
#include "apps/photomodel/cli_numbers.h"
#include "apps/photomodel/cli_options.h"
#include "apps/photomodel/cli_common.h"
#include "apps/photomodel/commands.h"
#include "datasets/data_path.h"
#include "engine/batch/results_store.h"
#include "engine/error.h"
#include "labfit/lab_fit.h"
#include "labfit/lab_fit_report.h"
#include "labfit/lab_preset.h"
#include "reports/paper_tables.h"

namespace photomodel::cli {
namespace {

struct FitLabArgs {
  std::string out;                    // the preset to write
  std::optional<std::string> cells;   // per-cell CSV
  std::string parameters;             // parameter-set file
  std::optional<std::string> table;   // CSV; default the paper's tables
  std::optional<std::string> base;    // simulate settings JSON
  std::optional<std::string> description;
  std::optional<std::string> fit_lights, fit_lux, fit_cloths, model_reference;
  std::optional<std::string> fitness_options;
  std::optional<long long> repeats, generations, population, jobs, seed;
  std::optional<double> sigma0;
  std::string objective = "truth";
  std::string distance = "plain";
  bool check = false, quiet = false, evaluate = false;
  std::string command;  // the command line, for provenance
};

std::vector<std::string> CommaList(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) items.push_back(item);
  return items;
}

// The same strict decimal reading as every other number on the command line (cli_numbers.h).
double ParseListNumber(const std::string& text, const std::string& option) {
  const std::optional<double> v = ParseDecimalNumber(text);
  if (!v || !(*v > 0) || !std::isfinite(*v))
    throw InputError(option, "expected a comma-separated list of numbers > 0, got \"" + text + "\"");
  return *v;
}

LabFitInput MakeInput(const FitLabArgs& a) {
  LabFitInput in;
  in.parameters = ReadFitParameterSet(a.parameters);
  if (a.base) {
    in.base = ReadJsonFile(*a.base, InputKind::kSpec);
    JsonReader(in.base, *a.base).RequireObject();
    // A preset file (a fitted one, say) stands for its "simulate" object.
    if (in.base.contains("simulate") && in.base.contains("provenance")) {
      JsonReader(in.base, *a.base).Child("simulate");
      in.base = Json(in.base["simulate"]);
    }
    in.base_source = *a.base;
  }
  in.evaluation.base_dir =
      a.base ? std::filesystem::path(*a.base).parent_path().string() : std::string();
  in.table = a.table ? ReadFitnessTableCsv(*a.table) : ReadPaperFitnessTable(PaperTablesPath());
  if (a.fit_lights) in.split.fit_lights = CommaList(*a.fit_lights);
  if (a.fit_lux) {
    in.split.fit_lux.clear();
    for (const auto& x : CommaList(*a.fit_lux)) in.split.fit_lux.push_back(ParseListNumber(x, "--fit-lux"));
  }
  if (a.fit_cloths) in.split.fit_cloths = CommaList(*a.fit_cloths);
  if (a.model_reference) {
    const auto parts = CommaList(*a.model_reference);
    if (parts.size() != 2)
      throw InputError("--model-reference", "expected LIGHT,LUX (e.g. fluorescent,700), got \"" +
                                                *a.model_reference + "\"");
    in.evaluation.model_reference = {parts[0], ParseListNumber(parts[1], "--model-reference")};
  }
  if (a.fitness_options) in.evaluation.fitness = LoadFitnessOptions(a.fitness_options);
  in.evaluation.repeats = static_cast<int>(a.repeats.value_or(1));
  in.evaluation.objective = a.objective == "ga" ? LabObjective::kGaBest : LabObjective::kTruth;
  in.distance = ParseDistanceKind(a.distance).value();  // CLI::IsMember checked the name
  in.evaluation.jobs = static_cast<int>(a.jobs.value_or(0));
  in.search.population = static_cast<int>(a.population.value_or(0));
  in.search.generations = static_cast<int>(a.generations.value_or(12));
  in.search.sigma0 = a.sigma0.value_or(0.3);
  in.search.seed = static_cast<uint64_t>(a.seed.value_or(2019));
  in.progress = a.quiet ? nullptr : stderr;
  in.progress_terminal = isatty(STDERR_FILENO) == 1;
  return in;
}

int FitLab(const FitLabArgs& a) {
  if (!a.check && !a.evaluate && a.out.empty())
    throw InputError("missing required option --out (unless --check or --evaluate)");
  const LabFitInput input = MakeInput(a);
  if (a.evaluate) {
    std::cout << LabScoreSummary(input, ScoreLab(input));
    return 0;
  }
  const LabFitPlan plan = PlanLabFit(input);
  if (a.check) {
    std::printf("%s: valid; %s\n", a.parameters.c_str(), DescribePlan(input, plan).c_str());
    return 0;
  }
  if (!a.quiet) std::fprintf(stderr, "fit-lab: %s\n", DescribePlan(input, plan).c_str());
  const LabFitResult result = FitLab(input);
  const std::string description = a.description.value_or(
      "A simulated lab fitted by photomodel fit-lab to " + DataRelativePath(input.table.source) + " (" +
      (input.parameters.description.empty() ? DataRelativePath(input.parameters.path)
                                             : input.parameters.description) +
      ")");
  WriteJsonFile(a.out, LabPresetJson(input, result, description, {a.command, IsoTimeUtc()}));
  if (a.cells) WriteText(*a.cells, LabFitCellsCsv(result));
  std::cout << LabFitSummary(input, result) << "\npreset written to " << a.out << "\n";
  return 0;
}

}  // namespace

Command AddFitLabCommand(CLI::App& parent) {
  CLI::App* cmd = parent.add_subcommand(
      "fit-lab", "fit the simulated lab to a measured fitness table -> preset");
  cmd->footer(
      "Fits at most 6 unknown physical parameters of the simulated lab (a parameter-set file: JSON "
      "pointers into the \"simulate\" settings with bounds and sources) to a measured fitness "
      "table, by CMA-ES (pagmo, seeded) on the RMS distance (plain, or with --distance "
      "cloth-centred each cloth's mean residual removed) between the simulator's fitness (at the "
      "true pose, or with --objective ga the best of one GA run per frame) and the table on the "
      "fit cells; predicts the held-out cells; writes the "
      "fitted lab as a simulation preset {description, provenance, simulate}. Progress with an ETA "
      "on stderr, the summary on stdout. docs/lab_fit.md.");
  auto a = std::make_shared<FitLabArgs>();
  a->parameters = DataDir() + "/datasets/fit_parameters/paper_lab.json";
  cmd->add_option("--out", a->out, "the fitted lab preset to write (required unless --check)")
      ->type_name("PRESET.json");
  cmd->add_option("--parameters", a->parameters,
                  "parameter set (default datasets/fit_parameters/paper_lab.json)")
      ->type_name("FILE")
      ->check(InputGate(InputKind::kSpec));
  AddInputFile(*cmd, "--table", a->table, InputKind::kText,
               "measured table, columns cloth,light_source,lux,fitness (default: the paper's "
               "Tables 1-2, reports/data/paper_tables.json)");
  AddInputFile(*cmd, "--base", a->base, InputKind::kSpec,
               "simulate settings the parameters are written over (default {}: the plain lab)");
  cmd->add_option("--fit-lights", a->fit_lights, "light sources of the fit cells (default: all)")
      ->type_name("A,B");
  cmd->add_option("--fit-lux", a->fit_lux,
                  "lux levels of the fit cells (default 100,700,1300; the rest held out)")
      ->type_name("L1,L2,..");
  cmd->add_option("--fit-cloths", a->fit_cloths, "cloths of the fit cells (default: all)")
      ->type_name("C1,C2,..");
  cmd->add_option("--model-reference", a->model_reference,
                  "condition the photo-models are made under (default fluorescent,700)")
      ->type_name("LIGHT,LUX");
  AddFitnessOptionsFile(*cmd, a->fitness_options);
  AddInteger(*cmd, "--repeats", a->repeats, 1, 100, "frames per cell, F averaged (default 1)");
  cmd->add_option("--objective", a->objective,
                  "what a cell's simulated F is: truth = F at the true pose (default, one "
                  "evaluation per frame), ga = the best F of one run of the paper study's GA "
                  "(what the paper's tables hold; ~1000x the evaluations, docs/lab_fit.md)")
      ->check(CLI::IsMember({"truth", "ga"}))
      ->type_name("truth|ga");
  cmd->add_option("--distance", a->distance,
                  "what is minimised: plain = RMS of (simulated - measured) over the fit cells "
                  "(default); cloth-centred = the same after removing each cloth's mean residual "
                  "(estimated on the fit cells, applied unchanged to the held-out ones; the overall "
                  "mean residual kept): a cloth's level is its reflectance, not a lab parameter "
                  "(docs/lab_fit.md)")
      ->check(CLI::IsMember({"plain", "cloth-centred"}))
      ->type_name("plain|cloth-centred");
  AddInteger(*cmd, "--generations", a->generations, 0, 100000,
             "CMA-ES generations after the initial population (default 12)");
  AddInteger(*cmd, "--population", a->population, 5, 100000,
             "CMA-ES population (default 4 + 3 ln n, at least 5: pagmo's CMA-ES needs 5)");
  AddNumber(*cmd, "--sigma0", a->sigma0, 0, 1, true,
            "CMA-ES initial step in unit-cube coordinates (default 0.3)");
  AddSeed(*cmd, a->seed, "CMA-ES seed (default 2019)");
  AddJobs(*cmd, a->jobs, "worker threads (default: hardware concurrency)");
  cmd->add_option("--cells", a->cells,
                  "also write cloth,light_source,lux,part,measured,start,fitted per cell")
      ->type_name("FILE.csv");
  cmd->add_option("--description", a->description, "the preset's description")->type_name("TEXT");
  cmd->add_flag("--check", a->check, "validate the inputs, print the plan, fit nothing");
  cmd->add_flag("--evaluate", a->evaluate,
                "fit nothing: score the --base lab (a simulate object or a preset file) on the "
                "table: distances on the fit part, the rest and all cells, and the claims");
  AddQuiet(*cmd, a->quiet, "no progress output");
  return {cmd, [a] {
            a->command = CommandLineText();
            return FitLab(*a);
          }};
}

}  // namespace photomodel::cli
