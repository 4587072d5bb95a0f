#include "reports/table.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace photomodel {

Cell Cell::Number(double value, int digits) {
  Cell c(FormatNumber(value, digits));
  if (!std::isnan(value)) c.number = value;
  return c;
}

Cell Cell::Integer(long long value) {
  Cell c(std::to_string(value));
  c.number = static_cast<double>(value);
  return c;
}

std::string ExactNumber(double value) {
  if (std::isnan(value)) return "";
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string FormatNumber(double value, int digits) {
  if (std::isnan(value)) return "-";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
  return buffer;
}

std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string Table::ToCsv() const {
  std::string out;
  // append() rather than operator+: GCC 12 warns falsely (-Wrestrict, bug 105329) on the latter.
  for (size_t i = 0; i < columns.size(); ++i) {
    if (i) out.append(",");
    out.append(CsvField(columns[i]));
  }
  out += "\n";
  for (const auto& row : rows) {
    for (size_t i = 0; i < row.size(); ++i) {
      if (i) out += ",";
      out += row[i].number ? ExactNumber(*row[i].number)
                           : (row[i].text == "-" ? std::string() : CsvField(row[i].text));
    }
    out += "\n";
  }
  return out;
}

std::string FileStem(const std::string& text) {
  std::string out;
  for (char c : text) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-') ? c : '_';
  return out;
}
}  // namespace photomodel
