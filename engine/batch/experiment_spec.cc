#include "engine/batch/experiment_spec.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <set>

#include "engine/error.h"
#include "engine/batch/trial_method.h"
#include "engine/rng.h"
#include "engine/scan.h"

namespace photomodel {
namespace {

const std::vector<std::string> kTopLevelKeys = {"$schema",
                                                "name",
                                                "description",
                                                "dataset",
                                                "conditions",
                                                "model",
                                                "fitness",
                                                "search",
                                                "optimizer",
                                                "sweep",
                                                "optimizers",
                                                "trials",
                                                "seed",
                                                "recognition_threshold",
                                                "pose_tolerance",
                                                "distributions",
                                                "outputs"};

std::string JoinPath(const std::string& parent, const std::string& key) {
  if (parent.empty()) return key;
  if (!key.empty() && key[0] == '[') return parent + key;
  std::string out = parent;
  out.append(".").append(key);
  return out;
}

std::string IndexPath(const std::string& parent, size_t index) {
  std::string out = parent;
  out.append("[").append(std::to_string(index)).append("]");
  return out;
}

// Every problem found, each "source: json.path: what".
class Problems {
 public:
  explicit Problems(std::string source) : source_(std::move(source)) {}
  void Add(const std::string& path, const std::string& what) {
    list_.push_back(path.empty() ? source_ + ": " + what : source_ + ": " + path + ": " + what);
  }
  // Runs `f`, recording an InputError instead of throwing; returns whether `f` succeeded.
  bool Check(const std::function<void()>& f) {
    try {
      f();
      return true;
    } catch (const InputError& e) {
      list_.push_back(e.what());
      return false;
    }
  }
  size_t size() const { return list_.size(); }
  void ThrowIfAny() const {
    if (list_.empty()) return;
    std::string message = std::to_string(list_.size()) +
                          (list_.size() == 1 ? " problem" : " problems") + " in experiment spec " +
                          source_ + ":";
    for (const auto& p : list_) message += "\n  " + p;
    throw InputError(message);
  }
  const std::string& source() const { return source_; }

 private:
  std::string source_;
  std::vector<std::string> list_;
};

void RejectUnknown(Problems& problems, const Json& object, const std::string& path,
                   const std::vector<std::string>& allowed) {
  for (const auto& item : object.items()) {
    if (std::find(allowed.begin(), allowed.end(), item.key()) != allowed.end()) continue;
    std::string message = "unknown key \"" + item.key() + "\"";
    if (auto near = NearestName(item.key(), allowed))
      message += " (did you mean \"" + *near + "\"?)";
    problems.Add(JoinPath(path, item.key()), message);
  }
}

bool ExpectType(Problems& problems, const Json& j, const std::string& path, bool ok,
                const std::string& expected) {
  if (ok) return true;
  const bool scalar =
      j.is_number() || j.is_boolean() || (j.is_string() && j.get<std::string>().size() < 40);
  problems.Add(path, "expected " + expected + ", got " + (scalar ? j.dump() : JsonTypeName(j)));
  return false;
}

// Parses an object of engine options field by field (so that every bad field is reported, not
// only the first), then as a whole (for rules between fields). `base` is merged into every
// single-field object (e.g. the optimizer's "kind"); keys in `skip` are not options.
template <typename Parse>
bool CheckFieldwise(Problems& problems, const Json& object, const std::string& path,
                    const Json& base, const std::vector<std::string>& skip, Parse parse) {
  const size_t before = problems.size();
  Json whole = base;
  for (const auto& item : object.items()) {
    if (std::find(skip.begin(), skip.end(), item.key()) != skip.end()) continue;
    if (base.contains(item.key())) continue;
    Json single = base;
    single[item.key()] = item.value();
    problems.Check([&] { parse(JsonReader(single, problems.source(), path)); });
    whole[item.key()] = item.value();
  }
  if (problems.size() != before) return false;
  return problems.Check([&] { parse(JsonReader(whole, problems.source(), path)); });
}

// Checks an optimizer object field by field against its kind ("ga" when absent) and merges what
// is written into *raw; *kind_ok is false when the kind itself is unknown.
bool CheckOptimizerObject(Problems& problems, const Json& o, const std::string& path, Json* raw,
                          bool* kind_ok) {
  if (o.contains("kind")) {
    *kind_ok = problems.Check([&] {
      const Json kind_only{{"kind", o["kind"]}};
      ResolveTrialMethod(JsonReader(kind_only, problems.source(), path));
    });
    if (!*kind_ok) return false;
    (*raw)["kind"] = o["kind"];
  }
  const bool ok = CheckFieldwise(problems, o, path, Json{{"kind", (*raw)["kind"]}}, {},
                                 [&](const JsonReader& r) { ResolveTrialMethod(r); });
  for (const auto& item : o.items()) (*raw)[item.key()] = item.value();
  return ok;
}

// A condition list longer than this is a mistake (the paper has 5 lux levels; a list is checked
// for duplicates pairwise, and 10^6 values ran for minutes).
constexpr size_t kMaxListLength = 10000;

// Names that become directory names and parts of trial ids: [A-Za-z0-9_.-]+, but not "." or
// ".." (runs/.. is the current directory).
constexpr const char* kNameRule = "expected letters, digits, '_', '-' or '.' (not \".\" or \"..\")";
bool ValidName(const std::string& s) {
  return !s.empty() && s != "." && s != ".." && std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
  });
}

