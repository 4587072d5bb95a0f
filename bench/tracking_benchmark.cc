// Tracking mode: frames per second of the multi-step GA (population carried between frames) on a
// rendered moving-cloth sequence, with the tracking error as counters.
#include <benchmark/benchmark.h>

#include <cmath>

#include "engine/moving_cloth.h"
#include "engine/pose_tracker.h"
#include "engine/synthetic_scene.h"

namespace photomodel {
namespace {

void BM_TrackingStep(benchmark::State& state) {
  static const std::vector<StereoFrame> frames = RenderMovingCloth(40);
  const PlanarCloth shirt = DemoShirt();
  const ModelImagePair images = RenderIdealModelImages(DefaultModelCamera(), shirt, DefaultBackgroundRgb());
  const PhotoModel model = BuildPhotoModel(images.background_rgb, images.cloth_rgb, DefaultModelCamera(), ModelOptions{});
  TrackingOptions options;
  options.generations_per_frame = static_cast<int>(state.range(0));
  double error_sum = 0, angle_sum = 0;
  int64_t measured = 0, steps = 0;
  for (auto _ : state) {
    state.PauseTiming();
    PoseTracker tracker(model, DefaultRig(), FitnessOptions{}, SearchSpace::PaperDefault(), options, 1);
    state.ResumeTiming();
    for (size_t i = 0; i < frames.size(); ++i) {
      const TrackingStep step = tracker.Step(frames[i].left_rgb, frames[i].right_rgb);
      ++steps;
      if (i >= 10) {  // after the start-up from a random population
        const Pose& truth = *frames[i].meta.ground_truth;
        error_sum += std::hypot(step.pose.x_mm - truth.x_mm, step.pose.y_mm - truth.y_mm);
        angle_sum += std::abs(InPlaneErrorDeg(step.pose, truth));
        ++measured;
      }
    }
  }
  state.counters["frames/s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
  state.counters["xy_error_mm"] = error_sum / static_cast<double>(measured);
  state.counters["in_plane_error_deg"] = angle_sum / static_cast<double>(measured);
}
BENCHMARK(BM_TrackingStep)->Arg(4)->Arg(8)->Arg(16)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace photomodel

BENCHMARK_MAIN();
