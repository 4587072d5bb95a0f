#include "datasets/spectrum.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>

#include "datasets/data_path.h"
#include "engine/error.h"
#include "engine/input_file.h"

namespace photomodel {

double WavelengthNm(int index) { return kMinWavelengthNm + kWavelengthStepNm * index; }

Spectrum Spectrum::Constant(double value) {
  Spectrum s;
  s.values.fill(value);
  return s;
}
Spectrum& Spectrum::operator*=(double s) {
  for (double& v : values) v *= s;
  return *this;
}
Spectrum Spectrum::operator*(double s) const {
  Spectrum r = *this;
  r *= s;
  return r;
}
Spectrum Spectrum::operator*(const Spectrum& other) const {
  Spectrum r;
  for (int i = 0; i < kSpectrumSamples; ++i) r.values[i] = values[i] * other.values[i];
  return r;
}
Spectrum Spectrum::operator+(const Spectrum& other) const {
  Spectrum r;
  for (int i = 0; i < kSpectrumSamples; ++i) r.values[i] = values[i] + other.values[i];
  return r;
}
double Spectrum::Max() const { return *std::max_element(values.begin(), values.end()); }

double Integrate(const Spectrum& a, const Spectrum& b) {
  double s = 0;
  for (int i = 0; i < kSpectrumSamples; ++i) s += a[i] * b[i];
  return s * kWavelengthStepNm;
}
double Integrate(const Spectrum& a, const Spectrum& b, const Spectrum& c) {
  double s = 0;
  for (int i = 0; i < kSpectrumSamples; ++i) s += a[i] * b[i] * c[i];
  return s * kWavelengthStepNm;
}

const Spectrum& SpectralTable::Get(const std::string& name) const {
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return spectra[i];
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  throw InputError(source, "no spectrum named \"" + name + "\" (columns: " + list + ")");
}

namespace {

std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) {
    while (!cell.empty() && (cell.back() == '\r' || cell.back() == ' ')) cell.pop_back();
    while (!cell.empty() && cell.front() == ' ') cell.erase(cell.begin());
    cells.push_back(cell);
  }
  return cells;
}

double ParseNumber(const std::string& text, const std::string& where) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end == nullptr || *end != '\0' || !std::isfinite(v))
    throw InputError(where, "expected a number, got \"" + text + "\"");
  return v;
}

}  // namespace

SpectralTable ReadSpectralCsv(const std::string& path) {
  std::istringstream in(ReadInputFile(path, InputKind::kText));
  SpectralTable table;
  table.source = path;
  std::string line;
  if (!std::getline(in, line)) throw InputError(path, "empty file (expected a header line)");
  std::vector<std::string> header = SplitCsv(line);
  if (header.size() < 2)
    throw InputError(path + ":1", "expected a header 'wavelength_nm,NAME[,NAME...]'");
  table.names.assign(header.begin() + 1, header.end());
  std::vector<double> wavelengths;
  std::vector<std::vector<double>> columns(table.names.size());
  int line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.find_first_not_of(" \r\t") == std::string::npos) continue;
    const std::string where = path + ":" + std::to_string(line_number);
    const std::vector<std::string> cells = SplitCsv(line);
    if (cells.size() != header.size())
      throw InputError(where, "expected " + std::to_string(header.size()) + " columns, got " +
                                  std::to_string(cells.size()));
    const double wl = ParseNumber(cells[0], where);
    if (!wavelengths.empty() && wl <= wavelengths.back())
      throw InputError(where, "wavelengths must increase");
    wavelengths.push_back(wl);
    for (size_t c = 0; c < columns.size(); ++c)
      columns[c].push_back(ParseNumber(cells[c + 1], where));
  }
  if (wavelengths.size() < 2) throw InputError(path, "expected at least two data lines");
  for (const auto& column : columns) {
    Spectrum s;
    for (int i = 0; i < kSpectrumSamples; ++i) {
      const double wl = WavelengthNm(i);
      if (wl < wavelengths.front() || wl > wavelengths.back()) continue;
      const size_t j =
          std::upper_bound(wavelengths.begin(), wavelengths.end(), wl) - wavelengths.begin();
      if (j >= wavelengths.size()) {
        s[i] = column.back();
        continue;
      }
      const double t = (wl - wavelengths[j - 1]) / (wavelengths[j] - wavelengths[j - 1]);
      s[i] = column[j - 1] * (1 - t) + column[j] * t;
    }
    table.spectra.push_back(s);
  }
  return table;
}

const SpectralTable& BuiltinTable(const std::string& file) {
  static std::mutex mutex;
  static std::map<std::string, SpectralTable> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find(file);
  if (it == cache.end())
    it = cache.emplace(file, ReadSpectralCsv(DataPath("datasets/spectra/" + file))).first;
  return it->second;
}

}  // namespace photomodel
