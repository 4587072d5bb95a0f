// photomodel track: tracking mode on a frame sequence, the population carried from frame to frame
// (engine/pose_tracker.h), on the simulator's moving cloth, a dataset's frames of one cloth or
// pairs grabbed from live sources.
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <memory>

#include "apps/photomodel/cli_common.h"
#include "apps/photomodel/commands.h"
#include "apps/photomodel/live_input.h"
#include "datasets/frame_source_factory.h"
#include "datasets/image_io.h"
#include "datasets/moving_sequence.h"
#include "datasets/stereo_simulator.h"
#include "engine/accurate_estimator.h"
#include "engine/batch/trial_record.h"
#include "engine/error.h"
#include "engine/pose_json.h"
#include "engine/pose_tracker.h"
#include "engine/tracking_detection.h"
#include "engine/truth_frame.h"
#include "hw/camera/live_frame_source.h"

namespace photomodel::cli {
namespace {

struct TrackArgs {
  std::optional<std::string> simulate, dataset, cloth, light, fitness_options, out, model_light;
  std::optional<std::string> live, rig, model_background, model_cloth, model_camera;
  std::optional<double> lux, model_lux;
  std::optional<long long> frames, generations, warmup, seed, simulator_seed;
  std::string method = "ga";
  bool quiet = false;
};

// What is tracked: the frames in order, made, read or grabbed one at a time (a long sequence is
// never held whole), and what the model is made from. `frame(i)` is nullopt where a live source
// has ended (an image sequence's last file).
struct Sequence {
  std::string description;
  ModelImagePair model_images;
  ModelCamera model_camera;
  StereoRig rig;
  size_t frames = 0;  // at most
  std::function<std::optional<StereoFrame>(size_t)> frame;
};

// The condition the model photo was taken under: --model-light and --model-lux, by default the
// paper's (fluorescent 700 lx), as an experiment spec's model_reference.
Condition ModelReference(const TrackArgs& a) {
  return Condition{a.model_light.value_or("fluorescent"), a.model_lux.value_or(700)};
}

Sequence SimulatedSequence(const TrackArgs& a) {
  SimulationSettings settings;
  settings.cloths = {*a.simulate};
  if (a.simulator_seed) settings.seed = static_cast<uint64_t>(*a.simulator_seed);
  auto simulator = std::make_shared<StereoSimulator>(settings);
  const Condition condition{a.light.value_or("fluorescent"), a.lux.value_or(700)};
  Sequence s;
  s.description = "simulator, " + *a.simulate + " moving under " + condition.light_source + " at " +
                  std::to_string(static_cast<int>(condition.lux)) + " lx";
  s.model_images = simulator->RenderModelImages(*a.simulate, ModelReference(a));
  s.model_camera = simulator->GetModelCamera();
  s.rig = simulator->Rig();
  s.frames = static_cast<size_t>(a.frames.value_or(40));
  const int count = static_cast<int>(s.frames);
  s.frame = [simulator, cloth = *a.simulate, condition, count](size_t i) {
    return std::optional<StereoFrame>(
        RenderMovingFrame(*simulator, cloth, condition, static_cast<int>(i), count));
  };
  return s;
}

// The dataset's frames of --cloth (under --light and --lux when it has several conditions), in the
// order of their repeats.
Sequence DatasetSequence(const TrackArgs& a) {
  const std::string& cloth = Required(a.cloth, "--cloth");
  const Json spec{{"path", *a.dataset}};
  const std::shared_ptr<FrameSource> source = OpenFrameSource(JsonReader(spec, "--dataset"), "");
  std::vector<FrameKey> keys;
  std::vector<std::string> conditions;
  for (const FrameKey& k : source->Keys()) {
    if (k.cloth_id != cloth) continue;
    const std::string c =
        k.condition.light_source + "/" + std::to_string(static_cast<int>(k.condition.lux));
    if (std::find(conditions.begin(), conditions.end(), c) == conditions.end())
      conditions.push_back(c);
    if (a.light && k.condition.light_source != *a.light) continue;
    if (a.lux && k.condition.lux != *a.lux) continue;
    keys.push_back(k);
  }
  std::string listed;
  for (const std::string& c : conditions) listed += (listed.empty() ? "" : ", ") + c;
  if (conditions.empty())
    throw InputError("--cloth", "the dataset has no frames of \"" + cloth + "\"");
  if (keys.empty())
    throw InputError("--light/--lux",
                     "no frames of " + cloth + " under that condition; it has " + listed);
  for (const FrameKey& k : keys)
    if (!(k.condition == keys.front().condition))
      throw InputError("--light/--lux", cloth + " has frames under several conditions (" + listed +
                                            "): name one with --light and --lux");
  std::stable_sort(keys.begin(), keys.end(),
                   [](const FrameKey& x, const FrameKey& y) { return x.repeat < y.repeat; });
  if (a.frames && static_cast<size_t>(*a.frames) < keys.size())
    keys.resize(static_cast<size_t>(*a.frames));
  Sequence s;
  s.description = source->Describe() + ", the frames of " + cloth + " under " +
                  keys.front().condition.light_source + " " +
                  std::to_string(static_cast<int>(keys.front().condition.lux)) + " lx";
  s.model_images = source->LoadModelImages(cloth, ModelReference(a));
  s.model_camera = source->GetModelCamera();
  s.rig = source->Rig();
  s.frames = keys.size();
  s.frame = [source, keys](size_t i) {
    return std::optional<StereoFrame>(source->LoadFrame(keys[i]));
  };
  return s;
}

// Live stereo sources (--live LEFT,RIGHT: cameras, video files, image sequences; hw/README.md), the
// model from --model-background, --model-cloth and --model-camera. No ground truth. A grab that
// fails after the first frame ends the sequence (an image sequence's last file); on the first it
// is an error.
Sequence LiveSequence(const TrackArgs& a) {
  const StereoRig rig = LoadRig(Required(a.rig, "--rig"));
  Sequence s;
  s.model_images = ModelImagePair{ReadImageRgb8(Required(a.model_background, "--model-background")),
                                  ReadImageRgb8(Required(a.model_cloth, "--model-cloth"))};
  s.model_camera = LoadModelCamera(Required(a.model_camera, "--model-camera"));
  s.rig = rig;
  auto source = std::make_shared<LiveFrameSource>(OpenLiveCapture(*a.live), rig, s.model_camera);
  s.description = source->Describe();
  s.frames = static_cast<size_t>(a.frames.value_or(100));
  s.frame = [source](size_t i) -> std::optional<StereoFrame> {
    try {
      StereoFrame frame = source->LoadFrame(source->Keys().front());
      frame.meta.key.repeat = static_cast<int>(i);
      return frame;
    } catch (const InputError& e) {
      if (i == 0) throw;
      std::fprintf(stderr, "the live source ended after %zu frames: %s\n", i, e.what());
      return std::nullopt;
    }
  };
  return s;
}

int Track(const TrackArgs& a) {
  const FitnessOptions fitness_options = LoadFitnessOptions(a.fitness_options);
  const bool accurate = a.method == kAccurateMethodKind;
  const Sequence s = a.simulate ? SimulatedSequence(a)
                     : a.live   ? LiveSequence(a)
                                : DatasetSequence(a);
  const PhotoModel model = BuildPhotoModel(s.model_images.background_rgb, s.model_images.cloth_rgb,
                                           s.model_camera, ModelOptions{});
  TrackingOptions options;
  options.generations_per_frame =
      static_cast<int>(a.generations.value_or(options.generations_per_frame));
  options.refine = accurate;
  PoseTracker tracker(model, s.rig, fitness_options, SearchSpace::PaperDefault(), options,
                      static_cast<uint64_t>(a.seed.value_or(1)));
  // Kind accurate's refinement model, and the first frame detected (engine/tracking_detection.h),
  // as the tracking benchmark's argument 3 (bench/README.md, "Seventh round"). The tracker reports
  // in the refinement model's frame (TrackingAccurateOptions: the silhouette's origin), and the
  // poses written are moved back into the paper's, every other command's.
  const AccurateOptions accurate_options = TrackingAccurateOptions();
  std::optional<TrackingDetector> detector;
  std::optional<RefinementModel> refine;
  if (accurate) {
    detector.emplace(s.model_images, s.model_camera, model, fitness_options, accurate_options,
                     SearchSpace::PaperDefault(), static_cast<uint64_t>(a.seed.value_or(1)));
    refine = detector->refinement_model();
    if (refine)
      tracker.SetRefinementModel(*refine,
                                 AccurateFitnessOptions(fitness_options, accurate_options));
  }
  const int warmup = static_cast<int>(a.warmup.value_or(10));
  if (!a.quiet)
    std::fprintf(stderr, "tracking up to %zu frames: %s; method %s, %d generations per frame\n", s.frames,
                 s.description.c_str(), a.method.c_str(), options.generations_per_frame);
  // Opened before the first frame, so a path that cannot be written costs no tracking; a line per
  // frame, flushed, so an interrupted run keeps the frames it did.
  std::ofstream out_file;
  if (a.out && *a.out != "-") {
    out_file.open(*a.out, std::ios::binary | std::ios::trunc);
    if (!out_file) throw InputError(*a.out, "cannot write file");
  }
  std::ostream* lines = !a.out ? nullptr : *a.out == "-" ? &std::cout : &out_file;
  FILE* summary = a.out && *a.out == "-" ? stderr : stdout;  // stdout holds the lines then
  double cpu_total = 0, te_sum = 0, re_sum = 0;
  int measured = 0, with_truth = 0;
  size_t tracked = 0;
  for (size_t i = 0; i < s.frames; ++i) {
    const std::optional<StereoFrame> next = s.frame(i);
    if (!next) break;
    const StereoFrame& frame = *next;
    ++tracked;
    const double cpu_start = ThreadCpuSeconds();
    if (i == 0 && detector)
      tracker.SetInitialPoses(detector->Detect(s.rig, frame.left_rgb, frame.right_rgb));
    const TrackingStep step = tracker.Step(frame.left_rgb, frame.right_rgb);
    const double cpu = ThreadCpuSeconds() - cpu_start;
    cpu_total += cpu;
    // The step's pose is in the refinement model's frame; the line's in the paper's.
    const Pose pose = refine ? WithModelOrigin(step.pose, -refine->origin_mm) : step.pose;
    Json line{{"frame", i},
              {"key", frame.meta.key.ToString()},
              {"pose", PoseToJson(pose)},
              {"fitness", step.fitness},
              {"evaluations", step.evaluations},
              {"cpu_ms", 1e3 * cpu}};
    // Errors in the step's frame, as the tracking benchmark's: a symmetric cloth (the plain towel:
    // 180 degrees) is as right turned by its symmetry about its centre (ClothSymmetry).
    const PhotoModel& step_model = refine ? refine->model : model;
    std::optional<Pose> truth =
        GroundTruthInModelFrame(frame.meta, step_model, s.model_camera, frame.meta.key.ToString());
    if (truth)
      truth = NearestSymmetricTruth(step.pose, *truth,
                                    SymmetryInModelFrame(frame.meta, step_model, s.model_camera));
    if (truth) {
      ++with_truth;
      const double te = TranslationErrorMm(step.pose, *truth),
                   re = RotationErrorDeg(step.pose, *truth);
      line["translation_error_mm"] = te;
      line["rotation_error_deg"] = re;
      if (static_cast<int>(i) >= warmup) {
        te_sum += te;
        re_sum += re;
        ++measured;
      }
    }
    if (lines && !(*lines << line.dump() << std::endl))
      throw InputError(*a.out, "write failed (disk full?)");
    if (!a.quiet) {
      std::fprintf(stderr, "frame %3zu  F %.4f  %s", i, step.fitness, ToString(pose).c_str());
      if (truth)
        std::fprintf(stderr, "  te %.2f mm  re %.2f deg",
                     line["translation_error_mm"].get<double>(),
                     line["rotation_error_deg"].get<double>());
      std::fprintf(stderr, "  %.1f ms\n", 1e3 * cpu);
    }
  }
  std::fprintf(summary,
               "%zu frames, %.1f frames/s (CPU of the tracking steps, the first frame's detection "
               "included)\n",
               tracked, static_cast<double>(tracked) / cpu_total);
  if (measured > 0)
    std::fprintf(summary,
                 "mean error after the first %d frames: translation %.2f mm, rotation %.2f deg\n",
                 warmup, te_sum / measured, re_sum / measured);
  else if (with_truth > 0)
    std::fprintf(summary, "every frame is within the first %d (--warmup): no mean errors\n",
                 warmup);
  else
    std::fprintf(summary, "the frames have no ground truth: no errors\n");
  return kExitOk;
}

}  // namespace

Command AddTrackCommand(CLI::App& parent) {
  CLI::App* cmd = parent.add_subcommand("track", "track a moving cloth over a frame sequence");
  cmd->footer(
      "Tracking mode: the GA's population is carried from frame to frame and runs a few "
      "generations "
      "on each (engine/pose_tracker.h). --method ga (default) is that alone, the paper's real-time "
      "multi-step GA; --method accurate also refines each frame on the continuous fitness of kind "
      "accurate's refinement model, from the GA's best or the pose extrapolated from the last two, "
      "and finds the cloth on the first frame with the feature peer, or where it finds nothing "
      "with "
      "the single-shot accurate pipeline (docs/ga.md, bench/README.md). "
      "Frames: --simulate CLOTH renders the simulator's plain lab with the cloth moving (80 mm "
      "across, a 30 degree turn; datasets/moving_sequence.h), or --dataset DIR --cloth ID takes a "
      "dataset's frames of one cloth in the order of their repeats (the model from its model "
      "images under --model-light and --model-lux, default fluorescent 700 lx, the paper's), or "
      "--live LEFT,RIGHT grabs them from cameras, video files or image sequences (the model from "
      "--model-background, --model-cloth, --model-camera; no ground truth). Per "
      "frame, a JSON line (frame, key, pose, fitness, "
      "evaluations, cpu_ms, and with a ground truth translation_error_mm and rotation_error_deg, "
      "against the truth or a symmetric cloth's turn of it) goes to --out; progress to stderr; the "
      "frame rate and mean errors to stdout. Poses are in the photo-model's frame (the paper's: "
      "origin at S_in's centroid); with --method accurate the errors are measured in its "
      "refinement "
      "model's frame (origin at the silhouette's centroid), as the tracking benchmark's.");
  auto a = std::make_shared<TrackArgs>();
  CLI::Option* simulate =
      cmd->add_option("--simulate", a->simulate,
                      "a catalog cloth (No.1 ... No.12) moving in the simulator")
          ->type_name("CLOTH");
  CLI::Option* dataset =
      cmd->add_option("--dataset", a->dataset, "a dataset directory (datasets/README.md)")
          ->type_name("DIR");
  CLI::Option* live = AddLive(*cmd, a->live);
  live->description(
      "track frames grabbed from live sources (v4l2:N, gst:PIPELINE, images:PATTERN, file:VIDEO; "
      "hw/README.md) with --rig and the model images; up to --frames (default 100), or until an "
      "image sequence or video ends");
  simulate->excludes(dataset)->excludes(live);
  dataset->excludes(live);
  CLI::Option* rig =
      AddInputFile(*cmd, "--rig", a->rig, InputKind::kRig, "with --live: the stereo rig JSON");
  CLI::Option* background =
      AddImageFile(*cmd, "--model-background", a->model_background,
                   "with --live: the model camera's image of the empty table");
  CLI::Option* cloth_image =
      AddImageFile(*cmd, "--model-cloth", a->model_cloth, "with --live: its image with the cloth");
  CLI::Option* camera = AddInputFile(*cmd, "--model-camera", a->model_camera, InputKind::kRig,
                                     "with --live: the model camera JSON");
  for (CLI::Option* o : {rig, background, cloth_image, camera}) {
    o->needs(live);
    live->needs(o);
  }
  cmd->add_option("--cloth", a->cloth, "with --dataset: the cloth whose frames are tracked")
      ->type_name("ID")
      ->needs(dataset);
  cmd->add_option("--light", a->light, "the light source (default with --simulate: fluorescent)")
      ->type_name("NAME");
  AddNumber(*cmd, "--lux", a->lux, 0, 1e6, true, "the illuminance (default with --simulate: 700)");
  cmd->add_option("--model-light", a->model_light,
                  "the light the model photo was taken under (default fluorescent)")
      ->type_name("NAME");
  AddNumber(*cmd, "--model-lux", a->model_lux, 0, 1e6, true, "its illuminance (default 700)");
  AddInteger(*cmd, "--frames", a->frames, 1, 100000,
             "frames to track (default with --simulate: 40; with --dataset: all of them)");
  AddInteger(*cmd, "--generations-per-frame", a->generations, 1, 10000,
             "GA generations on each frame (default 8)");
  AddInteger(*cmd, "--warmup", a->warmup, 0, 100000,
             "frames left out of the mean errors, while the tracker locks on (default 10)");
  cmd->add_option("--method", a->method, "ga (default) or accurate (see above)")
      ->type_name("NAME")
      ->check(CLI::IsMember({"ga", kAccurateMethodKind}));
  AddFitnessOptionsFile(*cmd, a->fitness_options);
  AddSeed(*cmd, a->seed, "random seed of the GA (default 1)");
  AddInteger(
      *cmd, "--simulator-seed", a->simulator_seed, 0, std::numeric_limits<long long>::max(),
      "with --simulate: the seed of the simulator's noise and scene (default 1, the benchmark's)")
      ->needs(simulate);
  cmd->add_option("--out", a->out, "write the per-frame JSON lines here (- for stdout)")
      ->type_name("FILE.jsonl");
  AddQuiet(*cmd, a->quiet, "no per-frame progress on stderr");
  return {cmd, [a] {
            if (!a->simulate && !a->dataset && !a->live)
              throw InputError("track",
                               "expected --simulate CLOTH, --dataset DIR or --live LEFT,RIGHT");
            return Track(*a);
          }};
}

}  // namespace photomodel::cli
