// One line of trials.jsonl (docs/run_directory.md): a finished trial, self-contained.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/json_reader.h"
#include "engine/pose.h"

namespace photomodel {

// One entry of a trial's `history`: [generation, evaluations, best_fitness, mean_fitness].
struct HistoryPoint {
  int generation = 0;
  int64_t evaluations = 0;
  double best_fitness = 0;
  double mean_fitness = 0;
};

// The trial's `model` object: the reference condition the photo-model was made under.
struct TrialModelInfo {
  std::string reference_light_source;
  double reference_lux = 0;
  int inner_count = 0;
  int outer_count = 0;
};

struct TrialRecord {
  std::string trial_id;
  std::string cloth;
  std::string light_source;
  double lux = 0;
  int repeat = 0;
  int trial = 0;
  std::string setting = "default";
  Json setting_values = Json::object();
  uint64_t seed = 0;
  std::string optimizer;
  Pose best_pose;
  double fitness = 0;
  double f_left = 0;
  double f_right = 0;
  bool recognized = false;
  std::optional<Pose> ground_truth;
  std::optional<double> translation_error_mm;
  std::optional<double> rotation_error_deg;
  std::optional<double> in_plane_error_deg;
  std::optional<double> depth_error_mm;
  std::optional<double> tilt_error_deg;
  std::optional<bool> correct;
  int generations = 0;
  int64_t evaluations = 0;
  std::string termination;
  double wall_seconds = 0;
  double cpu_seconds = 0;
  std::vector<HistoryPoint> history;
  TrialModelInfo model;
  int line = 0;  // 1-based line in trials.jsonl, for messages
};

// Parses one record. `reader` names the file and line ("RUN/trials.jsonl:12"); throws InputError
// naming the field and the expected type. Unknown fields are ignored (the format may grow).
// Required: trial_id, cloth, light_source, lux, best_pose, fitness; every other field may be
// absent (defaults above) but must have the documented type when present.
TrialRecord TrialRecordFromJson(const JsonReader& reader);

}  // namespace photomodel
