#include "reports/trial_record.h"

#include <cmath>

#include "engine/error.h"
#include "engine/pose_json.h"

namespace photomodel {
namespace {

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

TrialRecord TrialRecordFromJson(const JsonReader& r) {
  r.RequireObject();
  TrialRecord t;
  t.trial_id = r.String("trial_id");
  t.cloth = r.String("cloth");
  t.light_source = r.String("light_source");
  t.lux = r.NumberIn("lux", 0, NAN);
  t.repeat = r.IntegerIn("repeat", 0, 1 << 30, 0);
  t.trial = r.IntegerIn("trial", 0, 1 << 30, 0);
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
  return t;
}

}  // namespace photomodel
