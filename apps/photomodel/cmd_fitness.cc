// photomodel fitness: F, F_L, F_R at given poses.
#include <iostream>
#include <memory>
#include <vector>

#include "apps/photomodel/cli_common.h"
#include "apps/photomodel/commands.h"
#include "engine/error.h"
#include "engine/fitness.h"
#include "engine/optim/summary_json.h"
#include "engine/pose_json.h"

namespace photomodel::cli {
namespace {

struct FitnessArgs {
  StereoPaths inputs;
  std::vector<std::string> poses;
  std::optional<std::string> poses_file, fitness_options;
  bool reference = false;
};

int Fitness(const FitnessArgs& a) {
  std::vector<Pose> poses;
  for (const auto& text : a.poses) poses.push_back(ParsePose(text, "--pose"));
  if (a.poses_file) {
    const Json json = ReadJsonFile(*a.poses_file);
    const JsonReader list(json, *a.poses_file);
    for (size_t i = 0; i < list.ArraySize(); ++i) poses.push_back(PoseFromJson(list.Element(i)));
  }
  if (poses.empty()) throw InputError("no pose given: use --pose or --poses");
  const FitnessOptions options = LoadFitnessOptions(a.fitness_options);
  const StereoInputs in = LoadStereoInputs(a.inputs);
  const PreparedFrame frame = PrepareFrame(in.rig, in.left_rgb, in.right_rgb, options.hue,
                                           *a.inputs.left + " / " + *a.inputs.right);
  const FitnessEvaluator fitness(in.model, frame, options);
  Json results = Json::array();
  for (const Pose& p : poses) {
    Json r = FitnessResultToJson(a.reference ? fitness.EvaluateReference(p) : fitness.Evaluate(p));
    r["pose"] = PoseToJson(p);
    if (options.form == FitnessForm::kContinuous) {
      // The paper's votes above, and the F the optimizers maximize with this form.
      const ContinuousFitnessResult c = a.reference
                                            ? fitness.EvaluateContinuousReference(p, fitness.Subset())
                                            : fitness.EvaluateContinuous(p);
      r["continuous"] = Json{{"f", c.f}, {"f_left", c.f_left}, {"f_right", c.f_right}};
    }
    results.push_back(r);
  }
  std::cout << Json{{"results", results}}.dump(2) << "\n";
  return kExitOk;
}

}  // namespace

Command AddFitnessCommand(CLI::App& parent) {
  CLI::App* cmd = parent.add_subcommand("fitness", "fitness F, F_L, F_R at given poses");
  cmd->footer("Evaluates the fitness of Eq. (2)-(4) at one or more poses; prints JSON.");
  auto a = std::make_shared<FitnessArgs>();
  AddStereoInputs(*cmd, a->inputs, true);
  AddPose(*cmd, "--pose", a->poses, "pose hand_from_model, repeatable");
  AddInputFile(*cmd, "--poses", a->poses_file, InputKind::kJson,
               "JSON array of poses {\"x_mm\", ..., \"e3\"}");
  AddFitnessOptionsFile(*cmd, a->fitness_options);
  cmd->add_flag("--reference", a->reference,
                "use the plain reference implementation instead of the fast path");
  return {cmd, [a] { return Fitness(*a); }};
}

}  // namespace photomodel::cli
