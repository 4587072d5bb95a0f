#include "apps/photomodel/cli_common.h"

#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

#include "engine/error.h"
#include "engine/optim/genetic_algorithm.h"
#include "engine/optim/optimizer_factory.h"

namespace photomodel::cli {

Pose ParsePose(const std::string& text, const std::string& where) {
  std::vector<double> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (end == item.c_str() || *end != '\0')
      throw InputError(where, "pose \"" + text + "\": \"" + item + "\" is not a number");
    values.push_back(v);
  }
  if (values.size() != 6)
    throw InputError(where, "pose \"" + text + "\": expected 6 comma-separated numbers x,y,z,e1,e2,e3");
  Pose p{values[0], values[1], values[2], values[3], values[4], values[5]};
  ValidatePose(p, where + " \"" + text + "\"");
  return p;
}

FitnessOptions LoadFitnessOptions(const Args& args) {
  if (!args.Has("fitness-options")) return FitnessOptions{};
  const std::string path = args.Get("fitness-options");
  const Json json = ReadJsonFile(path, InputKind::kSpec);
  return FitnessOptionsFromJson(JsonReader(json, path));
}

std::unique_ptr<Optimizer> LoadOptimizer(const Args& args) {
  if (!args.Has("optimizer")) return std::make_unique<GeneticAlgorithm>();
  const std::string path = args.Get("optimizer");
  const Json json = ReadJsonFile(path, InputKind::kSpec);
  return MakeOptimizer(JsonReader(json, path));
}

SearchSpace LoadSearchSpace(const Args& args) {
  if (!args.Has("search")) return SearchSpace::PaperDefault();
  const std::string path = args.Get("search");
  const Json json = ReadJsonFile(path, InputKind::kSpec);
  return SearchSpaceFromJson(JsonReader(json, path));
}

void WriteText(const std::string& path, const std::string& text) {
  if (path == "-") {
    std::cout << text;
    return;
  }
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw InputError(path, "cannot write file");
  out << text;
  if (!out.flush()) throw InputError(path, "write failed (disk full?)");
}

OptionSpec FitnessOptionsSpec() {
  return {"fitness-options", "FILE", "fitness options JSON (docs/fitness.md); default: the paper's"};
}
OptionSpec OptimizerSpec() {
  return {"optimizer", "FILE", "optimizer settings JSON, e.g. {\"kind\": \"ga\", \"population\": 60}"};
}
OptionSpec SearchSpec() {
  return {"search", "FILE", "search ranges JSON {\"x_mm\": [lo, hi], ...}; default docs/ga.md"};
}

}  // namespace photomodel::cli

#include "datasets/image_io.h"

namespace photomodel::cli {

StereoInputs LoadStereoInputs(const Args& args) {
  StereoInputs in;
  in.model = LoadModel(args.Get("model"));
  in.rig = LoadRig(args.Get("rig"));
  in.left_rgb = ReadImageRgb8(args.Get("left"));
  in.right_rgb = ReadImageRgb8(args.Get("right"));
  return in;
}

std::vector<OptionSpec> StereoInputSpecs() {
  return {{"model", "FILE", "photo-model JSON (from `photomodel model`)"},
          {"rig", "FILE", "stereo rig JSON (docs/formats.md)"},
          {"left", "IMAGE", "left camera image"},
          {"right", "IMAGE", "right camera image"}};
}

}  // namespace photomodel::cli
