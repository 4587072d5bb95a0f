// Section "Settings and provenance": every option of spec.resolved.json (what actually ran:
// hue scale, normalisation, model reference condition, camera, GA, ...) and manifest.json.
#pragma once

#include <string>
#include <vector>

#include "engine/json_reader.h"
#include "reports/report_context.h"
#include "reports/report_document.h"

namespace photomodel {

// {"a": {"b": 1, "c": [1, 2]}} -> ("a.b", "1"), ("a.c", "[1,2]"); arrays of objects are indexed
// ("a[0].b"). Strings without quotes.
std::vector<std::pair<std::string, std::string>> FlattenJson(const Json& json);

Section BuildSettingsSection(const ReportContext& context);

}  // namespace photomodel
