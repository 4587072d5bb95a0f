// photomodel simulate: render a dataset with the physically based stereo simulator.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>

#include "apps/photomodel/cli_args.h"
#include "apps/photomodel/commands.h"
#include "datasets/contact_sheet.h"
#include "datasets/dataset_writer.h"
#include "datasets/image_io.h"
#include "datasets/simulated_frame_source.h"
#include "engine/build_info.h"
#include "engine/batch/output_directory.h"
#include "engine/error.h"

namespace photomodel::cli {

int RunSimulate(int argc, char** argv) {
  Args args("simulate",
            "Render a dataset (datasets/README.md) with the spectral stereo simulator: every frame "
            "of SPEC.json's\n"
            "cloths x light_sources x lux x repeats, and model images under its model_conditions.\n"
            "The same SPEC (and seed) gives the same bytes. usage: photomodel simulate SPEC.json "
            "--out DIR",
            {{"out", "DIR", "output dataset directory (created)"},
             {"seed", "N", "override the spec's seed"},
             {"contact-sheet", "PNG",
              "instead of a dataset: write a contact sheet of every cloth under every "
              "(light source, lux) of the spec (left images, repeat 0)"},
             {"quiet", "", "no progress lines"},
             {"overwrite", "", "write into a non-empty --out (never a run directory)"}},
            argc, argv, 2);
  if (args.HelpRequested()) {
    std::cout << args.HelpText();
    return 0;
  }
  if (args.Positional().size() != 1 || (!args.Has("out") && !args.Has("contact-sheet")))
    throw InputError("simulate", "expected SPEC.json and --out DIR (or --contact-sheet PNG)");
  const std::string spec_path = args.Positional()[0];
  const Json json = ReadJsonFile(spec_path, InputKind::kSpec);
  const std::string base_dir = std::filesystem::path(spec_path).parent_path().string();
  SimulationSettings settings = SimulationSettingsFromJson(JsonReader(json, spec_path), base_dir);
  if (args.Has("seed")) {
    const long seed = args.GetInt("seed", 0);
    if (seed < 0) throw InputError("--seed", "expected a non-negative integer");
    settings.seed = static_cast<uint64_t>(seed);
  }
  const auto start = std::chrono::steady_clock::now();
  SimulatedFrameSource source(settings);
  if (args.Has("contact-sheet")) {
    std::vector<std::string> cloths;
    for (const auto& key : source.Keys())
      if (std::find(cloths.begin(), cloths.end(), key.cloth_id) == cloths.end())
        cloths.push_back(key.cloth_id);
    std::vector<Condition> conditions;
    for (const auto& light : settings.light_sources)
      for (double lux : settings.lux) conditions.push_back(Condition{light, lux});
    WriteImage(args.Get("contact-sheet"), MakeContactSheet(source, cloths, conditions));
    std::cout << "wrote " << args.Get("contact-sheet") << ": " << cloths.size() << " cloths x "
              << conditions.size() << " conditions\n";
    return 0;
  }
  DatasetWriteOptions options;
  options.description = "simulated by photomodel simulate from " +
                        std::filesystem::path(spec_path).filename().string();
  options.generator = Json{{"program", "photomodel simulate"},
                           {"version", build_info::kVersion},
                           {"simulation", SimulationSettingsToJson(settings)}};
  options.model_conditions = settings.ResolvedModelConditions();
  options.progress = !args.Has("quiet");
  const std::vector<FrameKey> keys = source.Keys();
  RequireOwnOutput(args.Get("out"), OutputKind::kDataset, false, args.Has("overwrite"), "simulate");
  const DatasetManifest m = WriteDataset(source, keys, args.Get("out"), options);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "wrote " << args.Get("out") << ": " << m.cloths.size() << " cloths, "
            << m.frames.size() << " stereo frames, " << m.model_images.size()
            << " model image pairs in " << seconds << " s\n";
  return 0;
}

}  // namespace photomodel::cli
