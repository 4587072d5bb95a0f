#include "engine/batch/trial_record.h"

#include <cmath>
#include <ctime>

#include "engine/pose_json.h"
#include "engine/truth_frame.h"

namespace photomodel {
namespace {

// Pose fields in the documented order (PoseToJson sorts its keys).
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

template <typename T>
OrderedJson OrNull(const std::optional<T>& value) {
  return value ? OrderedJson(*value) : OrderedJson(nullptr);
}

std::optional<double> OptionalNumber(const JsonReader& r, const std::string& key) {
  if (!r.Has(key)) return std::nullopt;
  return r.Number(key);
}

int64_t Int64(const JsonReader& r, const std::string& key, int64_t fallback) {
  if (!r.Has(key)) return fallback;
  const Json& j = r.json()[key];
  if (!j.is_number_integer()) r.Fail(key, "expected an integer, got " + j.dump());
  return j.get<int64_t>();
}

uint64_t Seed(const JsonReader& r) {
  if (!r.Has("seed")) return 0;
  const Json& j = r.json()["seed"];
  if (j.is_number_unsigned()) return j.get<uint64_t>();
  if (j.is_number_integer()) return static_cast<uint64_t>(j.get<int64_t>());
  r.Fail("seed", "expected a non-negative integer, got " + j.dump());
}

std::vector<HistoryPoint> History(const JsonReader& r) {
  std::vector<HistoryPoint> history;
  if (!r.Has("history")) return history;
  const Json& array = r.json()["history"];
  if (!array.is_array())
    r.Fail("history", "expected an array of [generation, evaluations, best, mean]");
  const size_t n = array.size();
  history.reserve(n);
  for (size_t i = 0; i < n; ++i) {
    const Json& entry = array[i];
    const std::string key = "history[" + std::to_string(i) + "]";
    if (!entry.is_array() || entry.size() < 3)
      r.Fail(key, "expected [generation, evaluations, best_fitness, mean_fitness]");
    for (size_t k = 0; k < entry.size() && k < 4; ++k)
      if (!entry[k].is_number() || !std::isfinite(entry[k].get<double>()))
        r.Fail(key + "[" + std::to_string(k) + "]", "expected a finite number");
    HistoryPoint p;
    p.generation = static_cast<int>(entry[0].get<double>());
    p.evaluations = static_cast<int64_t>(entry[1].get<double>());
    p.best_fitness = entry[2].get<double>();
    p.mean_fitness = entry.size() > 3 ? entry[3].get<double>() : std::nan("");
    history.push_back(p);
  }
  return history;
}

}  // namespace

bool HasEstimate(const TrialRecord& record) {
  return record.termination != ToString(TerminationReason::kNoEstimate);
}

OrderedJson TrialRecordToJson(const TrialRecord& t) {
  OrderedJson r;
  r["trial_id"] = t.trial_id;
  r["pair_key"] = t.pair_key;
  r["cloth"] = t.cloth;
  r["light_source"] = t.light_source;
  r["lux"] = t.lux;
  r["repeat"] = t.repeat;
  r["trial"] = t.trial;
  r["setting"] = t.setting;
  r["setting_values"] = OrderedJson::parse(t.setting_values.dump());
  r["seed"] = t.seed;
  r["optimizer"] = t.optimizer;
  r["best_pose"] = PoseRecord(t.best_pose);
  r["fitness"] = t.fitness;
  r["f_left"] = t.f_left;
  r["f_right"] = t.f_right;
  r["recognized"] = t.recognized;
  r["ground_truth"] = t.ground_truth ? PoseRecord(*t.ground_truth) : OrderedJson(nullptr);
  r["fitness_at_truth"] = OrNull(t.fitness_at_truth);
  r["symmetries_deg"] = t.symmetries_deg;
  r["symmetry_deg"] = OrNull(t.symmetry_deg);
  if (!t.symmetries_deg.empty())
    r["symmetry_centre_mm"] = {t.symmetry_centre_mm.x(), t.symmetry_centre_mm.y()};
  r["translation_error_mm"] = OrNull(t.translation_error_mm);
  r["rotation_error_deg"] = OrNull(t.rotation_error_deg);
  r["in_plane_error_deg"] = OrNull(t.in_plane_error_deg);
  r["depth_error_mm"] = OrNull(t.depth_error_mm);
  r["tilt_error_deg"] = OrNull(t.tilt_error_deg);
  r["correct"] = OrNull(t.correct);
  r["generations"] = t.generations;
  r["evaluations"] = t.evaluations;
  r["termination"] = t.termination;
  r["wall_seconds"] = t.wall_seconds;
  r["cpu_seconds"] = t.cpu_seconds;
  OrderedJson history = OrderedJson::array();
  for (const auto& g : t.history)
    history.push_back(
        OrderedJson::array({g.generation, g.evaluations, g.best_fitness, g.mean_fitness}));
  r["history"] = std::move(history);
  OrderedJson m;
  m["reference_light_source"] = t.model.reference_light_source;
  m["reference_lux"] = t.model.reference_lux;
  m["inner_count"] = t.model.inner_count;
  m["outer_count"] = t.model.outer_count;
  r["model"] = std::move(m);
  r["index"] = t.index;
  return r;
}

TrialRecord TrialRecordFromJson(const JsonReader& r) {
  r.RequireObject();
  TrialRecord t;
  t.trial_id = r.String("trial_id");
  t.cloth = r.String("cloth");
  t.light_source = r.String("light_source");
  t.lux = r.NumberIn("lux", 0, NAN);
  t.repeat = r.IntegerIn("repeat", 0, 1 << 30, 0);
  t.trial = r.IntegerIn("trial", 0, 1 << 30, 0);
  // Records written before pair keys existed: the key is the frame and the trial index.
  t.pair_key = r.String("pair_key", t.cloth + "/" + t.light_source + "/" + LuxName(t.lux) +
                                         "lx/r" + std::to_string(t.repeat) + "/t" +
                                         std::to_string(t.trial));
  t.setting = r.String("setting", "default");
  if (r.Has("setting_values")) t.setting_values = r.Child("setting_values").json();
  t.seed = Seed(r);
  t.optimizer = r.String("optimizer", "");
  t.best_pose = PoseFromJson(r.Child("best_pose"));
  t.fitness = r.Number("fitness");
  t.f_left = r.Number("f_left", NAN);
  t.f_right = r.Number("f_right", NAN);
  t.recognized = r.Bool("recognized", false);
  if (r.Has("ground_truth")) t.ground_truth = PoseFromJson(r.Child("ground_truth"));
  if (r.Has("symmetries_deg")) t.symmetries_deg = r.NumberArray("symmetries_deg");
  if (r.Has("symmetry_centre_mm")) {
    const std::vector<double> c = r.NumberArray("symmetry_centre_mm", 2);
    t.symmetry_centre_mm = Eigen::Vector2d(c[0], c[1]);
  }
  t.fitness_at_truth = OptionalNumber(r, "fitness_at_truth");
  t.symmetry_deg = OptionalNumber(r, "symmetry_deg");
  t.translation_error_mm = OptionalNumber(r, "translation_error_mm");
  t.rotation_error_deg = OptionalNumber(r, "rotation_error_deg");
  t.in_plane_error_deg = OptionalNumber(r, "in_plane_error_deg");
  t.depth_error_mm = OptionalNumber(r, "depth_error_mm");
  t.tilt_error_deg = OptionalNumber(r, "tilt_error_deg");
  if (r.Has("correct")) t.correct = r.Bool("correct");
  t.generations = r.IntegerIn("generations", 0, 1 << 30, 0);
  t.evaluations = Int64(r, "evaluations", 0);
  t.termination = r.String("termination", "");
  t.wall_seconds = r.NumberIn("wall_seconds", 0, NAN, 0);
  t.cpu_seconds = r.NumberIn("cpu_seconds", 0, NAN, 0);
  t.history = History(r);
  if (r.Has("model")) {
    const JsonReader m = r.Child("model");
    t.model.reference_light_source = m.String("reference_light_source", "");
    t.model.reference_lux = m.Number("reference_lux", 0);
    t.model.inner_count = m.IntegerIn("inner_count", 0, 1 << 30, 0);
    t.model.outer_count = m.IntegerIn("outer_count", 0, 1 << 30, 0);
  }
  t.index = Int64(r, "index", 0);
  return t;
}

double ThreadCpuSeconds() {
  timespec ts{};
  if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts) != 0) return 0;
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

