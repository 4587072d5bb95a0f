// Tracking mode: frames per second of the multi-step GA (population carried between frames) on a
// moving-cloth sequence, with the tracking error as counters. Two kinds of sequence: the demo shirt
// by the ideal renderer, and catalog cloths by the physically based simulator (datasets/): six
// cases under the paper's two light sources and the whole catalog at fluorescent 400 lx, with the
// photo-model made under fluorescent 700 lx.
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <memory>
#include <string>

#include "datasets/moving_sequence.h"
#include "datasets/stereo_simulator.h"
#include "engine/moving_cloth.h"
#include "engine/pose_tracker.h"
#include "engine/synthetic_scene.h"
#include "engine/tracking_detection.h"
#include "engine/truth_frame.h"

namespace photomodel {
namespace {

constexpr int kFrames = 40;
constexpr int kStartUpFrames = 10;  // errors are averaged after the start from a random population

struct Sequence {
  PhotoModel model;
  RefinementModel refine_model;  // kind "accurate"'s, from the same model images
  ModelCamera model_camera;
  StereoRig rig;
  std::vector<StereoFrame> frames;
  // Detect, then track (engine/tracking_detection.h): with refinement 3 it finds the cloth on the
  // first frame, timed with the frames.
  std::shared_ptr<const TrackingDetector> detector;
};

// The model, kind "accurate"'s refinement model as tracking makes it (gap-free, achromatic points
// by value, contour points; its origin at S_in's silhouette: TrackingAccurateOptions) and the first
// frame's detector, all from the same model images. Since the motion prior this model tracks
// better than the second round's gap-free model alone, which the benchmark used before
// (bench/README.md, "Seventh round (2026-12-22): tracking with a motion prior").
Sequence Models(const ModelImagePair& images, const ModelCamera& camera, const StereoRig& rig) {
  PhotoModel model =
      BuildPhotoModel(images.background_rgb, images.cloth_rgb, camera, ModelOptions{});
  auto detector = std::make_shared<const TrackingDetector>(images, camera, model, FitnessOptions{},
                                                           TrackingAccurateOptions(),
                                                           SearchSpace::PaperDefault(), 1);
  RefinementModel refine = *detector->refinement_model();
  return Sequence{std::move(model), std::move(refine), camera, rig, {}, std::move(detector)};
}

// An estimate's error in the truth's own axes: the turn from the truth to the estimate as a
// rotation vector (degrees; x and y are tilts, z in-plane) and the shift of its origin (mm; z is
// depth).
struct SignedPoseError {
  Eigen::Vector3d turn_deg, shift_mm;
};
SignedPoseError SignedErrorInModelAxes(const Pose& estimate, const Pose& truth) {
  const RigidTransform t = PoseToTransform(truth), e = PoseToTransform(estimate);
  const Eigen::AngleAxisd turn(t.linear().transpose() * e.linear());
  return {turn.axis() * turn.angle() * 180.0 / M_PI,
          t.linear().transpose() * (e.translation() - t.translation())};
}

// range(0): GA generations per frame; range(1): 0 the GA alone, 1 refined each frame on the
// continuous fitness of the tracked model, 2 on kind "accurate"'s refinement model with its fitness
// options (AccurateFitnessOptions: out-of-view points at the in-view mean), reported in its frame,
// 3 as 2 with the first frame's pose detected (TrackingDetector: the feature peer, or where it
// finds nothing the single-shot accurate pipeline; PoseTracker::SetInitialPoses);
// range(2), when given: the refinement's evaluations per frame (the Budget families; default
// TrackingRefineDefaults()) or the model camera's height (BM_TrackingIdealModelDistance).
// `motion_prior`: TrackingOptions::motion_prior (off for the ablation).
void TrackSequence(benchmark::State& state, const Sequence& s, int refine_evaluations = 0,
                   bool motion_prior = true) {
  TrackingOptions options;
  options.generations_per_frame = static_cast<int>(state.range(0));
  options.refine = state.range(1) != 0;
  options.motion_prior = motion_prior;
  if (refine_evaluations > 0) options.refine_options.max_evaluations = refine_evaluations;
  double error_sum = 0, angle_sum = 0, te_sum = 0, re_sum = 0;
  Eigen::Vector3d signed_turn_sum = Eigen::Vector3d::Zero();   // the error's signed turn and shift,
  Eigen::Vector3d signed_shift_sum = Eigen::Vector3d::Zero();  // in the model's own axes
  int64_t measured = 0, steps = 0;
  for (auto _ : state) {
    state.PauseTiming();
    PoseTracker tracker(s.model, s.rig, FitnessOptions{}, SearchSpace::PaperDefault(), options, 1);
    if (state.range(1) >= 2)
      tracker.SetRefinementModel(s.refine_model,
                                 AccurateFitnessOptions(FitnessOptions{}, AccurateOptions{}));
    state.ResumeTiming();
    if (state.range(1) == 3)
      tracker.SetInitialPoses(
          s.detector->Detect(s.rig, s.frames.front().left_rgb, s.frames.front().right_rgb));
    for (size_t i = 0; i < s.frames.size(); ++i) {
      const TrackingStep step = tracker.Step(s.frames[i].left_rgb, s.frames[i].right_rgb);
      ++steps;
      if (i >= kStartUpFrames) {
        // The cloth's true pose in the frame the step reports in (the tracked model's, or with
        // refinement 2 or 3 the refinement model's).
        // A symmetric cloth (the plain towel) is as right turned by its symmetry.
        const PhotoModel& step_model = state.range(1) >= 2 ? s.refine_model.model : s.model;
        const Pose truth = NearestSymmetricTruth(
            step.pose,
            *GroundTruthInModelFrame(s.frames[i].meta, step_model, s.model_camera, "tracking frame"),
            SymmetryInModelFrame(s.frames[i].meta, step_model, s.model_camera));
        error_sum += std::hypot(step.pose.x_mm - truth.x_mm, step.pose.y_mm - truth.y_mm);
        angle_sum += std::abs(InPlaneErrorDeg(step.pose, truth));
        te_sum += TranslationErrorMm(step.pose, truth);
        re_sum += RotationErrorDeg(step.pose, truth);
        const SignedPoseError signed_error = SignedErrorInModelAxes(step.pose, truth);
        signed_turn_sum += signed_error.turn_deg;
        signed_shift_sum += signed_error.shift_mm;
        ++measured;
      }
    }
  }
  state.counters["frames/s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
  state.counters["xy_error_mm"] = error_sum / static_cast<double>(measured);
  state.counters["in_plane_error_deg"] = angle_sum / static_cast<double>(measured);
  state.counters["te_mm"] = te_sum / static_cast<double>(measured);
  state.counters["re_deg"] = re_sum / static_cast<double>(measured);
  // Bias, not spread: the mean signed tilts about the model's x and y and the depth along its z
  // (a mean far from 0 beside a small spread is where the fitness peaks; bench/README.md).
  state.counters["tilt_x_deg"] = signed_turn_sum.x() / static_cast<double>(measured);
  state.counters["tilt_y_deg"] = signed_turn_sum.y() / static_cast<double>(measured);
  state.counters["depth_mm"] = signed_shift_sum.z() / static_cast<double>(measured);
}

// The demo shirt by the ideal renderer, moving along MovingClothPose, its model photographed by the
// built-in model camera at `model_distance_mm` above the table (its own: 1000 mm).
const Sequence& IdealSequence(int model_distance_mm = 1000) {
  static std::map<int, Sequence> cache;
  auto it = cache.find(model_distance_mm);
  if (it != cache.end()) return it->second;
  ModelCamera camera = DefaultModelCamera();
  camera.distance_to_table_mm = model_distance_mm;
  const ModelImagePair images = RenderIdealModelImages(camera, DemoShirt(), DefaultBackgroundRgb());
  Sequence s = Models(images, camera, DefaultRig());
  s.frames = RenderMovingCloth(kFrames);
  return cache.emplace(model_distance_mm, std::move(s)).first->second;
}

void BM_TrackingIdeal(benchmark::State& state) { TrackSequence(state, IdealSequence()); }
BENCHMARK(BM_TrackingIdeal)->ArgsProduct({{4, 8, 16}, {0, 1, 2, 3}})->Unit(benchmark::kMillisecond);

// BM_TrackingIdealModelDistance/8/2/<mm>: argument 2 with the model photographed from other heights.
// The renderer is exact, so what moves the mean tilt and depth here is how the model's pixels and
// sampling grid fall on the shirt (bench/README.md, "Eighth round"); at 685 mm a model pixel is as
// large on the cloth as a frame's.
void BM_TrackingIdealModelDistance(benchmark::State& state) {
  TrackSequence(state, IdealSequence(static_cast<int>(state.range(2))));
}
BENCHMARK(BM_TrackingIdealModelDistance)
    ->ArgsProduct({{8}, {2}, {600, 640, 685, 740, 800, 900, 1000}})
    ->Unit(benchmark::kMillisecond);

void BM_TrackingIdealBudget(benchmark::State& state) {
  TrackSequence(state, IdealSequence(), static_cast<int>(state.range(2)));
}
BENCHMARK(BM_TrackingIdealBudget)->ArgsProduct({{8}, {2}, {40, 160, 320}})->Unit(benchmark::kMillisecond);

// The simulator's cloth moving along MovingClothPose, one noise draw per frame.
const Sequence& SimulatedSequence(const std::string& cloth, const std::string& light, double lux) {
  static std::map<std::string, Sequence> cache;
  const std::string name = cloth + "/" + light + "/" + std::to_string(lux);
  auto it = cache.find(name);
  if (it != cache.end()) return it->second;
  SimulationSettings settings;
  settings.cloths = {cloth};
  StereoSimulator simulator(settings);
  const ModelImagePair images = simulator.RenderModelImages(cloth, Condition{"fluorescent", 700});
  Sequence s = Models(images, simulator.GetModelCamera(), simulator.Rig());
  s.frames = RenderMovingSequence(simulator, cloth, Condition{light, lux}, kFrames);
  return cache.emplace(name, std::move(s)).first->second;
}

struct SimulatedCase {
  const char* name;
  const char* cloth;
  const char* light;
  double lux;
  bool all_settings;  // also 4 and 16 generations and refinement 1
};
constexpr SimulatedCase kSimulatedCases[] = {
    {"No3_fluorescent_700lx", "No.3", "fluorescent", 700, true},
    {"No3_led_100lx", "No.3", "led", 100, true},
    {"No10_led_100lx", "No.10", "led", 100, true},
    // More of the catalog (session 9): trousers that leave the view, shorts, a striped shirt.
    {"No5_fluorescent_700lx", "No.5", "fluorescent", 700, false},
    {"No8_led_700lx", "No.8", "led", 700, false},
    {"No12_fluorescent_100lx", "No.12", "fluorescent", 100, false},
};

// BM_TrackingSimulated/<case>/<generations>/<refine>, .../NoPrior/... without the motion prior,
// and .../Budget/<case>/8/2/<evaluations> for two cases.
const bool kRegistered = [] {
  for (const SimulatedCase& c : kSimulatedCases) {
    const std::string name = c.name;
    auto sequence = [c]() -> const Sequence& { return SimulatedSequence(c.cloth, c.light, c.lux); };
    auto* b = benchmark::RegisterBenchmark(
        ("BM_TrackingSimulated/" + name).c_str(),
        [sequence](benchmark::State& st) { TrackSequence(st, sequence()); });
    if (c.all_settings)
      b->ArgsProduct({{4, 8, 16}, {0, 1, 2, 3}});
    else
      b->ArgsProduct({{8}, {0, 2, 3}});
    b->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(
        ("BM_TrackingSimulatedNoPrior/" + name).c_str(),
        [sequence](benchmark::State& st) { TrackSequence(st, sequence(), 0, false); })
        ->Args({8, 2})
        ->Unit(benchmark::kMillisecond);
    if (name == "No3_fluorescent_700lx" || name == "No10_led_100lx")
      benchmark::RegisterBenchmark(("BM_TrackingSimulatedBudget/" + name).c_str(),
                                   [sequence](benchmark::State& st) {
                                     TrackSequence(st, sequence(), static_cast<int>(st.range(2)));
                                   })
          ->ArgsProduct({{8}, {2}, {40, 160, 320}})
          ->Unit(benchmark::kMillisecond);
  }
  // The whole catalog at one condition none of the cases above uses, refined with the prior and
  // without or with the first frame detected: BM_TrackingCatalog/<cloth>/8/2 and .../8/3.
  for (int i = 1; i <= 12; ++i) {
    const std::string cloth = "No." + std::to_string(i);
    benchmark::RegisterBenchmark(
        ("BM_TrackingCatalog/No" + std::to_string(i) + "_fluorescent_400lx").c_str(),
        [cloth](benchmark::State& st) {
          TrackSequence(st, SimulatedSequence(cloth, "fluorescent", 400));
        })
        ->ArgsProduct({{8}, {2, 3}})
        ->Unit(benchmark::kMillisecond);
  }
  return true;
}();

}  // namespace
}  // namespace photomodel

BENCHMARK_MAIN();