bool ValidId(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (c == '/' || c == '\\' || c == ',' || c == ' ' || static_cast<unsigned char>(c) < 32)
      return false;
  return true;
}

std::optional<std::vector<std::string>> StringListOrAll(Problems& problems, const Json& j,
                                                        const std::string& path) {
  if (j.is_string() && j.get<std::string>() == "all") return std::nullopt;
  if (!ExpectType(problems, j, path, j.is_array() && !j.empty(),
                  "\"all\" or a non-empty array of names"))
    return std::nullopt;
  if (!ExpectType(problems, j, path, j.size() <= kMaxListLength,
                  "at most " + std::to_string(kMaxListLength) + " names"))
    return std::nullopt;
  std::vector<std::string> out;
  std::set<std::string> seen;
  for (size_t i = 0; i < j.size(); ++i) {
    const std::string p = IndexPath(path, i);
    if (!ExpectType(problems, j[i], p, j[i].is_string(), "a string")) continue;
    const std::string s = j[i].get<std::string>();
    if (!ValidId(s)) {
      problems.Add(p, "\"" + s + "\": expected a non-empty name without '/', ',', '\\' or spaces");
      continue;
    }
    if (!seen.insert(s).second) problems.Add(p, "\"" + s + "\" listed twice");
    out.push_back(s);
  }
  return out;
}

std::optional<std::vector<double>> LuxListOrAll(Problems& problems, const Json& j,
                                                const std::string& path) {
  if (j.is_string() && j.get<std::string>() == "all") return std::nullopt;
  if (!ExpectType(problems, j, path, j.is_array() && !j.empty(),
                  "\"all\" or a non-empty array of lux values"))
    return std::nullopt;
  if (!ExpectType(problems, j, path, j.size() <= kMaxListLength,
                  "at most " + std::to_string(kMaxListLength) + " lux values"))
    return std::nullopt;
  std::vector<double> out;
  for (size_t i = 0; i < j.size(); ++i) {
    const std::string p = IndexPath(path, i);
    if (!ExpectType(problems, j[i], p, j[i].is_number(), "a number")) continue;
    const double v = j[i].get<double>();
    if (!(v > 0) || !std::isfinite(v)) {
      problems.Add(p, "lux " + j[i].dump() + " out of range, expected a value > 0");
      continue;
    }
    if (std::find(out.begin(), out.end(), v) != out.end())
      problems.Add(p, j[i].dump() + " listed twice");
    out.push_back(v);
  }
  return out;
}

