#include "reports/report_context.h"

namespace photomodel {

std::optional<double> FindNumber(const Json& json, const std::string& key) {
  if (json.is_object()) {
    const auto it = json.find(key);
    if (it != json.end() && it->is_number()) return it->get<double>();
    for (const auto& item : json.items())
      if (auto found = FindNumber(item.value(), key)) return found;
  } else if (json.is_array()) {
    for (const auto& item : json)
      if (auto found = FindNumber(item, key)) return found;
  }
  return std::nullopt;
}

ReportContext MakeReportContext(const RunData& run, const PaperTables* paper) {
  ReportContext c;
  c.run = &run;
  c.paper = paper;
  if (paper) c.recognition_threshold = paper->recognition_threshold;
  if (auto t = FindNumber(run.spec, "recognition_threshold")) c.recognition_threshold = *t;
  for (const char* key : {"translation_mm", "position_tolerance_mm", "translation_tolerance_mm"})
    if (auto t = FindNumber(run.spec, key)) {
      c.position_tolerance_mm = *t;
      break;
    }
  if (auto t = FindNumber(run.spec, "rotation_deg")) c.rotation_tolerance_deg = *t;
  return c;
}

}  // namespace photomodel
