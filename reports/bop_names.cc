#include "reports/bop_names.h"

#include <algorithm>
#include <cctype>
#include <map>

#include "engine/error.h"

namespace photomodel {
namespace {

bool IsAsciiAlnum(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0; }

// Runs of characters other than letters and digits -> one '-', none at the ends.
std::string DashedToken(const std::string& text) {
  std::string out;
  bool gap = false;
  for (char c : text) {
    if (!IsAsciiAlnum(c)) {
      gap = true;
      continue;
    }
    if (gap && !out.empty()) out += '-';
    gap = false;
    out += c;
  }
  return out;
}

}  // namespace

bool IsBopDatasetName(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), IsAsciiAlnum);
}

void ValidateBopDatasetName(const std::string& name, const std::string& where) {
  if (!IsBopDatasetName(name))
    throw InputError(where, "\"" + name +
                                "\" is not a BOP dataset name: expected letters and digits only "
                                "(the BOP toolkit splits result file names at '_', '-' and '.')");
}

std::string DefaultBopDatasetName(const std::string& experiment_name) {
  std::string out;
  for (char c : experiment_name)
    if (IsAsciiAlnum(c)) out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out.empty() ? "photomodel" : out;
}

std::vector<std::string> BopMethodNames(const std::vector<std::string>& settings) {
  std::vector<std::string> tokens;
  std::map<std::string, int> uses;
  for (const auto& s : settings) {
    tokens.push_back(DashedToken(s));
    ++uses[tokens.back()];
  }
  std::vector<std::string> methods;
  for (size_t i = 0; i < tokens.size(); ++i) {
    std::string method = "photomodel";
    if (!tokens[i].empty()) method += "-" + tokens[i];
    if (tokens[i].empty() || uses[tokens[i]] > 1) method += "-s" + std::to_string(i + 1);
    methods.push_back(method);
  }
  return methods;
}

std::string BopTrialMethodName(const std::string& method, int trial) {
  return method + "-trial" + std::to_string(trial);
}

std::string BopResultFileName(const std::string& method, const std::string& dataset) {
  return method + "_" + dataset + "-" + kBopSplit + ".csv";
}

}  // namespace photomodel
