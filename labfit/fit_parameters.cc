#include "labfit/fit_parameters.h"

#include <algorithm>
#include <cmath>

#include "datasets/simulation_settings.h"
#include "engine/error.h"

namespace photomodel {
namespace {

using Pointer = Json::json_pointer;

Pointer ParsePointer(const std::string& text, const std::string& where) {
  if (text.empty() || text[0] != '/')
    throw InputError(where, "expected a JSON pointer into the simulate object, starting with '/' "
                            "(e.g. \"/wrinkles/amplitude_mm\"), got \"" + text + "\"");
  try {
    return Pointer(text);
  } catch (const Json::exception& e) {
    throw InputError(where, "not a valid JSON pointer (RFC 6901) \"" + text + "\": " + e.what());
  }
}

std::string ParameterWhere(const FitParameterSet& set, size_t i, const std::string& key) {
  return set.path + ": parameters[" + std::to_string(i) + "]" + (key.empty() ? "" : "." + key);
}

}  // namespace

Json FitParameter::ValueAt(double u) const {
  u = std::clamp(u, 0.0, 1.0);
  if (!IsChoice()) return lower + u * (upper - lower);
  const size_t k = choices.size();
  return choices[std::min(k - 1, static_cast<size_t>(std::floor(u * static_cast<double>(k))))];
}

double FitParameter::UnitOf(const Json& value) const {
  if (IsChoice()) {
    const auto it = std::find(choices.begin(), choices.end(), value);
    if (it == choices.end()) return NAN;
    return (static_cast<double>(it - choices.begin()) + 0.5) / static_cast<double>(choices.size());
  }
  if (!value.is_number()) return NAN;
  const double v = value.get<double>();
  if (!(v >= lower && v <= upper)) return NAN;
  return upper > lower ? (v - lower) / (upper - lower) : 0.5;
}

FitParameterSet FitParameterSetFromJson(const JsonReader& r) {
  r.RequireObject();
  r.RejectUnknownKeys({"description", "simulate", "parameters"});
  FitParameterSet set;
  set.path = r.Where();
  if (!set.path.empty() && set.path.back() == ':') set.path.pop_back();
  set.description = r.String("description", "");
  if (r.Has("simulate")) {
    r.Child("simulate").RequireObject();
    set.simulate = r.json()["simulate"];
  }
  const JsonReader list = r.ArrayMember("parameters");
  if (list.ArraySize() == 0) r.Fail("parameters", "expected at least one parameter to fit");
  if (list.ArraySize() > kMaxFitParameters)
    r.Fail("parameters", "expected at most " + std::to_string(kMaxFitParameters) +
                             " parameters (a lab fitted on more unknowns than that is a curve fit "
                             "to 120 cells, not a measurement), got " +
                             std::to_string(list.ArraySize()));
  for (size_t i = 0; i < list.ArraySize(); ++i) {
    const JsonReader p = list.Element(i);
    p.RequireObject();
    p.RejectUnknownKeys({"name", "pointer", "kind", "lower", "upper", "choices", "source"});
    FitParameter f;
    f.pointer = p.String("pointer");
    ParsePointer(f.pointer, p.Where("pointer"));
    f.name = p.String("name", f.pointer);
    f.source = p.String("source");
    if (f.source.empty()) p.Fail("source", "expected the source of the range (datasheet, standard, measurement)");
    const std::string kind = p.String("kind", "number");
    if (kind == "number") {
      if (p.Has("choices")) p.Fail("choices", "only a parameter of \"kind\": \"choice\" has choices");
      f.lower = p.Number("lower");
      f.upper = p.Number("upper");
      if (!std::isfinite(f.lower) || !std::isfinite(f.upper))
        p.Fail("lower", "expected finite bounds");
      if (!(f.lower < f.upper))
        p.Fail("upper", "expected lower < upper, got lower " + NumberText(f.lower) + ", upper " +
                            NumberText(f.upper) + (f.lower > f.upper ? " (reversed)" : ""));
    } else if (kind == "choice") {
      if (p.Has("lower") || p.Has("upper"))
        p.Fail("kind", "a \"choice\" parameter has \"choices\", not \"lower\"/\"upper\"");
      const JsonReader c = p.ArrayMember("choices");
      if (c.ArraySize() < 2) p.Fail("choices", "expected at least two values to choose among");
      for (size_t k = 0; k < c.ArraySize(); ++k) {
        const Json& v = c.Element(k).json();
        if (std::find(f.choices.begin(), f.choices.end(), v) != f.choices.end())
          p.Fail("choices", "value " + v.dump() + " is listed twice");
        f.choices.push_back(v);
      }
    } else {
      p.Fail("kind", "expected \"number\" or \"choice\", got \"" + kind + "\"");
    }
    for (const auto& other : set.parameters)
      if (other.pointer == f.pointer)
        p.Fail("pointer", "\"" + f.pointer + "\" is fitted twice in this set");
    set.parameters.push_back(std::move(f));
  }
  return set;
}

FitParameterSet ReadFitParameterSet(const std::string& path) {
  const Json json = ReadJsonFile(path, InputKind::kSpec);
  return FitParameterSetFromJson(JsonReader(json, path));
}

Json FitParameterSetToJson(const FitParameterSet& set) {
  Json parameters = Json::array();
  for (const auto& p : set.parameters) {
    Json j = {{"name", p.name}, {"pointer", p.pointer}};
    if (p.IsChoice()) {
      j["kind"] = "choice";
      j["choices"] = p.choices;
    } else {
      j["kind"] = "number";
      j["lower"] = p.lower;
      j["upper"] = p.upper;
    }
    j["source"] = p.source;
    parameters.push_back(j);
  }
  return Json{{"description", set.description}, {"simulate", set.simulate}, {"parameters", parameters}};
}

Json WithValueAt(const Json& base, const Json& resolved, const std::string& pointer,
                 const Json& value, const std::string& where) {
  const Pointer target = ParsePointer(pointer, where);
  std::vector<Pointer> chain;  // the containers on the way, outermost first
  for (Pointer p = target.parent_pointer(); !p.empty(); p = p.parent_pointer()) chain.push_back(p);
  std::reverse(chain.begin(), chain.end());
  Json out = base.is_null() ? Json::object() : base;
  for (const Pointer& p : chain) {
    if (out.contains(p)) {
      if (!out.at(p).is_structured())
        throw InputError(where, "\"" + pointer + "\" runs through \"" + p.to_string() +
                                    "\", which is " + JsonTypeName(out.at(p)) + ", not an object or array");
      continue;
    }
    const bool array_in_defaults = resolved.contains(p) && resolved.at(p).is_array();
    try {
      out[p] = array_in_defaults ? resolved.at(p) : Json::object();
    } catch (const Json::exception& e) {
      throw InputError(where, "cannot write \"" + pointer + "\": " + e.what());
    }
  }
  try {
    out[target] = value;
  } catch (const Json::exception& e) {
    throw InputError(where, "cannot write \"" + pointer + "\": " + e.what());
  }
  return out;
}

Json SimulateAt(const FitParameterSet& set, const Json& base, const Json& resolved,
                const std::vector<double>& u) {
  if (u.size() != set.parameters.size())
    throw std::logic_error("SimulateAt: one coordinate per parameter expected");
  Json out = base;
  for (size_t i = 0; i < u.size(); ++i)
    out = WithValueAt(out, resolved, set.parameters[i].pointer, set.parameters[i].ValueAt(u[i]),
                      ParameterWhere(set, i, "pointer"));
  return out;
}

void CheckAgainstSimulator(const FitParameterSet& set, const Json& base, const Json& resolved,
                           const std::string& base_dir) {
  for (size_t i = 0; i < set.parameters.size(); ++i) {
    const FitParameter& p = set.parameters[i];
    std::vector<Json> values = p.choices;
    if (!p.IsChoice()) values = {p.lower, p.upper};
    for (const Json& v : values) {
      const Json simulate = WithValueAt(base, resolved, p.pointer, v, ParameterWhere(set, i, "pointer"));
      try {
        SimulationSettingsFromJson(JsonReader(simulate, "simulate"), base_dir);
      } catch (const InputError& e) {
        throw InputError(ParameterWhere(set, i, p.IsChoice() ? "choices" : "pointer"),
                         "\"" + p.pointer + "\" = " + v.dump() +
                             " is not accepted by the simulator: " + e.what());
      }
    }
  }
}

}  // namespace photomodel