std::optional<std::vector<int>> RepeatListOrAll(Problems& problems, const Json& j,
                                                const std::string& path) {
  if (j.is_string() && j.get<std::string>() == "all") return std::nullopt;
  if (!ExpectType(problems, j, path, j.is_array() && !j.empty(),
                  "\"all\" or a non-empty array of repeat indices"))
    return std::nullopt;
  if (!ExpectType(problems, j, path, j.size() <= kMaxListLength,
                  "at most " + std::to_string(kMaxListLength) + " repeat indices"))
    return std::nullopt;
  std::vector<int> out;
  for (size_t i = 0; i < j.size(); ++i) {
    const std::string p = IndexPath(path, i);
    if (!ExpectType(problems, j[i], p,
                    j[i].is_number_integer() && j[i].get<long>() >= 0 && j[i].get<long>() < 1000000,
                    "an integer 0 <= repeat < 1000000"))
      continue;
    const int v = j[i].get<int>();
    if (std::find(out.begin(), out.end(), v) != out.end())
      problems.Add(p, j[i].dump() + " listed twice");
    out.push_back(v);
  }
  return out;
}

void ParseSelection(Problems& problems, const Json& j, const std::string& path,
                    ConditionSelection& selection, std::vector<std::string> extra_keys = {}) {
  std::vector<std::string> allowed = {"cloths", "light_sources", "lux", "repeats"};
  allowed.insert(allowed.end(), extra_keys.begin(), extra_keys.end());
  RejectUnknown(problems, j, path, allowed);
  if (j.contains("cloths"))
    selection.cloths = StringListOrAll(problems, j["cloths"], JoinPath(path, "cloths"));
  if (j.contains("light_sources"))
    selection.light_sources =
        StringListOrAll(problems, j["light_sources"], JoinPath(path, "light_sources"));
  if (j.contains("lux")) selection.lux = LuxListOrAll(problems, j["lux"], JoinPath(path, "lux"));
  if (j.contains("repeats"))
    selection.repeats = RepeatListOrAll(problems, j["repeats"], JoinPath(path, "repeats"));
}

Axis ParseAxis(Problems& problems, const Json& j, const std::string& path, const Axis& fallback) {
  if (!ExpectType(problems, j, path,
                  j.is_array() && j.size() == 3 &&
                      std::all_of(j.begin(), j.end(), [](const Json& v) { return v.is_number(); }),
                  "[start, stop, step] (three numbers)"))
    return fallback;
  Axis a{j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
  if (!problems.Check([&] { a.Validate(problems.source() + ": " + path); })) return fallback;
  return a;
}

Json AxisToJson(const Axis& a) { return Json::array({a.start, a.stop, a.step}); }

template <typename T>
Json ListOrAllToJson(const std::optional<std::vector<T>>& list) {
  if (!list) return "all";
  return Json(*list);
}

Json SelectionToJson(const ConditionSelection& s) {
  return Json{{"cloths", ListOrAllToJson(s.cloths)},
              {"light_sources", ListOrAllToJson(s.light_sources)},
              {"lux", ListOrAllToJson(s.lux)},
              {"repeats", ListOrAllToJson(s.repeats)}};
}

}  // namespace

std::string LuxName(double lux) {
  if (lux == std::floor(lux) && std::fabs(lux) < 1e12)
    return std::to_string(static_cast<long long>(lux));
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%g", lux);
  return buffer;
}

