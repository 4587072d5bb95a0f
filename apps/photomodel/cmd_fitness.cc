// photomodel fitness: F, F_L, F_R at given poses.
#include <iostream>

#include "apps/photomodel/cli_common.h"
#include "engine/error.h"
#include "apps/photomodel/commands.h"
#include "engine/fitness.h"
#include "engine/optim/summary_json.h"
#include "engine/pose_json.h"

namespace photomodel::cli {

int RunFitness(int argc, char** argv) {
  auto specs = StereoInputSpecs();
  specs.push_back({"pose", "X,Y,Z,E1,E2,E3", "pose hand_from_model (mm, quaternion vector part)", true});
  specs.push_back({"poses", "FILE", "JSON array of poses {\"x_mm\", ..., \"e3\"}"});
  specs.push_back(FitnessOptionsSpec());
  specs.push_back({"reference", "", "use the plain reference implementation instead of the fast path"});
  Args args("fitness", "Evaluate the fitness of Eq. (2)-(4) at one or more poses; prints JSON.", specs,
            argc, argv, 2);
  if (args.HelpRequested()) {
    std::cout << args.HelpText();
    return 0;
  }
  std::vector<Pose> poses;
  for (const auto& text : args.GetAll("pose")) poses.push_back(ParsePose(text, "--pose"));
  if (args.Has("poses")) {
    const std::string path = args.Get("poses");
    const Json json = ReadJsonFile(path);
    const JsonReader list(json, path);
    for (size_t i = 0; i < list.ArraySize(); ++i) poses.push_back(PoseFromJson(list.Element(i)));
  }
  if (poses.empty()) throw InputError("fitness", "no pose given: use --pose or --poses");
  const FitnessOptions options = LoadFitnessOptions(args);
  const StereoInputs in = LoadStereoInputs(args);
  const PreparedFrame frame = PrepareFrame(in.rig, in.left_rgb, in.right_rgb, options.hue,
                                           args.Get("left") + " / " + args.Get("right"));
  const FitnessEvaluator fitness(in.model, frame, options);
  Json results = Json::array();
  for (const Pose& p : poses) {
    Json r = FitnessResultToJson(args.Has("reference") ? fitness.EvaluateReference(p) : fitness.Evaluate(p));
    r["pose"] = PoseToJson(p);
    if (options.form == FitnessForm::kContinuous) {
      // The paper's votes above, and the F the optimizers maximize with this form.
      const ContinuousFitnessResult c = args.Has("reference")
                                            ? fitness.EvaluateContinuousReference(p, fitness.Subset())
                                            : fitness.EvaluateContinuous(p);
      r["continuous"] = Json{{"f", c.f}, {"f_left", c.f_left}, {"f_right", c.f_right}};
    }
    results.push_back(r);
  }
  std::cout << Json{{"results", results}}.dump(2) << "\n";
  return 0;
}

}  // namespace photomodel::cli