OrderedJson MakeTrialRecord(const ExperimentSpec& spec, const TrialSpec& trial,
                            const SweepPoint& point, const EstimateResult& result,
                            const std::optional<Pose>& ground_truth,
                            std::optional<double> fitness_at_truth,
                            const ClothSymmetry& symmetry, const PhotoModel& model,
                            const TrialTiming& timing) {
  const OptimizerSummary& s = result.summary;
  TrialRecord r;
  r.trial_id = trial.trial_id;
  r.pair_key = trial.pair_key;
  r.cloth = trial.frame.cloth_id;
  r.light_source = trial.frame.condition.light_source;
  r.lux = trial.frame.condition.lux;
  r.repeat = trial.frame.repeat;
  r.trial = trial.trial;
  r.setting = point.name;
  r.setting_values = point.values;
  r.seed = trial.seed;
  r.optimizer = point.optimizer.value("kind", "ga");
  r.best_pose = s.best_pose;
  r.fitness = result.best.f;
  r.f_left = result.best.f_left;
  r.f_right = result.best.f_right;
  // A method that gave no pose (result.found false) recognised nothing, whatever its placeholder scores.
  r.recognized = result.found && result.best.f >= spec.recognition_threshold;
  if (ground_truth) {
    r.ground_truth = *ground_truth;
    r.fitness_at_truth = fitness_at_truth;
    r.symmetries_deg = symmetry.turns_deg;
    r.symmetry_centre_mm = symmetry.centre_mm;
    // Of the truth and its symmetric turns, the one nearest the estimate in rotation.
    double best_turn = 0;
    const Pose truth =
        NearestSymmetricTruth(s.best_pose, *ground_truth, symmetry, &best_turn);
    r.symmetry_deg = best_turn;
    r.translation_error_mm = TranslationErrorMm(s.best_pose, truth);
    r.rotation_error_deg = RotationErrorDeg(s.best_pose, truth);
    r.in_plane_error_deg = InPlaneErrorDeg(s.best_pose, truth);
    r.depth_error_mm = s.best_pose.z_mm - truth.z_mm;
    r.tilt_error_deg = TiltDeg(s.best_pose) - TiltDeg(truth);
    r.correct = result.found && *r.translation_error_mm <= spec.pose_tolerance.translation_mm &&
                *r.rotation_error_deg <= spec.pose_tolerance.rotation_deg;
  }
  r.generations = s.generations;
  r.evaluations = s.evaluations;
  r.termination = ToString(s.termination);
  r.wall_seconds = timing.wall_seconds;
  r.cpu_seconds = timing.cpu_seconds;
  if (spec.outputs.value("history", true))
    for (const auto& g : s.history)
      r.history.push_back({g.generation, g.evaluations, g.best_fitness, g.mean_fitness});
  r.model = {spec.model_reference.light_source, spec.model_reference.lux, model.inner_count(),
             model.outer_count()};
  r.index = trial.index;
  return TrialRecordToJson(r);
}

Json WithoutTimings(Json record) {
  record.erase("wall_seconds");
  record.erase("cpu_seconds");
  return record;
}

}  // namespace photomodel
