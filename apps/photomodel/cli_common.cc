#include "apps/photomodel/cli_common.h"

#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

#include "apps/photomodel/cli_numbers.h"
#include "datasets/image_io.h"
#include "engine/error.h"
#include "engine/optim/genetic_algorithm.h"
#include "engine/optim/optimizer_factory.h"

namespace photomodel::cli {

Pose ParsePose(const std::string& text, const std::string& where) {
  std::vector<double> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    const std::optional<double> v = ParseDecimalNumber(item);  // non-finite: ValidatePose says so
    if (!v)
      throw InputError(where, "pose \"" + text + "\": \"" + item + "\" is not a decimal number");
    values.push_back(*v);
  }
  if (values.size() != 6)
    throw InputError(where, "pose \"" + text + "\": expected 6 comma-separated numbers x,y,z,e1,e2,e3");
  Pose p{values[0], values[1], values[2], values[3], values[4], values[5]};
  ValidatePose(p, where + " \"" + text + "\"");
  return p;
}

FitnessOptions LoadFitnessOptions(const std::optional<std::string>& path) {
  if (!path) return FitnessOptions{};
  const Json json = ReadJsonFile(*path, InputKind::kSpec);
  return FitnessOptionsFromJson(JsonReader(json, *path));
}

std::unique_ptr<Optimizer> LoadOptimizer(const std::optional<std::string>& path) {
  if (!path) return std::make_unique<GeneticAlgorithm>();
  const Json json = ReadJsonFile(*path, InputKind::kSpec);
  return MakeOptimizer(JsonReader(json, *path));
}

SearchSpace LoadSearchSpace(const std::optional<std::string>& path) {
  if (!path) return SearchSpace::PaperDefault();
  const Json json = ReadJsonFile(*path, InputKind::kSpec);
  return SearchSpaceFromJson(JsonReader(json, *path));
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

const std::string& Required(const std::optional<std::string>& value, const std::string& option) {
  if (!value) throw InputError("missing required option " + option);
  return *value;
}

StereoInputs LoadStereoInputs(const StereoPaths& paths, bool need_model) {
  StereoInputs in;
  if (need_model || paths.model) in.model = LoadModel(Required(paths.model, "--model"));
  in.rig = LoadRig(Required(paths.rig, "--rig"));
  in.left_rgb = ReadImageRgb8(Required(paths.left, "--left"));
  in.right_rgb = ReadImageRgb8(Required(paths.right, "--right"));
  return in;
}

}  // namespace photomodel::cli
