#include "engine/batch/batch_runner.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <utility>

#include "engine/batch/distributions.h"
#include "engine/batch/manifest.h"
#include "engine/batch/progress.h"
#include "engine/batch/results_store.h"
#include "engine/batch/run_directory.h"
#include "engine/batch/run_models.h"
#include "engine/batch/thread_pool.h"
#include "engine/batch/trial_method.h"
#include "engine/batch/trial_record.h"
#include "engine/error.h"
#include "engine/estimator.h"
#include "engine/optim/optimizer_factory.h"
#include "engine/rng.h"
#include "engine/truth_frame.h"

namespace photomodel {
namespace {

namespace fs = std::filesystem;

std::string DefaultDatasetHash(const ExperimentSpec& spec, const FrameSource& source,
                               const std::vector<FrameKey>& keys) {
  std::vector<std::string> names;
  for (const auto& k : keys) names.push_back(k.ToString());
  std::sort(names.begin(), names.end());
  std::string text = source.Describe() + "\n" + spec.dataset.dump() + "\n";
  for (const auto& n : names) text += n + "\n";
  return HexHash(HashString(text));
}

// Kind "accurate"'s own models and the fitness options they are evaluated with.
struct AccurateModel {
  RefinementModel model;
  FitnessOptions fitness;
};
// Per cloth, per model setting (RefineModelKey, SearchModelKey).
using RefineModels = std::map<std::string, std::map<std::string, AccurateModel>>;

std::string RefineModelKey(const AccurateOptions& o) {
  return o.refine_model.dump() + " " + o.refine_origin + " " + o.fitness.dump();
}
// The global stages' model: always in the paper's frame.
std::string SearchModelKey(const AccurateOptions& o) { return "search " + o.search_model.dump() + " " + o.fitness.dump(); }

// Frames prepared once, shared read-only by every trial on them, released after their last use.
class FrameCache {
 public:
  // `keep_images`: the colour images stay with the prepared frame (for the feature peer).
  FrameCache(FrameSource& source, std::mutex& source_mutex, const FitnessOptions& fitness,
             const std::map<std::string, PhotoModel>& models, const RefineModels& refine_models, bool keep_images)
      : source_(source), source_mutex_(source_mutex), fitness_(fitness), models_(models),
        refine_models_(refine_models), keep_images_(keep_images) {}

  void AddUse(const FrameKey& key) {
    auto& e = entries_[key.ToString()];
    if (!e) e = std::make_unique<Entry>();
    ++e->pending;
  }

  struct Use {
    std::shared_ptr<const FitnessEvaluator> fitness;
    std::optional<Pose> ground_truth;
    ClothSymmetry symmetry;
    std::shared_ptr<const StereoFrame> images;  // only with keep_images
    // The same frame on each refinement and search model of the cloth, by RefineModelKey and SearchModelKey.
    std::map<std::string, std::shared_ptr<const FitnessEvaluator>> refine;
  };

  Use Acquire(const FrameKey& key) {
    Entry& e = *entries_.at(key.ToString());
    std::lock_guard<std::mutex> lock(e.mutex);
    if (!e.fitness) {
      StereoFrame frame;
      {
        std::lock_guard<std::mutex> source_lock(source_mutex_);
        frame = source_.LoadFrame(key);
      }
      const PreparedFrame prepared = PrepareFrame(source_.Rig(), frame.left_rgb, frame.right_rgb,
                                                  fitness_.hue, key.ToString());
      e.fitness =
          std::make_shared<const FitnessEvaluator>(models_.at(key.cloth_id), prepared, fitness_);
      if (const auto it = refine_models_.find(key.cloth_id); it != refine_models_.end())
        for (const auto& [name, refine] : it->second)
          e.refine[name] = std::make_shared<const FitnessEvaluator>(refine.model.model, prepared, refine.fitness);
      e.ground_truth = GroundTruthInModelFrame(frame.meta, models_.at(key.cloth_id),
                                               source_.GetModelCamera(), key.ToString());
      e.symmetry = SymmetryInModelFrame(frame.meta, models_.at(key.cloth_id), source_.GetModelCamera());
      if (keep_images_) e.images = std::make_shared<const StereoFrame>(std::move(frame));
    }
    return Use{e.fitness, e.ground_truth, e.symmetry, e.images, e.refine};
  }