ExperimentSpec ParseExperimentSpec(const Json& json, const std::string& source) {
  Problems problems(source);
  ExperimentSpec spec;
  spec.source = source;
  if (!json.is_object()) {
    problems.Add("", "expected a JSON object at the top level, got " + JsonTypeName(json));
    problems.ThrowIfAny();
  }
  RejectUnknown(problems, json, "", kTopLevelKeys);

  // name
  if (!json.contains("name")) {
    problems.Add("name", "missing required field (a short name, e.g. \"smoke\")");
  } else if (ExpectType(problems, json["name"], "name", json["name"].is_string(), "a string")) {
    spec.name = json["name"].get<std::string>();
    if (!ValidName(spec.name))
      problems.Add("name", "\"" + spec.name + "\": " + kNameRule);
  }

  // Free text, but text: a number or an object here is a mistake in the file.
  for (const char* key : {"description", "$schema"})
    if (json.contains(key))
      ExpectType(problems, json[key], key, json[key].is_string(), "a string");

  // dataset: passed through; only its shape is checked here.
  if (!json.contains("dataset")) {
    problems.Add("dataset", "missing required field ({\"path\": DIR} or {\"simulate\": {...}})");
  } else if (ExpectType(problems, json["dataset"], "dataset", json["dataset"].is_object(),
                        "an object")) {
    spec.dataset = json["dataset"];
    if (spec.dataset.size() != 1)
      problems.Add("dataset", "expected exactly one of \"path\", \"simulate\" or \"synthetic\"");
    if (spec.dataset.contains("path") && !spec.dataset["path"].is_string())
      problems.Add("dataset.path", "expected a string, got " + JsonTypeName(spec.dataset["path"]));
    for (const char* kind : {"simulate", "synthetic"})
      if (spec.dataset.contains(kind) && !spec.dataset[kind].is_object())
        problems.Add(std::string("dataset.") + kind,
                     "expected an object, got " + JsonTypeName(spec.dataset[kind]));
  }

  // conditions
  if (json.contains("conditions") && ExpectType(problems, json["conditions"], "conditions",
                                                json["conditions"].is_object(), "an object"))
    ParseSelection(problems, json["conditions"], "conditions", spec.conditions);

  // model
  if (json.contains("model") &&
      ExpectType(problems, json["model"], "model", json["model"].is_object(), "an object")) {
    const Json& m = json["model"];
    if (m.contains("reference") && ExpectType(problems, m["reference"], "model.reference",
                                              m["reference"].is_object(), "an object")) {
      const Json& r = m["reference"];
      RejectUnknown(problems, r, "model.reference", {"light_source", "lux"});
      if (r.contains("light_source") &&
          ExpectType(problems, r["light_source"], "model.reference.light_source",
                     r["light_source"].is_string() && ValidId(r["light_source"].get<std::string>()),
                     "a light source name"))
        spec.model_reference.light_source = r["light_source"].get<std::string>();
      if (r.contains("lux") &&
          ExpectType(problems, r["lux"], "model.reference.lux",
                     r["lux"].is_number() && r["lux"].get<double>() > 0, "a number > 0"))
        spec.model_reference.lux = r["lux"].get<double>();
    }
    CheckFieldwise(problems, m, "model", Json::object(), {"reference"},
                   [&](const JsonReader& r) { spec.model = ModelOptionsFromJson(r); });
  }

  // fitness, search
  if (json.contains("fitness") &&
      ExpectType(problems, json["fitness"], "fitness", json["fitness"].is_object(), "an object"))
    CheckFieldwise(problems, json["fitness"], "fitness", Json::object(), {},
                   [&](const JsonReader& r) { spec.fitness = FitnessOptionsFromJson(r); });
  if (json.contains("search") &&
      ExpectType(problems, json["search"], "search", json["search"].is_object(), "an object"))
    CheckFieldwise(problems, json["search"], "search", Json::object(), {},
                   [&](const JsonReader& r) { spec.search = SearchSpaceFromJson(r); });

  // optimizer
  Json optimizer_raw = Json{{"kind", "ga"}};
  bool optimizer_ok = true;
  bool kind_ok = true;
  if (json.contains("optimizer") && ExpectType(problems, json["optimizer"], "optimizer",
                                               json["optimizer"].is_object(), "an object"))
    optimizer_ok = CheckOptimizerObject(problems, json["optimizer"], "optimizer", &optimizer_raw, &kind_ok);
  if (optimizer_ok)
    problems.Check([&] {
      spec.optimizer =
          ResolveTrialMethod(JsonReader(optimizer_raw, source, "optimizer"));
    });

  // optimizers: {"name": {optimizer}, ...}, named alternatives compared in one run.
  if (json.contains("optimizers") &&
      ExpectType(problems, json["optimizers"], "optimizers",
                 json["optimizers"].is_object() && !json["optimizers"].empty() &&
                     json["optimizers"].size() <= 1000,
                 "an object of 1 to 1000 named optimizers")) {
    if (json.contains("optimizer") || json.contains("sweep"))
      problems.Add("optimizers",
                   "give either \"optimizers\" (named alternatives) or \"optimizer\" with an optional "
                   "\"sweep\", not both");
    for (const auto& item : json["optimizers"].items()) {
      const std::string path = JoinPath("optimizers", item.key());
      if (!ValidName(item.key())) {
        problems.Add(path, "\"" + item.key() + "\": " + kNameRule + " (the name becomes part of trial ids)");
        continue;
      }
      if (!ExpectType(problems, item.value(), path, item.value().is_object(), "an object")) continue;
      Json raw = Json{{"kind", "ga"}};
      bool ignored = true;
      if (CheckOptimizerObject(problems, item.value(), path, &raw, &ignored))
        problems.Check([&] {
          spec.optimizers.push_back({item.key(), ResolveTrialMethod(JsonReader(raw, source, path))});
        });
    }
    // The distributions' base search (frames without ground truth) takes the first searching one.
    for (const auto& named : spec.optimizers)
      if (IsSearchOptimizer(named.settings)) {
        spec.optimizer = named.settings;
        break;
      }
  }

  // sweep: {"setting": [values...], ...}, Cartesian product over the axes.
  if (json.contains("sweep") &&
      ExpectType(problems, json["sweep"], "sweep", json["sweep"].is_object(), "an object")) {
    bool sweep_ok = true;
    for (const auto& item : json["sweep"].items()) {
      const std::string path = JoinPath("sweep", item.key());
      // Sweeping "kind" compares optimizers; each point is then the base settings with that kind
      // (checked below as a whole point, so settings foreign to a kind are reported).
      if (!ExpectType(problems, item.value(), path,
                      item.value().is_array() && !item.value().empty(),
                      "a non-empty array of values")) {
        sweep_ok = false;
        continue;
      }
      SweepAxis axis{item.key(), {}};
      for (size_t i = 0; i < item.value().size(); ++i) {
        const Json& v = item.value()[i];
        if (std::find(axis.values.begin(), axis.values.end(), v) != axis.values.end()) {
          problems.Add(IndexPath(path, i), v.dump() + " listed twice");
          sweep_ok = false;
          continue;
        }
        if (!v.is_number() && !v.is_string() && !v.is_boolean()) {
          problems.Add(IndexPath(path, i),
                       "expected a number, string or boolean, got " + JsonTypeName(v));
          sweep_ok = false;
          continue;
        }
        if (kind_ok) {
          Json single = item.key() == "kind" ? Json{{"kind", v}}
                                             : Json{{"kind", optimizer_raw["kind"]}, {item.key(), v}};
          sweep_ok &= problems.Check([&] { ResolveTrialMethod(JsonReader(single, source, "sweep")); });
        }
        axis.values.push_back(v);
      }
      spec.sweep.push_back(std::move(axis));
    }
    // A swept kind starts every point from the settings as written: the resolved defaults of the
    // base kind would be foreign keys to the others.
    for (const auto& axis : spec.sweep)
      if (axis.name == "kind") spec.optimizer = optimizer_raw;
    // Combinations: every point of the product must be a valid optimizer (e.g. elite_count <
    // population). Report the first few failures.
    if (sweep_ok && optimizer_ok && !spec.sweep.empty()) {
      std::vector<size_t> index(spec.sweep.size(), 0);
      int reported = 0;
      size_t points = 1;
      for (const auto& a : spec.sweep) points *= a.values.size();
      if (points > 100000) {
        problems.Add("sweep", std::to_string(points) + " sweep points, expected at most 100000");
      } else {
        for (size_t p = 0; p < points && reported < 5; ++p) {
          Json settings = spec.optimizer;
          std::string point;
          size_t rest = p;
          for (size_t a = spec.sweep.size(); a-- > 0;) {
            index[a] = rest % spec.sweep[a].values.size();
            rest /= spec.sweep[a].values.size();
          }
          for (size_t a = 0; a < spec.sweep.size(); ++a) {
            settings[spec.sweep[a].name] = spec.sweep[a].values[index[a]];
            point +=
                (a ? "," : "") + spec.sweep[a].name + "=" + spec.sweep[a].values[index[a]].dump();
          }
          try {
            ResolveTrialMethod(JsonReader(settings, source, "sweep"));
          } catch (const InputError& e) {
            problems.Add("sweep", "the point " + point + " is not a valid optimizer: " + e.what());
            ++reported;
          }
        }
      }
    }
  }

  // trials, seed, recognition_threshold
  if (json.contains("trials") &&
      ExpectType(problems, json["trials"], "trials",
                 json["trials"].is_number_integer() && json["trials"].get<long>() >= 1 &&
                     json["trials"].get<long>() <= 1000000,
                 "an integer 1 <= trials <= 1000000"))
    spec.trials = json["trials"].get<int>();
  if (json.contains("seed") &&
      ExpectType(problems, json["seed"], "seed",
                 json["seed"].is_number_unsigned() ||
                     (json["seed"].is_number_integer() && json["seed"].get<long long>() >= 0),
                 "a non-negative integer"))
    spec.seed = json["seed"].get<uint64_t>();
  if (json.contains("recognition_threshold") &&
      ExpectType(problems, json["recognition_threshold"], "recognition_threshold",
                 json["recognition_threshold"].is_number() &&
                     std::isfinite(json["recognition_threshold"].get<double>()),
                 "a number"))
    spec.recognition_threshold = json["recognition_threshold"].get<double>();

  // pose_tolerance
  if (json.contains("pose_tolerance") &&
      ExpectType(problems, json["pose_tolerance"], "pose_tolerance",
                 json["pose_tolerance"].is_object(), "an object")) {
    const Json& t = json["pose_tolerance"];
    RejectUnknown(problems, t, "pose_tolerance", {"translation_mm", "rotation_deg"});
    if (t.contains("translation_mm") &&
        ExpectType(problems, t["translation_mm"], "pose_tolerance.translation_mm",
                   t["translation_mm"].is_number() && t["translation_mm"].get<double>() > 0,
                   "a number > 0"))
      spec.pose_tolerance.translation_mm = t["translation_mm"].get<double>();
    if (t.contains("rotation_deg") &&
        ExpectType(problems, t["rotation_deg"], "pose_tolerance.rotation_deg",
                   t["rotation_deg"].is_number() && t["rotation_deg"].get<double>() > 0 &&
                       t["rotation_deg"].get<double>() <= 180,
                   "a number 0 < value <= 180"))
      spec.pose_tolerance.rotation_deg = t["rotation_deg"].get<double>();
  }

  // distributions
  if (json.contains("distributions") &&
      ExpectType(problems, json["distributions"], "distributions",
                 json["distributions"].is_object(), "an object")) {
    const Json& d = json["distributions"];
    DistributionSpec& dist = spec.distributions;
    dist.enabled = true;
    ParseSelection(problems, d, "distributions", dist.conditions, {"enabled", "xy", "angle"});
    if (d.contains("enabled") && ExpectType(problems, d["enabled"], "distributions.enabled",
                                            d["enabled"].is_boolean(), "a boolean"))
      dist.enabled = d["enabled"].get<bool>();
    if (d.contains("xy")) {
      const Json& xy = d["xy"];
      if (xy.is_boolean()) {
        dist.xy = xy.get<bool>();
      } else if (ExpectType(problems, xy, "distributions.xy", xy.is_object(),
                            "false or {\"x_mm\": [start, stop, step], \"y_mm\": [...]}")) {
        RejectUnknown(problems, xy, "distributions.xy", {"x_mm", "y_mm"});
        if (xy.contains("x_mm"))
          dist.x_offset_mm =
              ParseAxis(problems, xy["x_mm"], "distributions.xy.x_mm", dist.x_offset_mm);
        if (xy.contains("y_mm"))
          dist.y_offset_mm =
              ParseAxis(problems, xy["y_mm"], "distributions.xy.y_mm", dist.y_offset_mm);
        problems.Check([&] {
          ValidateGrid(dist.x_offset_mm, dist.y_offset_mm, source + ": distributions.xy");
        });
      }
    }
    if (d.contains("angle")) {
      const Json& an = d["angle"];
      if (an.is_boolean()) {
        if (!an.get<bool>()) dist.angle_axes.clear();
      } else if (ExpectType(
                     problems, an, "distributions.angle", an.is_object(),
                     "false or {\"axes\": [\"z\", ...], \"angle_deg\": [start, stop, step]}")) {
        RejectUnknown(problems, an, "distributions.angle", {"axes", "angle_deg"});
        if (an.contains("axes") &&
            ExpectType(problems, an["axes"], "distributions.angle.axes", an["axes"].is_array(),
                       "an array of \"z\", \"x\", \"y\"")) {
          dist.angle_axes.clear();
          for (size_t i = 0; i < an["axes"].size(); ++i) {
            const std::string p = IndexPath("distributions.angle.axes", i);
            const Json& a = an["axes"][i];
            if (!ExpectType(problems, a, p, a.is_string(), "a string")) continue;
            problems.Check([&] {
              const RotationAxis axis =
                  RotationAxisFromString(a.get<std::string>(), source + ": " + p);
              if (std::find(dist.angle_axes.begin(), dist.angle_axes.end(), axis) !=
                  dist.angle_axes.end())
                throw InputError(source + ": " + p, a.dump() + " listed twice");
              dist.angle_axes.push_back(axis);
            });
          }
        }
        if (an.contains("angle_deg"))
          dist.angle_deg =
              ParseAxis(problems, an["angle_deg"], "distributions.angle.angle_deg", dist.angle_deg);
      }
    }
    if (dist.enabled && !dist.xy && dist.angle_axes.empty())
      problems.Add("distributions",
                   "both \"xy\" and \"angle\" are off: nothing to compute "
                   "(set \"enabled\": false instead)");
  }

  // outputs
  if (json.contains("outputs") &&
      ExpectType(problems, json["outputs"], "outputs", json["outputs"].is_object(), "an object")) {
    const Json& o = json["outputs"];
    RejectUnknown(problems, o, "outputs", {"report", "history"});
    spec.outputs = Json{{"report", false}, {"history", true}};
    for (const char* key : {"report", "history"})
      if (o.contains(key) && ExpectType(problems, o[key], std::string("outputs.") + key,
                                        o[key].is_boolean(), "a boolean"))
        spec.outputs[key] = o[key];
  } else {
    spec.outputs = Json{{"report", false}, {"history", true}};
  }

  problems.ThrowIfAny();
  return spec;
}

