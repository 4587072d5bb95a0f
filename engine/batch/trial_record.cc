#include "engine/batch/trial_record.h"

#include <ctime>

namespace photomodel {
namespace {

OrderedJson PoseRecord(const Pose& p) {
  OrderedJson j;
  j["x_mm"] = p.x_mm;
  j["y_mm"] = p.y_mm;
  j["z_mm"] = p.z_mm;
  j["e1"] = p.e1;
  j["e2"] = p.e2;
  j["e3"] = p.e3;
  return j;
}

}  // namespace

double ThreadCpuSeconds() {
  timespec ts{};
  if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts) != 0) return 0;
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

OrderedJson MakeTrialRecord(const ExperimentSpec& spec, const TrialSpec& trial,
                            const SweepPoint& point, const EstimateResult& result,
                            const std::optional<Pose>& ground_truth, const PhotoModel& model,
                            const TrialTiming& timing) {
  const OptimizerSummary& s = result.summary;
  OrderedJson r;
  r["trial_id"] = trial.trial_id;
  r["cloth"] = trial.frame.cloth_id;
  r["light_source"] = trial.frame.condition.light_source;
  r["lux"] = trial.frame.condition.lux;
  r["repeat"] = trial.frame.repeat;
  r["trial"] = trial.trial;
  r["setting"] = point.name;
  r["setting_values"] = OrderedJson::parse(point.values.dump());
  r["seed"] = trial.seed;
  r["optimizer"] = point.optimizer.value("kind", "ga");
  r["best_pose"] = PoseRecord(s.best_pose);
  r["fitness"] = result.best.f;
  r["f_left"] = result.best.f_left;
  r["f_right"] = result.best.f_right;
  r["recognized"] = result.best.f >= spec.recognition_threshold;
  if (ground_truth) {
    const Pose& t = *ground_truth;
    const double te = TranslationErrorMm(s.best_pose, t);
    const double re = RotationErrorDeg(s.best_pose, t);
    r["ground_truth"] = PoseRecord(t);
    r["translation_error_mm"] = te;
    r["rotation_error_deg"] = re;
    r["in_plane_error_deg"] = InPlaneErrorDeg(s.best_pose, t);
    r["depth_error_mm"] = s.best_pose.z_mm - t.z_mm;
    r["tilt_error_deg"] = TiltDeg(s.best_pose) - TiltDeg(t);
    r["correct"] =
        te <= spec.pose_tolerance.translation_mm && re <= spec.pose_tolerance.rotation_deg;
  } else {
    for (const char* k : {"ground_truth", "translation_error_mm", "rotation_error_deg",
                          "in_plane_error_deg", "depth_error_mm", "tilt_error_deg", "correct"})
      r[k] = nullptr;
  }
  r["generations"] = s.generations;
  r["evaluations"] = s.evaluations;
  r["termination"] = ToString(s.termination);
  r["wall_seconds"] = timing.wall_seconds;
  r["cpu_seconds"] = timing.cpu_seconds;
  OrderedJson history = OrderedJson::array();
  if (spec.outputs.value("history", true))
    for (const auto& g : s.history)
      history.push_back(
          OrderedJson::array({g.generation, g.evaluations, g.best_fitness, g.mean_fitness}));
  r["history"] = std::move(history);
  OrderedJson m;
  m["reference_light_source"] = spec.model_reference.light_source;
  m["reference_lux"] = spec.model_reference.lux;
  m["inner_count"] = model.inner_count();
  m["outer_count"] = model.outer_count();
  r["model"] = std::move(m);
  r["index"] = trial.index;
  return r;
}

Json WithoutTimings(Json record) {
  record.erase("wall_seconds");
  record.erase("cpu_seconds");
  return record;
}

}  // namespace photomodel
