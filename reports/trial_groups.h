// Helpers to slice trial records: ordered distinct values and selections.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "engine/batch/trial_record.h"

namespace photomodel {

// "No.2" < "No.10": digit runs compare by value.
bool NaturalLess(const std::string& a, const std::string& b);

std::vector<std::string> Settings(const std::vector<TrialRecord>& trials);      // file order
std::vector<std::string> LightSources(const std::vector<TrialRecord>& trials);  // sorted
std::vector<std::string> Cloths(const std::vector<TrialRecord>& trials);        // natural order
std::vector<double> LuxLevels(const std::vector<TrialRecord>& trials);          // ascending

// The curves of a figure that compares methods: one per setting (`main`); a run of one setting
// under several light sources gets one per light source besides (not `main`), the comparison a
// paper run makes.
struct CurveGroup {
  std::string name;
  std::vector<const TrialRecord*> trials;
  bool main = true;
};
std::vector<CurveGroup> MethodCurveGroups(const std::vector<TrialRecord>& trials);

// The symmetric turns (degrees) a cloth declares: the first of its trials that declares any
// (reports/bop_models.h DeclaredSymmetries checks that they agree); empty when none does.
std::vector<double> ClothSymmetries(const std::vector<TrialRecord>& trials,
                                    const std::string& cloth);

std::vector<const TrialRecord*> Select(const std::vector<TrialRecord>& trials,
                                       const std::function<bool(const TrialRecord&)>& keep);
std::vector<double> Values(const std::vector<const TrialRecord*>& trials,
                           const std::function<double(const TrialRecord&)>& value);

// "100" for 100, "12.5" for 12.5.
std::string LuxText(double lux);
bool SameLux(double a, double b);
// "led" == "LED".
bool SameLight(const std::string& a, const std::string& b);

}  // namespace photomodel
