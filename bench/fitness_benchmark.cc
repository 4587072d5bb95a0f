// Fitness speed: the fast path, the plain reference, and a naive version built on cv::projectPoints
// and cv::Mat::at, in one binary so every figure is a ratio measured in one run.
// Counter "point_evals/s": one model point projected into one camera, looked up and voted.
#include <benchmark/benchmark.h>
#include <opencv2/calib3d.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "engine/accurate_estimator.h"
#include "engine/build_info.h"
#include "engine/fitness.h"
#include "engine/hue.h"
#include "engine/optim/genetic_algorithm.h"
#include "engine/rng.h"
#include "engine/synthetic_scene.h"

namespace photomodel {
namespace {

struct BenchScene {
  StereoRig rig = DefaultRig();
  PhotoModel model;
  StereoFrame frame;
  PreparedFrame prepared;
  std::vector<Pose> poses;  // a GA-like spread of poses around the truth
  BenchScene() {
    const PlanarCloth shirt = DemoShirt();
    const ModelImagePair images = RenderIdealModelImages(DefaultModelCamera(), shirt, DefaultBackgroundRgb());
    model = BuildPhotoModel(images.background_rgb, images.cloth_rgb, DefaultModelCamera(), ModelOptions{});
    const Pose truth = PoseFromEulerDeg(15, -10, kObservationDistanceMm, 25);
    frame = RenderIdealStereoFrame(rig, shirt, truth, DefaultBackgroundRgb());
    prepared = PrepareFrame(rig, frame.left_rgb, frame.right_rgb, HueOptions{});
    Rng rng(1);
    const SearchSpace space = SearchSpace::PaperDefault();
    for (int i = 0; i < 256; ++i) {
      Pose p;
      for (int g = 0; g < 6; ++g) p[g] = rng.Uniform(space.lower[g], space.upper[g]);
      poses.push_back(p);
    }
  }
};

const BenchScene& Scene() {
  static const BenchScene scene;
  return scene;
}

void SetCounters(benchmark::State& state, int64_t point_evals_per_call) {
  state.counters["point_evals/s"] = benchmark::Counter(
      static_cast<double>(state.iterations() * point_evals_per_call), benchmark::Counter::kIsRate);
  state.counters["points"] = static_cast<double>(point_evals_per_call / 2);
}

}  // namespace

// Not in the anonymous namespace: main() registers it once per instruction set.
void BM_FitnessFast(benchmark::State& state) {
  const auto& s = Scene();
  const FitnessEvaluator fitness(s.model, s.prepared, FitnessOptions{});
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(fitness.F(s.poses[i++ % s.poses.size()]));
  SetCounters(state, fitness.PointEvaluationsPerCall());
}
BENCHMARK(BM_FitnessFast);

// The continuous fitness's fast path (soft votes, four pixels per point) on the same poses: its
// cost as a ratio to BM_FitnessFast in the same run.
void BM_FitnessContinuousFast(benchmark::State& state) {
  const auto& s = Scene();
  const FitnessEvaluator fitness(s.model, s.prepared, FitnessOptions{});
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(fitness.EvaluateContinuous(s.poses[i++ % s.poses.size()]).f);
  SetCounters(state, fitness.PointEvaluationsPerCall());
}
BENCHMARK(BM_FitnessContinuousFast);

void BM_FitnessContinuousReference(benchmark::State& state) {
  const auto& s = Scene();
  const FitnessEvaluator fitness(s.model, s.prepared, FitnessOptions{});
  const ModelSubset all = fitness.Subset();
  size_t i = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(fitness.EvaluateContinuousReference(s.poses[i++ % s.poses.size()], all).f);
  SetCounters(state, fitness.PointEvaluationsPerCall());
}
BENCHMARK(BM_FitnessContinuousReference);

// The paper fitness on the coarse models the accurate kind starts with.
void BM_FitnessFastSubset(benchmark::State& state) {
  const auto& s = Scene();
  const FitnessEvaluator fitness(s.model, s.prepared, FitnessOptions{});
  const ModelSubset subset = fitness.Subset(static_cast<int>(state.range(0)));
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(fitness.Evaluate(s.poses[i++ % s.poses.size()], subset).f);
}
BENCHMARK(BM_FitnessFastSubset)->Arg(16)->Arg(4);

namespace {

void BM_FitnessReference(benchmark::State& state) {
  const auto& s = Scene();
  const FitnessEvaluator fitness(s.model, s.prepared, FitnessOptions{});
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(fitness.EvaluateReference(s.poses[i++ % s.poses.size()]).f);
  SetCounters(state, fitness.PointEvaluationsPerCall());
}
BENCHMARK(BM_FitnessReference);

// The straightforward versions: cv::projectPoints, then cv::Mat::at per point. "Batched" projects
// all points of a camera in one call; "per point" calls it once per model point, as a first
// version written point by point does.
double NaiveVote(const PhotoModel& model, const ModelPoint& mp, int image_hue) {
  const FitnessOptions o;
  const int bg = static_cast<int>(std::lround(model.background_hue_deg * 10)) % 3600;
  if (mp.inner) {
    if (CircularDifferenceTenths(image_hue, static_cast<int>(mp.hue_deg * 10)) <= 300) return o.vote_in_match;
    if (CircularDifferenceTenths(image_hue, bg) <= 300) return o.vote_in_background;
    return o.vote_in_other;
  }
  return CircularDifferenceTenths(image_hue, bg) <= 200 ? o.vote_out_background : o.vote_out_other;
}

struct NaiveCameraPose {
  cv::Mat rvec, tvec;
};

NaiveCameraPose NaivePose(const StereoRig& rig, int side, const Pose& pose) {
  const RigidTransform t = rig[side].camera_from_hand * PoseToTransform(pose);
  cv::Mat r(3, 3, CV_64F);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) r.at<double>(a, b) = t.linear()(a, b);
  NaiveCameraPose out;
  cv::Rodrigues(r, out.rvec);
  out.tvec = (cv::Mat_<double>(3, 1) << t.translation().x(), t.translation().y(), t.translation().z());
  return out;
}

bool NaiveLookup(const cv::Mat& hue, const cv::Point2f& pixel, int* image_hue) {
  const int u = cvRound(pixel.x), v = cvRound(pixel.y);
  if (u < 0 || v < 0 || u >= hue.cols || v >= hue.rows) return false;
  *image_hue = hue.at<int16_t>(v, u);
  return true;
}

void BM_FitnessNaivePerPoint(benchmark::State& state) {
  const auto& s = Scene();
  size_t i = 0;
  std::vector<cv::Point2f> pixel;
  for (auto _ : state) {
    const Pose& pose = s.poses[i++ % s.poses.size()];
    double f = 0;
    for (int side = 0; side < 2; ++side) {
      const NaiveCameraPose cam = NaivePose(s.rig, side, pose);
      double sum = 0;
      for (const ModelPoint& mp : s.model.points) {
        const std::vector<cv::Point3f> object{{mp.x_mm, mp.y_mm, 0.f}};
        cv::projectPoints(object, cam.rvec, cam.tvec, s.prepared.camera[side].CameraMatrix(), cv::noArray(), pixel);
        int h = 0;
        if (NaiveLookup(s.prepared.hue[side], pixel[0], &h)) sum += NaiveVote(s.model, mp, h);
      }
      f += sum / static_cast<double>(s.model.points.size());
    }
    benchmark::DoNotOptimize(f);
  }
  SetCounters(state, 2 * static_cast<int64_t>(s.model.points.size()));
}
BENCHMARK(BM_FitnessNaivePerPoint);

void BM_FitnessNaiveOpenCv(benchmark::State& state) {
  const auto& s = Scene();
  std::vector<cv::Point3f> object;
  for (const auto& p : s.model.points) object.emplace_back(p.x_mm, p.y_mm, 0.f);
  size_t i = 0;
  std::vector<cv::Point2f> pixels;
  for (auto _ : state) {
    const Pose& pose = s.poses[i++ % s.poses.size()];
    double f = 0;
    for (int side = 0; side < 2; ++side) {
      const NaiveCameraPose cam = NaivePose(s.rig, side, pose);
      cv::projectPoints(object, cam.rvec, cam.tvec, s.prepared.camera[side].CameraMatrix(), cv::noArray(), pixels);
      double sum = 0;
      for (size_t k = 0; k < pixels.size(); ++k) {
        int h = 0;
        if (NaiveLookup(s.prepared.hue[side], pixels[k], &h)) sum += NaiveVote(s.model, s.model.points[k], h);
      }
      f += sum / static_cast<double>(pixels.size());
    }
    benchmark::DoNotOptimize(f);
  }
  SetCounters(state, 2 * static_cast<int64_t>(s.model.points.size()));
}
BENCHMARK(BM_FitnessNaiveOpenCv);

void BM_HueConversion(benchmark::State& state) {
  const auto& s = Scene();
  for (auto _ : state) benchmark::DoNotOptimize(ComputeHueImage(s.frame.left_rgb).data);
  state.counters["pixels/s"] = benchmark::Counter(
      static_cast<double>(state.iterations() * s.frame.left_rgb.total()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_HueConversion);

// The reference for BM_HueConversion's ratio: the per-pixel loop as it was before session 10, a
// call of the public HueDegrees and std::lround per pixel (the same image, tested equal over
// every colour in tests/engine/hue_test.cc).
void BM_HueConversionReference(benchmark::State& state) {
  const auto& s = Scene();
  const cv::Mat& rgb = s.frame.left_rgb;
  cv::Mat hue(rgb.size(), CV_16S);
  for (auto _ : state) {
    for (int y = 0; y < rgb.rows; ++y) {
      const uint8_t* in = rgb.ptr<uint8_t>(y);
      int16_t* out = hue.ptr<int16_t>(y);
      for (int x = 0; x < rgb.cols; ++x) {
        int tenths = static_cast<int>(
            std::lround(HueDegrees(in[3 * x], in[3 * x + 1], in[3 * x + 2]) * 10.0));
        out[x] =
            static_cast<int16_t>(tenths >= kHueTenthsPerTurn ? tenths - kHueTenthsPerTurn : tenths);
      }
    }
    benchmark::DoNotOptimize(hue.data);
  }
  state.counters["pixels/s"] = benchmark::Counter(
      static_cast<double>(state.iterations() * rgb.total()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_HueConversionReference);

// The tone image (value and chroma, for achromatic points) beside the hue image: what PrepareFrame
// computes, per image, for models with achromatic points only (PreparedFrame::Tone).
void BM_ToneConversion(benchmark::State& state) {
  const auto& s = Scene();
  for (auto _ : state) benchmark::DoNotOptimize(ComputeToneImage(s.frame.left_rgb).data);
  state.counters["pixels/s"] =
      benchmark::Counter(static_cast<double>(state.iterations() * s.frame.left_rgb.total()),
                         benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ToneConversion);

// A whole frame made ready: both images undistorted and converted to hue (the tone waits until a
// model with achromatic points asks for it).
void BM_PrepareFrame(benchmark::State& state) {
  const auto& s = Scene();
  for (auto _ : state)
    benchmark::DoNotOptimize(
        PrepareFrame(s.rig, s.frame.left_rgb, s.frame.right_rgb, HueOptions{}).hue[0].data);
}
BENCHMARK(BM_PrepareFrame)->Unit(benchmark::kMillisecond);

// What a new frame costs each evaluator before its first evaluation (the pixel codes of both
// images, and for a model with achromatic points the sheet's value): paid twice per tracking frame
// and three times per kind-accurate recognition. range(0): 0 the paper's model (hue only), 1 with
// achromatic points by value (kind accurate's models).
void BM_FitnessEvaluatorSetup(benchmark::State& state) {
  const auto& s = Scene();
  static const PhotoModel by_value = [&] {
    ModelOptions options;
    options.achromatic_points = AchromaticPoints::kValue;
    const ModelImagePair images =
        RenderIdealModelImages(DefaultModelCamera(), DemoShirt(), DefaultBackgroundRgb());
    return BuildPhotoModel(images.background_rgb, images.cloth_rgb, DefaultModelCamera(), options);
  }();
  const PhotoModel& model = state.range(0) == 0 ? s.model : by_value;
  s.prepared.Tone(0);  // computed once per frame, outside the evaluators
  s.prepared.Tone(1);
  for (auto _ : state) {
    const FitnessEvaluator fitness(model, s.prepared, FitnessOptions{});
    benchmark::DoNotOptimize(&fitness);
  }
}
BENCHMARK(BM_FitnessEvaluatorSetup)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// A whole recognition at the paper's settings (60 individuals, 12 bits, default stop rule).
void BM_RecognitionPaperSettings(benchmark::State& state) {
  const auto& s = Scene();
  const FitnessEvaluator fitness(s.model, s.prepared, FitnessOptions{});
  GeneticAlgorithm ga;
  uint64_t seed = 1;
  int64_t evaluations = 0;
  std::vector<double> wall_ms;  // per recognition: the target is the median
  for (auto _ : state) {
    const OptimizerSummary r = ga.Maximize([&](const Pose& p) { return fitness.F(p); },
                                           SearchSpace::PaperDefault(), seed++);
    evaluations += r.evaluations;
    wall_ms.push_back(1e3 * r.wall_seconds);
  }
  state.counters["evaluations/recognition"] =
      static_cast<double>(evaluations) / static_cast<double>(state.iterations());
  std::nth_element(wall_ms.begin(), wall_ms.begin() + wall_ms.size() / 2, wall_ms.end());
  state.counters["median_wall_ms"] = wall_ms[wall_ms.size() / 2];
}
BENCHMARK(BM_RecognitionPaperSettings)->Unit(benchmark::kMillisecond);

// A whole recognition by kind "accurate" with its defaults, on the same scene.
void BM_RecognitionAccurate(benchmark::State& state) {
  const auto& s = Scene();
  const FitnessEvaluator fitness(s.model, s.prepared, FitnessOptions{});
  uint64_t seed = 1;
  int64_t evaluations = 0;
  // The refinement on the same model, no feature seed: the search's cost alone.
  for (auto _ : state)
    evaluations += EstimateAccurate({fitness, fitness, SearchSpace::PaperDefault(), {}}, AccurateOptions{}, seed++)
                       .summary.evaluations;
  state.counters["evaluations/recognition"] =
      static_cast<double>(evaluations) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_RecognitionAccurate)->Unit(benchmark::kMillisecond);

// One GA generation at the paper's settings (60 individuals, 6 genes x 12 bits), with the real
// fitness and with a nearly free objective: the difference is what the fitness costs, the
// second alone is the GA's own bookkeeping (selection, crossover, mutation, decoding).
void GaGenerations(benchmark::State& state, const Objective& objective) {
  GaOptions options;
  options.population = 60;
  options.bits_per_gene = 12;
  options.max_generations = 50;
  options.stall_generations = 0;
  GeneticAlgorithm ga(options);
  uint64_t seed = 1;
  int64_t generations = 0;
  for (auto _ : state) generations += ga.Maximize(objective, SearchSpace::PaperDefault(), seed++).generations;
  state.counters["generations/s"] = benchmark::Counter(static_cast<double>(generations), benchmark::Counter::kIsRate);
  state.counters["s/generation"] = benchmark::Counter(
      static_cast<double>(generations), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_GaGeneration(benchmark::State& state) {
  const auto& s = Scene();
  const FitnessEvaluator fitness(s.model, s.prepared, FitnessOptions{});
  GaGenerations(state, [&](const Pose& p) { return fitness.F(p); });
}
BENCHMARK(BM_GaGeneration)->Unit(benchmark::kMillisecond);

void BM_GaGenerationBookkeeping(benchmark::State& state) {
  GaGenerations(state, [](const Pose& p) { return -(p[0] * p[0] + p[1] * p[1]); });
}
BENCHMARK(BM_GaGenerationBookkeeping)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace photomodel

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::AddCustomContext("git_commit", photomodel::build_info::GitCommit());
  benchmark::AddCustomContext("build_type", photomodel::build_info::kBuildType);
  benchmark::AddCustomContext("compiler", photomodel::build_info::kCompiler);
  benchmark::AddCustomContext("fitness_kernel_target", photomodel::FitnessKernelTarget());
  // The fast path once per instruction set this machine runs, to show what dispatch buys.
  for (int64_t target : photomodel::AvailableKernelTargets()) {
    benchmark::RegisterBenchmark(
        (std::string("BM_FitnessFastTarget/") + photomodel::KernelTargetName(target)).c_str(),
        [target](benchmark::State& state) {
          photomodel::ForceKernelTarget(target);
          photomodel::BM_FitnessFast(state);
          photomodel::ForceKernelTarget(0);
        });
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
