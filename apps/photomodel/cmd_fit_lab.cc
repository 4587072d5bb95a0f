// photomodel fit-lab: fit at most 6 unknown physical parameters of the simulated lab to a
// measured fitness table (the paper's Tables 1-2 by default), validate on held-out cells, write
// the fitted lab as a simulation preset. The work is in labfit/ (docs/lab_fit.md).
//
// Declared with the existing Args parser: the CLI11 port (/work/notes/cli-pattern.md) was not on
// main when this was written. The shape already follows that pattern (an args struct filled by the
// parser, a handler taking it), so the port replaces RunFitLab's first half only.
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>

#include "apps/photomodel/cli_args.h"
#include "apps/photomodel/cli_common.h"
#include "apps/photomodel/commands.h"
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
  long repeats = 1, generations = 12, population = 0, jobs = 0;
  double sigma0 = 0.3;
  uint64_t seed = 2019;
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

double ParseListNumber(const std::string& text, const std::string& option) {
  size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !(v > 0))
    throw InputError(option, "expected a comma-separated list of numbers > 0, got \"" + text + "\"");
  return v;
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
  if (a.fitness_options) {
    const Json json = ReadJsonFile(*a.fitness_options, InputKind::kSpec);
    in.evaluation.fitness = FitnessOptionsFromJson(JsonReader(json, *a.fitness_options));
  }
  in.evaluation.repeats = static_cast<int>(a.repeats);
  in.evaluation.jobs = static_cast<int>(a.jobs);
  in.search.population = static_cast<int>(a.population);
  in.search.generations = static_cast<int>(a.generations);
  in.search.sigma0 = a.sigma0;
  in.search.seed = a.seed;
  in.progress = a.quiet ? nullptr : stderr;
  in.progress_terminal = isatty(STDERR_FILENO) == 1;
  return in;
}

int FitLab(const FitLabArgs& a) {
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
      "A simulated lab fitted by photomodel fit-lab to " + input.table.source + " (" +
      (input.parameters.description.empty() ? input.parameters.path : input.parameters.description) + ")");
  WriteJsonFile(a.out, LabPresetJson(input, result, description, {a.command, IsoTimeUtc()}));
  if (a.cells) WriteText(*a.cells, LabFitCellsCsv(result));
  std::cout << LabFitSummary(input, result) << "\npreset written to " << a.out << "\n";
  return 0;
}

long IntegerOption(const Args& args, const std::string& name, long fallback, long lo, long hi) {
  const long v = args.GetInt(name, fallback);
  if (v < lo || v > hi)
    throw InputError("--" + name, "expected an integer " + std::to_string(lo) + " ... " + std::to_string(hi));
  return v;
}

}  // namespace

int RunFitLab(int argc, char** argv) {
  const std::string default_parameters = DataDir() + "/datasets/fit_parameters/paper_lab.json";
  Args args(
      "fit-lab",
      "Fit at most 6 unknown physical parameters of the simulated lab (a parameter-set file: JSON "
      "pointers into the \"simulate\" settings with bounds and sources) to a measured fitness table, "
      "by CMA-ES (pagmo, seeded) on the RMS distance between the simulator's fitness at the true "
      "pose (no GA) and the table on the fit cells; predict the held-out cells; write the fitted lab "
      "as a simulation preset {description, provenance, simulate}. Progress with an ETA on stderr, "
      "the summary (distances, Pearson r, claims C1-C4 on the held-out cells) on stdout. "
      "docs/lab_fit.md. Usage: photomodel fit-lab --out PRESET.json [options]",
      {{"out", "PRESET.json", "the fitted lab preset to write (required unless --check)"},
       {"parameters", "FILE", "parameter set (default datasets/fit_parameters/paper_lab.json)"},
       {"table", "FILE.csv", "measured table, columns cloth,light_source,lux,fitness (default: the "
                             "paper's Tables 1-2, reports/data/paper_tables.json)"},
       {"base", "FILE", "simulate settings the parameters are written over (default {}: the plain lab)"},
       {"fit-lights", "A,B", "light sources of the fit cells (default: all)"},
       {"fit-lux", "L1,L2,..", "lux levels of the fit cells (default 100,700,1300; the rest held out)"},
       {"fit-cloths", "C1,C2,..", "cloths of the fit cells (default: all)"},
       {"model-reference", "LIGHT,LUX", "condition the photo-models are made under (default fluorescent,700)"},
       FitnessOptionsSpec(),
       {"repeats", "N", "frames per cell, F averaged (default 1)"},
       {"generations", "N", "CMA-ES generations after the initial population (default 12)"},
       {"population", "N", "CMA-ES population (default 4 + 3 ln n, at least 5)"},
       {"sigma0", "S", "CMA-ES initial step in unit-cube coordinates (default 0.3)"},
       {"seed", "N", "CMA-ES seed (default 2019)"},
       {"jobs", "N", "worker threads (default: hardware concurrency)"},
       {"cells", "FILE.csv", "also write cloth,light_source,lux,part,measured,start,fitted per cell"},
       {"description", "TEXT", "the preset's description"},
       {"check", "", "validate the inputs, print the plan, fit nothing"},
       {"evaluate", "", "fit nothing: score the --base lab (a simulate object or a preset file) on "
                        "the table: distances on the fit part, the rest and all cells, and the claims"},
       {"quiet", "", "no progress output"}},
      argc, argv, 2);
  if (args.HelpRequested()) {
    std::cout << args.HelpText();
    return 0;
  }
  if (!args.Positional().empty())
    throw InputError("fit-lab", "unexpected argument \"" + args.Positional()[0] + "\" (see --help)");
  FitLabArgs a;
  a.check = args.Has("check");
  a.evaluate = args.Has("evaluate");
  a.quiet = args.Has("quiet");
  if (!a.check && !a.evaluate && !args.Has("out")) throw InputError("fit-lab", "--out PRESET.json is required");
  a.out = args.Get("out", "");
  a.parameters = args.Get("parameters", default_parameters);
  auto optional = [&](const std::string& name) {
    return args.Has(name) ? std::optional<std::string>(args.Get(name)) : std::nullopt;
  };
  a.table = optional("table");
  a.base = optional("base");
  a.description = optional("description");
  a.fit_lights = optional("fit-lights");
  a.fit_lux = optional("fit-lux");
  a.fit_cloths = optional("fit-cloths");
  a.model_reference = optional("model-reference");
  a.fitness_options = optional("fitness-options");
  a.cells = optional("cells");
  a.repeats = IntegerOption(args, "repeats", 1, 1, 100);
  a.generations = IntegerOption(args, "generations", 12, 0, 100000);
  a.population = IntegerOption(args, "population", 0, 0, 100000);
  if (args.Has("population") && a.population < 5)
    throw InputError("--population", "expected an integer 5 ... 100000 (pagmo's CMA-ES needs 5)");
  a.jobs = IntegerOption(args, "jobs", 0, 0, 4096);
  if (args.Has("jobs") && a.jobs < 1) throw InputError("--jobs", "expected an integer 1 ... 4096");
  a.sigma0 = args.GetDouble("sigma0", 0.3);
  if (!(a.sigma0 > 0 && a.sigma0 <= 1)) throw InputError("--sigma0", "expected 0 < value <= 1");
  a.seed = static_cast<uint64_t>(IntegerOption(args, "seed", 2019, 0, 2147483647));
  for (int i = 0; i < argc; ++i) a.command.append(i ? " " : "").append(argv[i]);
  return FitLab(a);
}

}  // namespace photomodel::cli