  void Release(const FrameKey& key) {
    Entry& e = *entries_.at(key.ToString());
    std::lock_guard<std::mutex> lock(e.mutex);
    if (--e.pending == 0) {
      e.fitness.reset();
      e.images.reset();
      e.refine.clear();
    }
  }

 private:
  struct Entry {
    std::mutex mutex;
    int pending = 0;
    std::shared_ptr<const FitnessEvaluator> fitness;
    std::optional<Pose> ground_truth;
    ClothSymmetry symmetry;
    std::shared_ptr<const StereoFrame> images;
    std::map<std::string, std::shared_ptr<const FitnessEvaluator>> refine;
  };
  FrameSource& source_;
  std::mutex& source_mutex_;
  const FitnessOptions& fitness_;
  const std::map<std::string, PhotoModel>& models_;
  const RefineModels& refine_models_;
  const bool keep_images_;
  std::map<std::string, std::unique_ptr<Entry>> entries_;  // filled before the run, then fixed
};

std::string ShardName(const Shard& s) {
  return std::to_string(s.index) + "/" + std::to_string(s.count);
}

}  // namespace

RunSummary RunExperiment(ExperimentSpec spec, FrameSource& source, const RunOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  if (options.out_dir.empty()) throw InputError("--out", "no run directory given");
  if (options.shard.count < 1 || options.shard.index < 0 ||
      options.shard.index >= options.shard.count)
    throw InputError("--shard", "expected 0 <= K < N");
  const std::vector<FrameKey> keys = source.Keys();
  ResolveConditions(spec, keys);
  const std::vector<TrialSpec> all_trials = ExpandTrials(spec, keys);
  const std::vector<SweepPoint> points = ExpandSweep(spec);
  const std::vector<DistributionTask> all_distributions = ExpandDistributions(spec, keys);
  const Json resolved = ExperimentSpecToJson(spec);
  const std::string spec_hash = SpecHash(spec);
  const std::string dataset_hash =
      options.dataset_hash.empty() ? DefaultDatasetHash(spec, source, keys) : options.dataset_hash;

  std::vector<const TrialSpec*> trials;
  for (const auto& t : all_trials)
    if (options.shard.Contains(t.index)) trials.push_back(&t);
  std::vector<const DistributionTask*> distributions;
  for (const auto& d : all_distributions)
    if (options.shard.Contains(d.index)) distributions.push_back(&d);

  RunPlan plan;
  plan.resolved_spec = resolved;
  plan.spec_hash = spec_hash;
  plan.dataset_hash = dataset_hash;
  plan.shard = ShardName(options.shard);
  for (const auto* t : trials) plan.trial_ids.push_back(t->trial_id);
  plan.new_manifest = ProvenanceJson();
  plan.new_manifest["format_version"] = 1;
  plan.new_manifest["experiment"] = spec.name;
  plan.new_manifest["spec_source"] = spec.source;
  plan.new_manifest["spec_hash"] = spec_hash;
  plan.new_manifest["dataset"] = source.Describe();
  plan.new_manifest["dataset_hash"] = dataset_hash;
  plan.new_manifest["shard"] = plan.shard;
  plan.new_manifest["total_trials"] = all_trials.size();
  plan.new_manifest["start_time"] = IsoTimeUtc();
  plan.new_manifest["end_time"] = nullptr;
  // Opened, locked and checked; earlier records recovered. Held until this function returns.
  RunDirectory run(options.out_dir, options.resume, plan, options.warn, options.claimed);
  const std::string dir = run.path();
  const std::string dist_dir = run.DistributionsDir();

  std::vector<const TrialSpec*> pending;
  for (const auto* t : trials)
    if (!run.Finished().count(t->trial_id)) pending.push_back(t);
  std::vector<const DistributionTask*> pending_distributions;
  for (const auto* d : distributions) {
    const auto names = d->FileNames(spec.distributions);
    if (!std::all_of(names.begin(), names.end(),
                     [&](const std::string& n) { return fs::exists(dist_dir + "/" + n); }))
      pending_distributions.push_back(d);
  }

  run.BeginSession(Json{{"start_time", IsoTimeUtc()},
                        {"jobs", options.jobs > 0 ? options.jobs : ThreadPool::DefaultThreads()},
                        {"host", HostName()},
                        {"pid", ::getpid()},
                        {"skipped", trials.size() - pending.size()}});

  // Photo-models: once per cloth that has work, under the reference condition; so is the feature
  // peer's model view, per cloth and sweep point of kind "features" or "accurate" with its
  // feature seed, and kind "accurate"'s refinement models.
  std::vector<std::optional<AccurateOptions>> accurate(points.size());
  for (size_t p = 0; p < points.size(); ++p)
    if (IsAccurateMethod(points[p].optimizer))
      accurate[p] = AccurateOptionsFromJson(JsonReader(points[p].optimizer, "resolved spec", "optimizer"));
  auto uses_features = [&](size_t p) {
    return IsFeatureMethod(points[p].optimizer) || (accurate[p] && accurate[p]->feature_seed);
  };
  bool features_used = false;
  for (size_t p = 0; p < points.size(); ++p) features_used = features_used || uses_features(p);
  std::map<std::string, PhotoModel> models;
  RefineModels refine_models;
  std::map<std::pair<std::string, int>, std::unique_ptr<FeaturePoseEstimator>> feature_estimators;
  std::mutex source_mutex;
  {
    std::set<std::string> cloths;
    for (const auto* t : pending) cloths.insert(t->frame.cloth_id);
    for (const auto* d : pending_distributions) cloths.insert(d->frame.cloth_id);
    for (const auto& cloth : cloths) {
      const ModelImagePair images = source.LoadModelImages(cloth, spec.model_reference);
      models[cloth] = BuildPhotoModel(images.background_rgb, images.cloth_rgb,
                                      source.GetModelCamera(), spec.model);
      models[cloth].Validate("photo-model of " + cloth + " (" + spec.model_reference.light_source +
                             ", " + LuxName(spec.model_reference.lux) + " lx)");
      for (size_t p = 0; p < points.size(); ++p) {
        if (IsFeatureMethod(points[p].optimizer))
          feature_estimators[{cloth, static_cast<int>(p)}] =
              MakeFeatureEstimator(points[p].optimizer, images, source.GetModelCamera(), spec.model);
        else if (uses_features(p))
          feature_estimators[{cloth, static_cast<int>(p)}] = std::make_unique<FeaturePoseEstimator>(
              images, source.GetModelCamera(), spec.model, *accurate[p]->feature_seed);
        if (!accurate[p]) continue;
        const std::string key = RefineModelKey(*accurate[p]);
        if (!refine_models[cloth].count(key))
          if (auto refine = BuildRefinementModel(images, source.GetModelCamera(), spec.model, *accurate[p])) {
            refine->model.Validate("refinement photo-model of " + cloth + " (" + key + ")");
            refine_models[cloth][key] = {std::move(*refine), AccurateFitnessOptions(spec.fitness, *accurate[p])};
          }
        const std::string search_key = SearchModelKey(*accurate[p]);
        if (!refine_models[cloth].count(search_key))
          if (auto search = BuildSearchModel(images, source.GetModelCamera(), spec.model, *accurate[p])) {
            search->model.Validate("search photo-model of " + cloth + " (" + search_key + ")");
            refine_models[cloth][search_key] = {std::move(*search), AccurateFitnessOptions(spec.fitness, *accurate[p])};
          }
      }
    }
  }
  WriteRunModels(dir, models, source.Rig());

  FrameCache cache(source, source_mutex, spec.fitness, models, refine_models, features_used);
  for (const auto* t : pending) cache.AddUse(t->frame);
  for (const auto* d : pending_distributions) cache.AddUse(d->frame);

  ProgressReporter progress(
      "run " + spec.name + (options.shard.count > 1 ? " shard " + ShardName(options.shard) : ""),
      trials.size() + distributions.size(),
      trials.size() - pending.size() + distributions.size() - pending_distributions.size(),
      options.terminal, options.log, options.log_interval_seconds);
  std::mutex status_mutex;
  size_t done = trials.size() - pending.size();
  auto last_status = std::chrono::steady_clock::now();

  RunSummary summary;
  summary.total = trials.size();
  summary.skipped = trials.size() - pending.size();
  {
    ThreadPool pool(options.jobs);
    // A distribution is queued right after the last trial on its frame, so that the frame's
    // prepared data is released early; the rest (frames without pending trials) at the end.
    std::map<std::string, std::vector<const DistributionTask*>> distributions_by_frame;
    for (const auto* d : pending_distributions)
      distributions_by_frame[d->frame.ToString()].push_back(d);
    auto submit_distributions = [&](const std::string& frame_id) {
      auto it = distributions_by_frame.find(frame_id);
      if (it == distributions_by_frame.end()) return;
      for (const auto* d : it->second) {
        pool.Submit([&, d] {
          const FrameCache::Use use = cache.Acquire(d->frame);
          ComputeDistribution(spec, *d, *use.fitness, use.ground_truth, dist_dir);
          cache.Release(d->frame);
          progress.Step();
        });
      }
      distributions_by_frame.erase(it);
    };
    for (size_t i = 0; i < pending.size(); ++i) {
      const TrialSpec* t = pending[i];
      pool.Submit([&, t] {
        const FrameCache::Use use = cache.Acquire(t->frame);
        if (use.ground_truth)
          spec.search.RequireContains(*use.ground_truth, t->frame.ToString() + ": ground truth");
        const SweepPoint& point = points[static_cast<size_t>(t->sweep_point)];
        const auto wall_start = std::chrono::steady_clock::now();
        const double cpu_start = ThreadCpuSeconds();
        EstimateResult result;
        if (IsFeatureMethod(point.optimizer)) {
          result = RunFeatureTrial({*feature_estimators.at({t->frame.cloth_id, t->sweep_point}), source.Rig(),
                                    *use.images, *use.fitness, spec.search, point.optimizer, t->seed});
        } else if (const auto& accurate_options = accurate[static_cast<size_t>(t->sweep_point)]) {
          const auto estimator = feature_estimators.find({t->frame.cloth_id, t->sweep_point});
          const std::string key = RefineModelKey(*accurate_options);
          const auto& cloth_models = refine_models[t->frame.cloth_id];  // filled before the run
          const auto own = cloth_models.find(key);
          const bool own_model = own != cloth_models.end();
          const std::string search_key = SearchModelKey(*accurate_options);
          const bool search_model = cloth_models.count(search_key) > 0;
          result = RunAccurateTrial({estimator == feature_estimators.end() ? nullptr : estimator->second.get(),
                                     source.Rig(), use.images.get(), *use.fitness,
                                     own_model ? *use.refine.at(key) : *use.fitness,
                                     own_model ? own->second.model.origin_mm : Eigen::Vector2d::Zero(), spec.search,
                                     point.optimizer, t->seed,
                                     search_model ? use.refine.at(search_key).get() : nullptr});
        } else {
          auto optimizer = MakeOptimizer(JsonReader(point.optimizer, "resolved spec", "optimizer"));
          result.summary = optimizer->Maximize([&](const Pose& p) { return use.fitness->F(p); },
                                               spec.search, t->seed);
          result.best = use.fitness->Evaluate(result.summary.best_pose);
        }
        TrialTiming timing;
        timing.cpu_seconds = ThreadCpuSeconds() - cpu_start;
        timing.wall_seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
        cache.Release(t->frame);
        // One evaluation at the truth, after the timing: the reference the search is scored against.
        const std::optional<double> f_truth =
            use.ground_truth ? std::optional<double>(use.fitness->F(*use.ground_truth)) : std::nullopt;
        const OrderedJson record = MakeTrialRecord(spec, *t, point, result, use.ground_truth, f_truth,
                                                   use.symmetry, models.at(t->frame.cloth_id), timing);
        run.Append(record.dump());
        progress.Step();
        std::lock_guard<std::mutex> lock(status_mutex);
        ++done;
        const auto now = std::chrono::steady_clock::now();
        if (std::chrono::duration<double>(now - last_status).count() >= 1.0) {
          last_status = now;
          run.UpdateStatus(done);
        }
      });
      if (i + 1 == pending.size() || !(pending[i + 1]->frame == t->frame))
        submit_distributions(t->frame.ToString());
    }
    for (const auto* d : pending_distributions) submit_distributions(d->frame.ToString());
    pool.Wait();
  }
  progress.Finish();
  summary.ran = pending.size();
  summary.distributions = pending_distributions.size();

  summary.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // Done: every planned trial exactly once, in expansion order, or a loud failure.
  run.Finalize(Json{{"ran", summary.ran}, {"wall_seconds", summary.wall_seconds}});
  return summary;
}

}  // namespace photomodel
