#include "labfit/measured_table.h"

#include <cmath>
#include <sstream>

#include "datasets/simulation_settings.h"
#include "engine/error.h"
#include "engine/input_file.h"
#include "reports/trial_groups.h"

namespace photomodel {
namespace {

const char* const kColumns[] = {"cloth", "light_source", "lux", "fitness"};

std::string Trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

std::vector<std::string> SplitFields(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  std::string f;
  while (std::getline(in, f, ',')) fields.push_back(Trim(f));
  if (!line.empty() && line.back() == ',') fields.push_back("");
  return fields;
}

// A whole-field decimal number, or nothing ("1.0x", "", "nan" and "inf" are not numbers here).
bool ParseNumber(const std::string& text, double* value) {
  if (text.empty()) return false;
  size_t used = 0;
  try {
    *value = std::stod(text, &used);
  } catch (const std::exception&) {
    return false;
  }
  return used == text.size() && std::isfinite(*value);
}

}  // namespace

MeasuredTable ReadPaperFitnessTable(const std::string& paper_tables_json) {
  return MeasuredTable{paper_tables_json, GridOfPaper(ReadPaperTables(paper_tables_json))};
}

MeasuredTable ReadFitnessTableCsv(const std::string& path) {
  return ParseFitnessTableCsv(ReadInputFile(path, InputKind::kText), path);
}

MeasuredTable ParseFitnessTableCsv(const std::string& text, const std::string& source) {
  MeasuredTable table{source, {}};
  std::stringstream in(text);
  std::string line;
  int line_number = 0;
  int column_of[4] = {-1, -1, -1, -1};  // kColumns -> field index
  bool have_header = false;
  auto where = [&](size_t field) {  // "file:line" or "file:line:column"
    std::string out = source;
    out.append(":").append(std::to_string(line_number));
    if (field != std::string::npos) out.append(":").append(std::to_string(field + 1));
    return out;
  };
  while (std::getline(in, line)) {
    ++line_number;
    const std::string trimmed = Trim(line);
    if (trimmed.empty() || trimmed[0] == '#') continue;
    const std::vector<std::string> fields = SplitFields(trimmed);
    if (!have_header) {
      for (size_t f = 0; f < fields.size(); ++f) {
        int known = -1;
        for (int c = 0; c < 4; ++c)
          if (fields[f] == kColumns[c]) known = c;
        if (known < 0)
          throw InputError(where(f), "unknown column \"" + fields[f] +
                                         "\"; expected the header cloth,light_source,lux,fitness");
        if (column_of[known] >= 0)
          throw InputError(where(f), "column \"" + fields[f] + "\" given twice");
        column_of[known] = static_cast<int>(f);
      }
      for (int c = 0; c < 4; ++c)
        if (column_of[c] < 0)
          throw InputError(where(std::string::npos),
                           std::string("the header has no column \"") + kColumns[c] +
                               "\"; expected cloth,light_source,lux,fitness");
      have_header = true;
      continue;
    }
    if (fields.size() != 4)
      throw InputError(where(std::string::npos),
                       "expected 4 fields (cloth,light_source,lux,fitness), got " + std::to_string(fields.size()));
    GridValue v;
    const size_t cloth = column_of[0], light = column_of[1], lux = column_of[2], fitness = column_of[3];
    v.cloth = fields[cloth];
    v.light_source = fields[light];
    if (v.cloth.empty()) throw InputError(where(cloth), "column \"cloth\": expected a cloth id (e.g. No.1)");
    if (v.light_source.empty())
      throw InputError(where(light), "column \"light_source\": expected a light-source name (e.g. fluorescent)");
    if (!ParseNumber(fields[lux], &v.lux))
      throw InputError(where(lux), "column \"lux\": expected a number, got \"" + fields[lux] + "\"");
    ValidateLux(v.lux, where(lux) + " (column \"lux\")");
    if (!ParseNumber(fields[fitness], &v.value))
      throw InputError(where(fitness), "column \"fitness\": expected a finite number, got \"" + fields[fitness] + "\"");
    if (GridLookup(table.cells, v.light_source, v.cloth, v.lux))
      throw InputError(where(std::string::npos), "cell " + v.cloth + ", " + v.light_source + ", " +
                                                     LuxText(v.lux) + " lx is given twice");
    table.cells.push_back(v);
  }
  if (!have_header) throw InputError(source, "empty table: expected the header cloth,light_source,lux,fitness");
  if (table.cells.empty()) throw InputError(source, "no cells after the header");
  return table;
}

}  // namespace photomodel
