// The unknown physical parameters of a lab, as data: each one a JSON pointer into a "simulate"
// settings object (datasets/README.md, "Simulation spec") with bounds and the source that makes
// them plausible, or a "choice" among listed values (a lamp spectrum among the built-in ones).
// Read from a parameter-set file (format: docs/lab_fit.md; shipped:
// datasets/fit_parameters/paper_lab.json). At most kMaxFitParameters, so that a fit stays a fit.
#pragma once

#include <string>
#include <vector>

#include "engine/json_reader.h"

namespace photomodel {

inline constexpr size_t kMaxFitParameters = 6;

struct FitParameter {
  std::string name;     // for people: "stereo cameras' white-balance reference"
  std::string pointer;  // RFC 6901 JSON pointer into the simulate object: "/wrinkles/amplitude_mm"
  double lower = 0, upper = 0;  // a number in [lower, upper] (when `choices` is empty)
  std::vector<Json> choices;    // kind "choice": one of these values
  std::string source;           // why the range is physically plausible (datasheet, standard, ...)

  bool IsChoice() const { return !choices.empty(); }
  // The value at the unit coordinate u in [0, 1] the optimizer searches: lower + u (upper - lower),
  // or choice floor(u k) of k (u = 1 is the last).
  Json ValueAt(double u) const;
  // The unit coordinate of `value` (the centre of a choice's interval); NaN if it is no value of
  // this parameter.
  double UnitOf(const Json& value) const;
};

struct FitParameterSet {
  std::string path;         // where it was read from, for messages and provenance
  std::string description;
  // Settings held fixed during the fit, under the fitted keys (e.g. the model camera kept at its
  // defaults while the stereo cameras' white balance moves): merged over the command's --base.
  Json simulate = Json::object();
  std::vector<FitParameter> parameters;
};

// Parses and checks the file's own structure (keys, kinds, bounds in order, at most 6 parameters,
// pointer syntax, no pointer twice); InputError naming the file and field.
FitParameterSet FitParameterSetFromJson(const JsonReader& reader);
FitParameterSet ReadFitParameterSet(const std::string& path);
Json FitParameterSetToJson(const FitParameterSet& set);

// `base` with `value` written at `pointer`. Containers missing from `base` are created: an array
// copied whole from `resolved` (the same settings with every default spelled out, so
// "/camera/white_balance/gains/0" changes one gain and keeps the others), an object empty.
// InputError (naming `where`) when the pointer runs through a value that is not a container.
Json WithValueAt(const Json& base, const Json& resolved, const std::string& pointer,
                 const Json& value, const std::string& where);

// The simulate object with the parameters' values at unit coordinates `u` (one per parameter)
// written over `base`; `resolved` as for WithValueAt.
Json SimulateAt(const FitParameterSet& set, const Json& base, const Json& resolved,
                const std::vector<double>& u);

// Every parameter's pointer and range checked against the simulator: each bound and each choice,
// written over `base`, must be accepted by SimulationSettingsFromJson (so an unknown key or a value
// the simulator refuses is named now, with the parameter, not after an hour of fitting).
// `resolved` as for WithValueAt; `base_dir` resolves relative paths in the settings.
void CheckAgainstSimulator(const FitParameterSet& set, const Json& base, const Json& resolved,
                           const std::string& base_dir);

}  // namespace photomodel
