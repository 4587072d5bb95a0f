#include "reports/trial_groups.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "reports/table.h"

namespace photomodel {

bool NaturalLess(const std::string& a, const std::string& b) {
  size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    const bool da = std::isdigit(static_cast<unsigned char>(a[i]));
    const bool db = std::isdigit(static_cast<unsigned char>(b[j]));
    if (da && db) {
      size_t ie = i, je = j;
      while (ie < a.size() && std::isdigit(static_cast<unsigned char>(a[ie]))) ++ie;
      while (je < b.size() && std::isdigit(static_cast<unsigned char>(b[je]))) ++je;
      const std::string na = a.substr(i, ie - i), nb = b.substr(j, je - j);
      const double va = std::stod(na), vb = std::stod(nb);
      if (va != vb) return va < vb;
      i = ie;
      j = je;
      continue;
    }
    if (a[i] != b[j]) return a[i] < b[j];
    ++i;
    ++j;
  }
  return a.size() - i < b.size() - j;
}

std::vector<std::string> Settings(const std::vector<TrialRecord>& trials) {
  std::vector<std::string> out;
  for (const auto& t : trials)
    if (std::find(out.begin(), out.end(), t.setting) == out.end()) out.push_back(t.setting);
  return out;
}

std::vector<std::string> LightSources(const std::vector<TrialRecord>& trials) {
  std::vector<std::string> out;
  for (const auto& t : trials)
    if (std::find(out.begin(), out.end(), t.light_source) == out.end())
      out.push_back(t.light_source);
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::string> Cloths(const std::vector<TrialRecord>& trials) {
  std::vector<std::string> out;
  for (const auto& t : trials)
    if (std::find(out.begin(), out.end(), t.cloth) == out.end()) out.push_back(t.cloth);
  std::sort(out.begin(), out.end(), NaturalLess);
  return out;
}

std::vector<double> LuxLevels(const std::vector<TrialRecord>& trials) {
  std::vector<double> out;
  for (const auto& t : trials)
    if (std::none_of(out.begin(), out.end(), [&](double l) { return SameLux(l, t.lux); }))
      out.push_back(t.lux);
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<CurveGroup> MethodCurveGroups(const std::vector<TrialRecord>& trials) {
  std::vector<CurveGroup> groups;
  const auto settings = Settings(trials);
  for (const auto& setting : settings)
    groups.push_back({settings.size() > 1 ? setting : "all trials",
                      Select(trials, [&](const TrialRecord& t) { return t.setting == setting; })});
  const auto lights = LightSources(trials);
  if (settings.size() == 1 && lights.size() > 1)
    for (const auto& light : lights)
      groups.push_back({light + " light",
                        Select(trials, [&](const TrialRecord& t) { return t.light_source == light; }),
                        false});
  return groups;
}

std::vector<double> ClothSymmetries(const std::vector<TrialRecord>& trials,
                                    const std::string& cloth) {
  for (const auto& t : trials)
    if (t.cloth == cloth && !t.symmetries_deg.empty()) return t.symmetries_deg;
  return {};
}

std::vector<const TrialRecord*> Select(const std::vector<TrialRecord>& trials,
                                       const std::function<bool(const TrialRecord&)>& keep) {
  std::vector<const TrialRecord*> out;
  for (const auto& t : trials)
    if (keep(t)) out.push_back(&t);
  return out;
}

std::vector<double> Values(const std::vector<const TrialRecord*>& trials,
                           const std::function<double(const TrialRecord&)>& value) {
  std::vector<double> out;
  out.reserve(trials.size());
  for (const auto* t : trials) out.push_back(value(*t));
  return out;
}

std::string LuxText(double lux) {
  if (std::abs(lux - std::round(lux)) < 1e-9)
    return std::to_string(static_cast<long long>(std::round(lux)));
  return ExactNumber(lux);
}

bool SameLux(double a, double b) { return std::abs(a - b) < 1e-6; }

bool SameLight(const std::string& a, const std::string& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) !=
        std::tolower(static_cast<unsigned char>(b[i])))
      return false;
  return true;
}

}  // namespace photomodel
