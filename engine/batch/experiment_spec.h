// A declarative experiment (experiments/README.md): which frames, which model, fitness and
// optimizer settings, sweeps, trials and outputs. Parsing validates everything before any work
// and reports every problem at once, each with its JSON path.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/fitness_options.h"
#include "engine/frame_source.h"
#include "engine/json_reader.h"
#include "engine/optim/optimizer.h"
#include "engine/photo_model.h"
#include "engine/scan.h"

namespace photomodel {

// Which frames of the dataset the experiment uses. An unset list means "all" (what the frame
// source has); ResolveConditions fills the lists in.
struct ConditionSelection {
  std::optional<std::vector<std::string>> cloths;
  std::optional<std::vector<std::string>> light_sources;
  std::optional<std::vector<double>> lux;
  std::optional<std::vector<int>> repeats;  // frame repeat indices; unset: every repeat found
};

// One named sweep axis: an optimizer setting and the values it takes.
struct SweepAxis {
  std::string name;  // an optimizer setting, e.g. "population"
  std::vector<Json> values;
};

// One of several optimizers compared in one run ("optimizers" in the spec).
struct NamedOptimizer {
  std::string name;  // [A-Za-z0-9_.-]+, part of the trial ids
  Json settings;     // resolved, with "kind"
};

struct PoseTolerance {
  double translation_mm = 20.0;  // a trial is "correct" when both errors are within these
  double rotation_deg = 10.0;
};

// Fitness distributions (the paper's Figs. 12-23) around the true pose, or around the best pose
// of a dedicated search when the frame has no ground truth.
struct DistributionSpec {
  bool enabled = false;
  ConditionSelection conditions;  // cloths, light sources, lux (repeat: first of `repeats`)
  bool xy = true;
  Axis x_offset_mm{-60, 60, 2};  // offsets from the base pose
  Axis y_offset_mm{-60, 60, 2};
  std::vector<RotationAxis> angle_axes = {RotationAxis::kZ};
  Axis angle_deg{-180, 180, 2};
};

struct ExperimentSpec {
  std::string source;  // where the spec came from (file name), for messages
  std::string name;
  Json dataset = Json::object();  // passed through to the frame source factory
  ConditionSelection conditions;
  Condition model_reference{"fluorescent", 700};  // the condition each cloth's model is made under
  ModelOptions model;
  FitnessOptions fitness;
  SearchSpace search = SearchSpace::PaperDefault();
  Json optimizer = Json{{"kind", "ga"}};  // resolved settings of MakeOptimizer (with "kind")
  std::vector<SweepAxis> sweep;
  // Named alternatives, each a sweep point "optimizer=<name>" (in name order); excludes a sweep.
  // `optimizer` is then the first one that searches (for the distributions' base search).
  std::vector<NamedOptimizer> optimizers;
  int trials = 10;  // per frame and sweep point
  uint64_t seed = 1;
  double recognition_threshold = 0.3;
  PoseTolerance pose_tolerance;
  DistributionSpec distributions;
  Json outputs = Json{{"report", false}};
};

// Parses and validates; throws InputError listing every problem ("<source>: <json path>: ...").
ExperimentSpec ParseExperimentSpec(const Json& json, const std::string& source);
ExperimentSpec LoadExperimentSpec(const std::string& path);

// The spec with every default filled in; parses back to the same spec.
Json ExperimentSpecToJson(const ExperimentSpec& spec);
// HashString of the canonical dump of ExperimentSpecToJson, as 16 hex digits.
std::string SpecHash(const ExperimentSpec& spec);

// Replaces "all" by what `keys` offers and checks that every chosen cloth, light source, lux level
// and repeat exists (and that each chosen combination has frames). Throws InputError listing every
// problem with its JSON path.
void ResolveConditions(ExperimentSpec& spec, const std::vector<FrameKey>& keys);

// The lux formatting used in keys and file names: "700".
std::string LuxName(double lux);

}  // namespace photomodel