ExperimentSpec LoadExperimentSpec(const std::string& path) {
  return ParseExperimentSpec(ReadJsonFile(path, InputKind::kSpec), path);
}

Json ExperimentSpecToJson(const ExperimentSpec& spec) {
  Json model = ModelOptionsToJson(spec.model);
  model["reference"] =
      Json{{"light_source", spec.model_reference.light_source}, {"lux", spec.model_reference.lux}};
  Json sweep = Json::object();
  for (const auto& a : spec.sweep) sweep[a.name] = a.values;
  Json j{{"name", spec.name},
         {"dataset", spec.dataset},
         {"conditions", SelectionToJson(spec.conditions)},
         {"model", model},
         {"fitness", FitnessOptionsToJson(spec.fitness)},
         {"search", SearchSpaceToJson(spec.search)},
         {"trials", spec.trials},
         {"seed", spec.seed},
         {"recognition_threshold", spec.recognition_threshold},
         {"pose_tolerance",
          {{"translation_mm", spec.pose_tolerance.translation_mm},
           {"rotation_deg", spec.pose_tolerance.rotation_deg}}},
         {"outputs", spec.outputs}};
  const DistributionSpec& d = spec.distributions;
  Json dist = SelectionToJson(d.conditions);
  dist["enabled"] = d.enabled;
  dist["xy"] = d.xy ? Json{{"x_mm", AxisToJson(d.x_offset_mm)}, {"y_mm", AxisToJson(d.y_offset_mm)}}
                    : Json(false);
  Json axes = Json::array();
  for (auto a : d.angle_axes) axes.push_back(ToString(a));
  dist["angle"] = d.angle_axes.empty()
                      ? Json(false)
                      : Json{{"axes", axes}, {"angle_deg", AxisToJson(d.angle_deg)}};
  j["distributions"] = dist;
  // Named alternatives replace the single optimizer and its sweep (ParseExperimentSpec refuses both).
  if (spec.optimizers.empty()) {
    j["optimizer"] = spec.optimizer;
    j["sweep"] = sweep;
  } else {
    Json named = Json::object();
    for (const auto& n : spec.optimizers) named[n.name] = n.settings;
    j["optimizers"] = named;
  }
  return j;
}

