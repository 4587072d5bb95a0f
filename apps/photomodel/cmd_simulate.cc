// photomodel simulate: render a dataset with the physically based stereo simulator.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>

#include "apps/photomodel/cli_options.h"
#include "apps/photomodel/commands.h"
#include "datasets/contact_sheet.h"
#include "datasets/dataset_writer.h"
#include "datasets/image_io.h"
#include "datasets/simulated_frame_source.h"
#include "engine/build_info.h"
#include "engine/batch/output_directory.h"
#include "engine/error.h"

namespace photomodel::cli {
namespace {

struct SimulateArgs {
  std::string spec;
  std::optional<std::string> out, contact_sheet;
  std::optional<long long> seed;
  bool quiet = false, overwrite = false;
};

int Simulate(const SimulateArgs& a) {
  const Json json = ReadJsonFile(a.spec, InputKind::kSpec);
  const std::string base_dir = std::filesystem::path(a.spec).parent_path().string();
  const JsonReader reader(json, a.spec);
  SimulationSettings settings = SimulationSettingsFromJson(reader, base_dir);
  if (a.seed) settings.seed = static_cast<uint64_t>(*a.seed);
  const auto start = std::chrono::steady_clock::now();
  const std::unique_ptr<SimulatedFrameSource> made = MakeSimulatedFrameSource(settings, reader);
  SimulatedFrameSource& source = *made;
  if (a.contact_sheet) {
    std::vector<std::string> cloths;
    for (const auto& key : source.Keys())
      if (std::find(cloths.begin(), cloths.end(), key.cloth_id) == cloths.end())
        cloths.push_back(key.cloth_id);
    std::vector<Condition> conditions;
    for (const auto& light : settings.light_sources)
      for (double lux : settings.lux) conditions.push_back(Condition{light, lux});
    WriteImage(*a.contact_sheet, MakeContactSheet(source, cloths, conditions));
    std::cout << "wrote " << *a.contact_sheet << ": " << cloths.size() << " cloths x "
              << conditions.size() << " conditions\n";
    return kExitOk;
  }
  const std::string& out = *a.out;
  DatasetWriteOptions options;
  options.description = "simulated by photomodel simulate from " +
                        std::filesystem::path(a.spec).filename().string();
  options.generator = Json{{"program", "photomodel simulate"},
                           {"version", build_info::kVersion},
                           {"simulation", SimulationSettingsToJson(settings)}};
  options.model_conditions = settings.ResolvedModelConditions();
  options.progress = !a.quiet;
  const std::vector<FrameKey> keys = source.Keys();
  RequireOwnOutput(out, OutputKind::kDataset, false, a.overwrite, "simulate");
  const DatasetManifest m = WriteDataset(source, keys, out, options);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "wrote " << out << ": " << m.cloths.size() << " cloths, " << m.frames.size()
            << " stereo frames, " << m.model_images.size() << " model image pairs in " << seconds
            << " s\n";
  return kExitOk;
}

}  // namespace

Command AddSimulateCommand(CLI::App& parent) {
  CLI::App* cmd =
      parent.add_subcommand("simulate", "render a dataset with the spectral stereo simulator");
  cmd->footer(
      "Renders a dataset (datasets/README.md) with the spectral stereo simulator: every frame of "
      "SPEC's cloths x light_sources x lux x repeats, and model images under its "
      "model_conditions. The same SPEC (and seed) gives the same bytes.");
  auto a = std::make_shared<SimulateArgs>();
  AddInputFile(*cmd, "SPEC", a->spec, InputKind::kSpec, "simulation spec JSON (datasets/README.md)")
      ->required();
  CLI::Option* out =
      cmd->add_option("--out", a->out, "output dataset directory (created)")->type_name("DIR");
  AddSeed(*cmd, a->seed, "override the spec's seed");
  CLI::Option* sheet =
      cmd->add_option("--contact-sheet", a->contact_sheet,
                      "instead of a dataset: write a contact sheet of every cloth under every "
                      "(light source, lux) of the spec (left images, repeat 0)")
          ->type_name("PNG")
          ->excludes(out);
  AddQuiet(*cmd, a->quiet, "no progress lines");
  AddOverwrite(*cmd, a->overwrite, "write into a non-empty --out (never a run directory)")
      ->excludes(sheet);
  // Exactly one of --out and --contact-sheet (--excludes above refuses both).
  cmd->callback([out, sheet] {
    if (!out->count() && !sheet->count())
      throw CLI::RequiredError("--out DIR (or --contact-sheet PNG)");
  });
  return {cmd, [a] { return Simulate(*a); }};
}

}  // namespace photomodel::cli
