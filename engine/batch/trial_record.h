// One line of trials.jsonl (docs/run_directory.md): a finished trial, self-contained. The runner
// writes it (MakeTrialRecord) and reports/ reads it (TrialRecordFromJson): one struct, one field
// order, so writer and reader cannot drift apart.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "engine/batch/experiment_spec.h"
#include "engine/batch/trial_expansion.h"
#include "engine/estimator.h"
#include "engine/json_reader.h"
#include "engine/pose.h"
#include "engine/truth_frame.h"

namespace photomodel {

using OrderedJson = nlohmann::ordered_json;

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
  // The frame and trial index without the setting: the records of two settings or two runs with
  // the same pair_key searched the same frame from the same seed (TrialSpec::pair_key).
  std::string pair_key;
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
  // The ground truth and the errors against it are all present or all absent (null).
  std::optional<Pose> ground_truth;
  // F of Eq. (2)-(4) at the ground truth on this trial's frame: the reference a search is scored
  // against (the report's runtime ECDF targets are fractions of it). Absent without a truth.
  std::optional<double> fitness_at_truth;
  // The cloth's symmetries (FrameMeta::symmetries_deg) and the one whose turn of the truth is
  // nearest the estimate: the errors below are against that equally true pose.
  std::vector<double> symmetries_deg;
  std::optional<double> symmetry_deg;
  // Where the cloth turns about, in the model's frame (ClothSymmetry::centre_mm; written with
  // symmetries only; records without it turn about the model's origin, as they were made).
  Eigen::Vector2d symmetry_centre_mm = Eigen::Vector2d::Zero();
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
  int64_t index = 0;  // position in the full expansion of the spec, orders merged shards
  int line = 0;       // not stored: 1-based line in trials.jsonl when read, for messages
};

// False for a method that gave no pose (termination "no_estimate"): its best_pose is a
// placeholder, to be left out of anything that scores poses.
bool HasEstimate(const TrialRecord& record);

// The record as one JSON object, fields in the documented order.
OrderedJson TrialRecordToJson(const TrialRecord& record);

// Parses one record. `reader` names the file and line ("RUN/trials.jsonl:12"); throws InputError
// naming the field and the expected type. Unknown fields are ignored (the format may grow).
// Required: trial_id, cloth, light_source, lux, best_pose, fitness; every other field may be
// absent (defaults above) but must have the documented type when present.
TrialRecord TrialRecordFromJson(const JsonReader& reader);

struct TrialTiming {
  double wall_seconds = 0;
  double cpu_seconds = 0;  // CLOCK_THREAD_CPUTIME_ID of the worker during the search
};

// The record of a trial the runner finished, as JSON (TrialRecordToJson).
OrderedJson MakeTrialRecord(const ExperimentSpec& spec, const TrialSpec& trial,
                            const SweepPoint& point, const EstimateResult& result,
                            const std::optional<Pose>& ground_truth,
                            std::optional<double> fitness_at_truth,
                            const ClothSymmetry& symmetry, const PhotoModel& model,
                            const TrialTiming& timing);

// The fields that depend on the machine and load (wall_seconds, cpu_seconds): equality of two runs
// is equality of records without them.
Json WithoutTimings(Json record);

// CPU time of the calling thread, in seconds.
double ThreadCpuSeconds();

}  // namespace photomodel
