#include "engine/batch/trial_method.h"

#include <algorithm>

#include "engine/optim/genetic_algorithm.h"
#include "engine/optim/optimizer_factory.h"

namespace photomodel {

std::vector<std::string> TrialMethodKinds() {
  std::vector<std::string> kinds = OptimizerKinds();
  kinds.push_back(kFeatureMethodKind);
  kinds.push_back(kAccurateMethodKind);
  return kinds;
}

FeaturePoseOptions FeaturePoseOptionsFromJson(const JsonReader& r) {
  // "refine" is the trial method's (ResolveTrialMethod), not the peer's.
  r.RejectUnknownKeys({"kind", "features", "max_features", "ratio", "ransac_threshold_px", "min_inliers",
                       "refine"});
  return FeaturePoseSettingsFromJson(r);
}

Json FeaturePoseOptionsToJson(const FeaturePoseOptions& o) {
  Json j = FeaturePoseSettingsToJson(o);
  j["kind"] = kFeatureMethodKind;
  return j;
}

Json ResolveTrialMethod(const JsonReader& r) {
  const std::string kind = r.String("kind", "ga");
  if (kind == kFeatureMethodKind) {
    Json resolved = FeaturePoseOptionsToJson(FeaturePoseOptionsFromJson(r));
    if (r.Has("refine")) {
      const JsonReader refine = r.Child("refine");
      if (refine.String("kind", "ga") != "ga")
        refine.Fail("kind", "only the GA can start from the peer's pose (expected \"ga\")");
      resolved["refine"] = MakeOptimizer(refine)->SettingsJson();
    }
    return resolved;
  }
  if (kind == kAccurateMethodKind) return AccurateOptionsToJson(AccurateOptionsFromJson(r));
  const std::vector<std::string> optimizers = OptimizerKinds();
  if (std::find(optimizers.begin(), optimizers.end(), kind) == optimizers.end()) {
    const std::vector<std::string> kinds = TrialMethodKinds();
    std::string message = "unknown optimizer kind \"" + kind + "\", expected one of:";
    for (const auto& k : kinds) message += " " + k;
    if (auto near = NearestName(kind, kinds)) message += " (did you mean \"" + *near + "\"?)";
    r.Fail("kind", message);
  }
  return MakeOptimizer(r)->SettingsJson();
}

bool IsFeatureMethod(const Json& resolved) { return resolved.value("kind", "ga") == kFeatureMethodKind; }

bool IsAccurateMethod(const Json& resolved) { return resolved.value("kind", "ga") == kAccurateMethodKind; }

bool IsSearchOptimizer(const Json& resolved) { return !IsFeatureMethod(resolved) && !IsAccurateMethod(resolved); }

std::unique_ptr<FeaturePoseEstimator> MakeFeatureEstimator(const Json& resolved, const ModelImagePair& model_images,
                                                           const ModelCamera& model_camera,
                                                           const ModelOptions& model_options) {
  return std::make_unique<FeaturePoseEstimator>(
      model_images, model_camera, model_options,
      FeaturePoseOptionsFromJson(JsonReader(resolved, "resolved spec", "optimizer")));
}

EstimateResult RunFeatureTrial(const FeatureTrialInput& in) {
  const FeaturePoseResult found = in.estimator.Estimate(in.rig, in.frame.left_rgb, in.frame.right_rgb);
  EstimateResult result;
  if (in.settings.contains("refine")) {
    // The peer's pose, when it has one, joins the GA's first population (the elite keep it until
    // the fitness finds better); without one, the GA searches alone. Either way there is a pose.
    GaOptions options = GaOptionsFromJson(JsonReader(in.settings["refine"], "resolved spec", "optimizer.refine"));
    GeneticAlgorithm ga(options);
    ga.SetInitialPoses(PeerSeeds(found));
    result.summary = ga.Maximize([&](const Pose& p) { return in.fitness.F(p); }, in.space, in.seed);
    result.best = in.fitness.Evaluate(result.summary.best_pose);
    return result;
  }
  result.found = found.found;
  OptimizerSummary& s = result.summary;
  s.termination = found.found ? TerminationReason::kDirect : TerminationReason::kNoEstimate;
  if (found.found) {
    s.best_pose = CanonicalPose(found.pose);
  } else {
    for (int g = 0; g < Pose::kDimensions; ++g) s.best_pose[g] = 0.5 * (in.space.lower[g] + in.space.upper[g]);
    s.best_pose = CanonicalPose(s.best_pose);
  }
  result.best = in.fitness.Evaluate(s.best_pose);
  s.best_fitness = result.best.f;
  return result;
}

std::vector<Pose> PeerSeeds(const FeaturePoseResult& found) {
  if (!found.found) return {};
  return {CanonicalPose(found.pose)};
}

EstimateResult RunAccurateTrial(const AccurateTrialInput& in) {
  const AccurateOptions options = AccurateOptionsFromJson(JsonReader(in.settings, "resolved spec", "optimizer"));
  std::vector<Pose> seeds;
  if (in.estimator) seeds = PeerSeeds(in.estimator->Estimate(in.rig, in.frame->left_rgb, in.frame->right_rgb));
  return EstimateAccurate({in.fitness, in.refine_fitness, in.space, seeds, in.refine_origin_mm, in.search_fitness},
                          options, in.seed);
}

}  // namespace photomodel