std::string SpecHash(const ExperimentSpec& spec) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%016llx",
                static_cast<unsigned long long>(HashString(ExperimentSpecToJson(spec).dump())));
  return buffer;
}

void ResolveConditions(ExperimentSpec& spec, const std::vector<FrameKey>& keys) {
  Problems problems(spec.source);
  auto resolve = [&](ConditionSelection& s, const std::string& path) {
    std::vector<std::string> cloths, lights;
    std::vector<double> luxes;
    std::vector<int> repeats;
    for (const auto& k : keys) {
      if (std::find(cloths.begin(), cloths.end(), k.cloth_id) == cloths.end())
        cloths.push_back(k.cloth_id);
      if (std::find(lights.begin(), lights.end(), k.condition.light_source) == lights.end())
        lights.push_back(k.condition.light_source);
      if (std::find(luxes.begin(), luxes.end(), k.condition.lux) == luxes.end())
        luxes.push_back(k.condition.lux);
      if (std::find(repeats.begin(), repeats.end(), k.repeat) == repeats.end())
        repeats.push_back(k.repeat);
    }
    std::sort(luxes.begin(), luxes.end());
    std::sort(repeats.begin(), repeats.end());
    auto check = [&](const auto& chosen, const auto& available, const std::string& key, auto name) {
      for (size_t i = 0; i < chosen.size(); ++i) {
        if (std::find(available.begin(), available.end(), chosen[i]) != available.end()) continue;
        std::string message = "\"";
        message.append(name(chosen[i])).append("\" is not in the dataset; it has:");
        for (const auto& a : available) message.append(" ").append(name(a));
        problems.Add(IndexPath(JoinPath(path, key), i), message);
      }
    };
    auto id = [](const std::string& s) { return s; };
    auto lux_name = [](double v) { return LuxName(v); };
    auto int_name = [](int v) { return std::to_string(v); };
    // A listed axis must be in the dataset; an unset one ("all") takes the dataset's values.
    auto choose = [&](auto& chosen, const auto& available, const char* key, auto name) {
      if (chosen)
        check(*chosen, available, key, name);
      else
        chosen = available;
    };
    choose(s.cloths, cloths, "cloths", id);
    choose(s.light_sources, lights, "light_sources", id);
    choose(s.lux, luxes, "lux", lux_name);
    choose(s.repeats, repeats, "repeats", int_name);
  };
  if (keys.empty()) problems.Add("dataset", "the dataset has no frames");
  resolve(spec.conditions, "conditions");
  if (spec.distributions.enabled) resolve(spec.distributions.conditions, "distributions");
  problems.ThrowIfAny();
  // Every chosen (cloth, light, lux) must have at least one chosen repeat.
  for (const auto& cloth : *spec.conditions.cloths)
    for (const auto& light : *spec.conditions.light_sources)
      for (double lux : *spec.conditions.lux) {
        const bool found = std::any_of(keys.begin(), keys.end(), [&](const FrameKey& k) {
          return k.cloth_id == cloth && k.condition.light_source == light &&
                 k.condition.lux == lux &&
                 std::find(spec.conditions.repeats->begin(), spec.conditions.repeats->end(),
                           k.repeat) != spec.conditions.repeats->end();
        });
        if (!found)
          problems.Add("conditions", "the dataset has no frame for " + cloth + "/" + light + "/" +
                                         LuxName(lux) + "lx with the chosen repeats");
      }
  problems.ThrowIfAny();
}

}  // namespace photomodel
