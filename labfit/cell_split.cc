#include "labfit/cell_split.h"

#include <algorithm>

#include "engine/error.h"
#include "reports/trial_groups.h"

namespace photomodel {
namespace {

std::string JoinText(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& i : items) out += (out.empty() ? "" : ", ") + i;
  return out.empty() ? "all" : out;
}

}  // namespace

bool CellSplit::Fitted(const GridValue& c) const {
  const bool light = fit_lights.empty() ||
                     std::any_of(fit_lights.begin(), fit_lights.end(),
                                 [&](const std::string& l) { return SameLight(l, c.light_source); });
  const bool lux = fit_lux.empty() || std::any_of(fit_lux.begin(), fit_lux.end(),
                                                  [&](double l) { return SameLux(l, c.lux); });
  const bool cloth =
      fit_cloths.empty() || std::find(fit_cloths.begin(), fit_cloths.end(), c.cloth) != fit_cloths.end();
  return light && lux && cloth;
}

std::string CellSplit::Describe() const {
  std::vector<std::string> lux;
  for (double l : fit_lux) lux.push_back(LuxText(l));
  return "light sources " + JoinText(fit_lights) + "; lux " + JoinText(lux) + "; cloths " +
         JoinText(fit_cloths);
}

SplitCells SplitTable(const FitnessGrid& table, const CellSplit& split, const std::string& where) {
  for (const auto& l : split.fit_lights)
    if (std::none_of(table.begin(), table.end(), [&](const GridValue& c) { return SameLight(c.light_source, l); }))
      throw InputError(where, "fit light source \"" + l + "\" is not in the table");
  for (double x : split.fit_lux)
    if (std::none_of(table.begin(), table.end(), [&](const GridValue& c) { return SameLux(c.lux, x); }))
      throw InputError(where, "fit lux level " + LuxText(x) + " is not in the table");
  for (const auto& cloth : split.fit_cloths)
    if (std::none_of(table.begin(), table.end(), [&](const GridValue& c) { return c.cloth == cloth; }))
      throw InputError(where, "fit cloth \"" + cloth + "\" is not in the table");
  SplitCells out;
  for (const auto& c : table) (split.Fitted(c) ? out.fit : out.held_out).push_back(c);
  if (out.fit.empty()) throw InputError(where, "no cell to fit on (" + split.Describe() + ")");
  if (out.held_out.empty())
    throw InputError(where, "no cell held out (" + split.Describe() +
                                " takes the whole table): the fit could not be validated");
  return out;
}

}  // namespace photomodel
