// photomodel estimate: the paper's recognition of one stereo pair.
#include <cstdio>
#include <iostream>
#include <memory>

#include "apps/photomodel/cli_common.h"
#include "apps/photomodel/commands.h"
#include "apps/photomodel/live_input.h"
#include "datasets/image_io.h"
#include "engine/accurate_estimator.h"
#include "engine/batch/trial_method.h"
#include "engine/error.h"
#include "engine/estimator.h"
#include "engine/optim/summary_json.h"
#include "engine/pose_json.h"
#include "engine/synthetic_scene.h"

namespace photomodel::cli {
namespace {

struct EstimateArgs {
  StereoPaths inputs;
  std::optional<std::string> fitness_options, optimizer, search, truth, live;
  // The model camera's images (photomodel model's inputs): kind accurate's own models and feature
  // seed are made from them.
  std::optional<std::string> model_background, model_cloth, model_camera;
  std::string method = "ga";
  std::optional<long long> seed;
  bool demo = false, json = false, progress = false;
};

// F at the ground truth on the same frame: tells a search that missed (F below it) from a
// fitness whose peak is not at the truth (F above it).
FitnessResult FitnessAtTruth(const StereoInputs& in, const FitnessOptions& options, const Pose& truth) {
  const PreparedFrame frame = PrepareFrame(in.rig, in.left_rgb, in.right_rgb, options.hue);
  return FitnessEvaluator(in.model, frame, options).Evaluate(truth);
}

void PrintHuman(const EstimateResult& r, const std::optional<Pose>& truth,
                const std::optional<FitnessResult>& at_truth) {
  const OptimizerSummary& s = r.summary;
  std::printf("best pose     %s\n", ToString(s.best_pose).c_str());
  std::printf("              in-plane angle %.2f deg, tilt %.2f deg\n", InPlaneAngleDeg(s.best_pose),
              TiltDeg(s.best_pose));
  std::printf("fitness       F %.4f (F_L %.4f, F_R %.4f)\n", r.best.f, r.best.f_left, r.best.f_right);
  std::printf("search        %d generations, %lld evaluations, %.3f s, stopped: %s\n", s.generations,
              static_cast<long long>(s.evaluations), s.wall_seconds, ToString(s.termination).c_str());
  if (truth) {
    std::printf("ground truth  %s, F at truth %.4f (F_L %.4f, F_R %.4f)\n", ToString(*truth).c_str(),
                at_truth->f, at_truth->f_left, at_truth->f_right);
    std::printf("error         translation %.2f mm (depth %.2f mm), rotation %.2f deg (in-plane %.2f "
                "deg, tilt %.2f deg)\n",
                TranslationErrorMm(s.best_pose, *truth), s.best_pose.z_mm - truth->z_mm,
                RotationErrorDeg(s.best_pose, *truth), InPlaneErrorDeg(s.best_pose, *truth),
                TiltDeg(s.best_pose) - TiltDeg(*truth));
  }
}

// --method: the error names both methods.
CLI::Validator MethodName() {
  return CLI::Validator(
      [](std::string& name) -> std::string {
        if (name == "ga" || name == kAccurateMethodKind) return {};
        return "unknown method \"" + name + "\", expected ga or accurate";
      },
      "");
}

int Estimate(const EstimateArgs& a) {
  const FitnessOptions fitness_options = LoadFitnessOptions(a.fitness_options);
  const bool accurate = a.method == kAccurateMethodKind;
  std::unique_ptr<Optimizer> optimizer;
  AccurateOptions accurate_options;
  if (accurate) {
    if (a.optimizer) {
      const Json json = ReadJsonFile(*a.optimizer, InputKind::kSpec);
      const JsonReader reader(json, *a.optimizer);
      if (reader.String("kind", kAccurateMethodKind) != kAccurateMethodKind)
        reader.Fail("kind", "with --method accurate, expected \"accurate\" or no kind");
      accurate_options = AccurateOptionsFromJson(reader);
    }
  } else {
    optimizer = LoadOptimizer(a.optimizer);
  }
  const SearchSpace space = LoadSearchSpace(a.search);
  const uint64_t seed = static_cast<uint64_t>(a.seed.value_or(1));
  std::optional<Pose> truth;
  if (a.truth) truth = ParsePose(*a.truth, "--truth");
  if (truth) space.RequireContains(*truth, "--truth");

  StereoInputs in;
  // With --demo or --model-background/--model-cloth/--model-camera: kind "accurate" builds its own
  // models and feature seed from them.
  std::optional<ModelImagePair> model_images;
  ModelCamera model_camera = DefaultModelCamera();
  if (a.model_background) {
    model_images = ModelImagePair{ReadImageRgb8(*a.model_background),
                                  ReadImageRgb8(Required(a.model_cloth, "--model-cloth"))};
    model_camera = LoadModelCamera(Required(a.model_camera, "--model-camera"));
  }
  if (a.demo) {
    const PlanarCloth shirt = DemoShirt();
    const Pose demo_truth = PoseFromEulerDeg(20, -15, kObservationDistanceMm, 30);
    model_images = RenderIdealModelImages(DefaultModelCamera(), shirt, DefaultBackgroundRgb());
    in.model = BuildPhotoModel(model_images->background_rgb, model_images->cloth_rgb,
                               DefaultModelCamera(), ModelOptions{});
    in.rig = DefaultRig();
    const StereoFrame frame = RenderIdealStereoFrame(in.rig, shirt, demo_truth, DefaultBackgroundRgb());
    in.left_rgb = frame.left_rgb;
    in.right_rgb = frame.right_rgb;
    truth = demo_truth;
    if (!a.json)
      std::printf("demo: synthetic shirt rendered at %s; model with %d S_in + %d S_out points\n",
                  ToString(demo_truth).c_str(), in.model.inner_count(), in.model.outer_count());
  } else if (a.live) {
    in = LoadLiveStereoInputs(a.inputs, *a.live);
  } else if (model_images && !a.inputs.model) {
    // The photo-model from the same images, with the default model options (`photomodel model`).
    in = LoadStereoInputs(a.inputs, /*need_model=*/false);
    try {
      in.model = BuildPhotoModel(model_images->background_rgb, model_images->cloth_rgb,
                                 model_camera, ModelOptions{});
    } catch (const InputError& e) {  // name the files: the engine only sees the images
      throw InputError(
          "--model-background " + *a.model_background + " --model-cloth " + *a.model_cloth,
          e.what());
    }
  } else {
    in = LoadStereoInputs(a.inputs);
  }
  GenerationCallback progress;
  if (a.progress) {
    progress = [](const GenerationInfo& g) {
      std::fprintf(stderr, "generation %4d  evaluations %7lld  best %.4f  mean %.4f\n",
                   g.record.generation, static_cast<long long>(g.record.evaluations),
                   g.record.best_fitness, g.record.mean_fitness);
      return CallbackResult::kContinue;
    };
  }
  EstimateResult result;
  if (accurate) {
    const PreparedFrame frame = PrepareFrame(in.rig, in.left_rgb, in.right_rgb, fitness_options.hue);
    const FitnessEvaluator fitness(in.model, frame, fitness_options);
    // Its refinement model and the feature peer need the model images; a model file has none.
    std::optional<FitnessEvaluator> refine, search;
    const FitnessOptions own_fitness = AccurateFitnessOptions(fitness_options, accurate_options);
    Eigen::Vector2d refine_origin_mm = Eigen::Vector2d::Zero();
    std::vector<Pose> seeds;
    if (model_images) {
      if (const auto model = BuildRefinementModel(*model_images, model_camera, in.model.options,
                                                  accurate_options)) {
        refine.emplace(model->model, frame, own_fitness);
        refine_origin_mm = model->origin_mm;
      }
      if (const auto model =
              BuildSearchModel(*model_images, model_camera, in.model.options, accurate_options))
        search.emplace(model->model, frame, own_fitness);
      if (accurate_options.feature_seed)
        seeds = PeerSeeds(FeaturePoseEstimator(*model_images, model_camera, in.model.options,
                                               *accurate_options.feature_seed)
                              .Estimate(in.rig, in.left_rgb, in.right_rgb));
    } else if (!accurate_options.refine_model.is_null() || !accurate_options.search_model.is_null() ||
               !accurate_options.fitness.is_null() || accurate_options.refine_origin != "s_in" ||
               accurate_options.feature_seed) {
      std::fprintf(
          stderr,
          "note: --method accurate with a model file and no model images (--model-background, "
          "--model-cloth, --model-camera): the refinement uses that model in its own frame with "
          "the spec's fitness and there is no feature seed (docs/ga.md)\n");
    }
    result = EstimateAccurate({fitness, refine ? *refine : fitness, space, seeds, refine_origin_mm,
                               search ? &*search : nullptr},
                              accurate_options, seed);
  } else {
    result = EstimatePose(in.model, in.rig, in.left_rgb, in.right_rgb, fitness_options, *optimizer, space, seed,
                          progress);
  }
  std::optional<FitnessResult> at_truth;
  if (truth) at_truth = FitnessAtTruth(in, fitness_options, *truth);
  if (a.json) {
    Json j = OptimizerSummaryToJson(result.summary, true);
    j["fitness"] = FitnessResultToJson(result.best);
    j["optimizer"] = accurate ? AccurateOptionsToJson(accurate_options) : optimizer->SettingsJson();
    if (truth) {
      j["ground_truth"] = PoseToJson(*truth);
      j["translation_error_mm"] = TranslationErrorMm(result.summary.best_pose, *truth);
      j["rotation_error_deg"] = RotationErrorDeg(result.summary.best_pose, *truth);
      j["fitness_at_truth"] = FitnessResultToJson(*at_truth);
    }
    std::cout << j.dump(2) << "\n";
  } else {
    PrintHuman(result, truth, at_truth);
  }
  return kExitOk;
}

}  // namespace

Command AddEstimateCommand(CLI::App& parent) {
  CLI::App* cmd = parent.add_subcommand("estimate", "recognise the pose in a stereo pair (GA)");
  cmd->footer(
      "Recognises the cloth's pose in a stereo pair with the photo-model and an optimizer (the "
      "paper's GA by default). With --demo, renders the built-in synthetic shirt at a known pose, "
      "builds its model and recognises it. The printed poses are written as --truth is. With "
      "--truth, the error and F at the truth are printed too: F at the truth above the best F "
      "means the search missed; below it, the fitness peaks elsewhere.");
  auto a = std::make_shared<EstimateArgs>();
  AddStereoInputs(*cmd, a->inputs, false);
  AddFitnessOptionsFile(*cmd, a->fitness_options);
  AddOptimizerFile(*cmd, a->optimizer);
  cmd->add_option("--method", a->method,
                  "ga (default: the paper's GA, or --optimizer) or accurate: the feature peer's pose "
                  "seeding a coarse-to-fine GA, then local refinement on the continuous fitness of a "
                  "gap-free model (docs/ga.md; --optimizer may give its settings, {\"kind\": "
                  "\"accurate\", ...}); with --model FILE there are no model images, so it refines "
                  "on that model and has no feature seed")
      ->type_name("NAME")
      ->check(MethodName());
  CLI::Option* background =
      AddImageFile(*cmd, "--model-background", a->model_background,
                   "model camera image of the empty table (with --model-cloth and --model-camera: "
                   "kind accurate's own models and feature seed are made from them, and --model "
                   "may be left out: the photo-model is made from them too)");
  CLI::Option* cloth =
      AddImageFile(*cmd, "--model-cloth", a->model_cloth, "model camera image with the cloth");
  CLI::Option* camera = AddInputFile(*cmd, "--model-camera", a->model_camera, InputKind::kRig,
                                     "model camera JSON (camera + distance_to_table_mm)");
  background->needs(cloth)->needs(camera);
  cloth->needs(background);
  camera->needs(background);
  AddSearchFile(*cmd, a->search);
  AddSeed(*cmd, a->seed, "random seed of the search (default 1)");
  AddPose(*cmd, "--truth", a->truth, "ground-truth pose, to report the pose error and F at it");
  CLI::Option* demo =
      cmd->add_flag("--demo", a->demo, "use the built-in synthetic example instead of files");
  AddLive(*cmd, a->live)->excludes(demo);
  for (const char* name : {"--model", "--rig", "--left", "--right", "--model-background",
                           "--model-cloth", "--model-camera"})
    cmd->get_option(name)->excludes(demo);
  for (const char* name : {"--left", "--right"}) cmd->get_option(name)->excludes("--live");
  AddJson(*cmd, a->json, "print JSON instead of text");
  cmd->add_flag("--progress", a->progress, "print best fitness per generation to stderr");
  return {cmd, [a] { return Estimate(*a); }};
}

}  // namespace photomodel::cli
