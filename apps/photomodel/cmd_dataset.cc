// photomodel dataset check|info DIR: validate a dataset and list every problem; summarise it.
#include <iostream>
#include <map>
#include <memory>
#include <set>

#include "apps/photomodel/commands.h"
#include "datasets/dataset_manifest.h"
#include "engine/error.h"

namespace photomodel::cli {

namespace {

struct DatasetArgs {
  std::string action, dir;
  bool headers_only = false;
};

int Dataset(const DatasetArgs& a) {
  const std::string& dir = a.dir;
  const bool check = a.action == "check";
  DatasetManifest m;
  const std::vector<std::string> problems =
      CheckDataset(dir, check && !a.headers_only, &m);
  if (check) {
    if (problems.empty()) {
      std::cout << dir << ": OK (" << m.cloths.size() << " cloths, " << m.frames.size()
                << " frames, " << m.model_images.size() << " model image pairs, format version "
                << m.version << ")\n";
      return kExitOk;
    }
    std::cout << dir << ": " << problems.size() << " problem(s)\n";
    for (const auto& p : problems) std::cout << "  " << p << "\n";
    return kExitBadInput;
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
    return kExitBadInput;
  }
  return kExitOk;
}

}  // namespace

Command AddDatasetCommand(CLI::App& parent) {
  CLI::App* cmd = parent.add_subcommand("dataset", "check or summarise a dataset directory");
  cmd->footer(
      "Dataset tools (format: datasets/README.md). check: validate the manifest, calibrations and "
      "every image and list every problem (exit 2 if there is one); info: summarise cloths, "
      "conditions, frames and model images.");
  auto a = std::make_shared<DatasetArgs>();
  cmd->add_option("ACTION", a->action, "check or info")
      ->required()
      ->check(CLI::IsMember({"check", "info"}));
  cmd->add_option("DIR", a->dir, "dataset directory")->required();
  cmd->add_flag("--headers-only", a->headers_only,
                "check: read image headers only (faster), not full decodes");
  return {cmd, [a] { return Dataset(*a); }};
}

}  // namespace photomodel::cli
