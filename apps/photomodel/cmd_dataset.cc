// photomodel dataset check|info DIR: validate a dataset and list every problem; summarise it.
#include <iostream>
#include <map>
#include <set>

#include "apps/photomodel/cli_args.h"
#include "apps/photomodel/commands.h"
#include "datasets/dataset_manifest.h"
#include "engine/error.h"

namespace photomodel::cli {

int RunDataset(int argc, char** argv) {
  Args args(
      "dataset",
      "Dataset tools (format: datasets/README.md).\n"
      "  photomodel dataset check DIR   validate manifest, calibrations and every image; list "
      "every problem\n"
      "  photomodel dataset info DIR    summarise cloths, conditions, frames and model images",
      {{"headers-only", "", "check: read image headers only (faster), not full decodes"}}, argc,
      argv, 2);
  if (args.HelpRequested()) {
    std::cout << args.HelpText();
    return 0;
  }
  const auto& pos = args.Positional();
  if (pos.size() != 2 || (pos[0] != "check" && pos[0] != "info"))
    throw InputError("dataset",
                     "expected \"check DIR\" or \"info DIR\" (see photomodel dataset --help)");
  const std::string dir = pos[1];
  DatasetManifest m;
  const std::vector<std::string> problems =
      CheckDataset(dir, pos[0] == "check" && !args.Has("headers-only"), &m);
  if (pos[0] == "check") {
    if (problems.empty()) {
      std::cout << dir << ": OK (" << m.cloths.size() << " cloths, " << m.frames.size()
                << " frames, " << m.model_images.size() << " model image pairs, format version "
                << m.version << ")\n";
      return 0;
    }
    std::cout << dir << ": " << problems.size() << " problem(s)\n";
    for (const auto& p : problems) std::cout << "  " << p << "\n";
    return 2;
  }
  std::cout << "dataset " << dir << " (format " << kDatasetFormatName << " version " << m.version
            << ")\n";
  if (!m.description.empty()) std::cout << "  description: " << m.description << "\n";
  std::cout << "  cloths (" << m.cloths.size() << "):";
  for (const auto& c : m.cloths) std::cout << " " << c;
  std::cout << "\n";
  std::map<std::string, std::set<double>> lux_by_light;
  std::set<int> repeats;
  int with_truth = 0;
  for (const auto& f : m.frames) {
    lux_by_light[f.key.condition.light_source].insert(f.key.condition.lux);
    repeats.insert(f.key.repeat);
    with_truth += f.ground_truth ? 1 : 0;
  }
  for (const auto& [light, luxes] : lux_by_light) {
    std::cout << "  " << light << ":";
    for (double l : luxes) std::cout << " " << LuxLabel(l);
    std::cout << " lx\n";
  }
  std::cout << "  frames: " << m.frames.size() << " (" << repeats.size() << " repeat(s), "
            << with_truth << " with ground truth)\n";
  std::cout << "  model image pairs: " << m.model_images.size() << "\n";
  std::cout << "  background frames: " << m.background_frames.size() << "\n";
  if (m.generator.is_object() && m.generator.contains("program"))
    std::cout << "  generator: " << m.generator["program"].get<std::string>() << "\n";
  if (!problems.empty()) {
    std::cout << "  problems: " << problems.size() << " (run photomodel dataset check " << dir
              << ")\n";
    return 2;
  }
  return 0;
}

}  // namespace photomodel::cli
