#include "apps/photomodel/cli_numbers.h"

#include <charconv>
#include <cmath>
#include <limits>

#include "engine/json_reader.h"  // NumberText

namespace photomodel::cli {

std::optional<long long> ParseDecimalInteger(std::string_view text) {
  if (text.empty()) return std::nullopt;
  long long value = 0;
  const char* end = text.data() + text.size();
  const auto [at, error] = std::from_chars(text.data(), end, value, 10);
  if (error != std::errc() || at != end) return std::nullopt;
  return value;
}

std::optional<double> ParseDecimalNumber(std::string_view text) {
  if (text.empty() || text.front() == '+') return std::nullopt;
  double value = 0;
  const char* end = text.data() + text.size();
  // chars_format::general: fixed or scientific, never hexadecimal.
  const auto [at, error] = std::from_chars(text.data(), end, value, std::chars_format::general);
  if (error != std::errc() || at != end) return std::nullopt;
  return value;
}

std::string IntegerRangeText(long long lo, long long hi) {
  if (hi == std::numeric_limits<long long>::max())
    return lo == 0 ? "a non-negative integer" : "an integer >= " + std::to_string(lo);
  return "an integer " + std::to_string(lo) + " ... " + std::to_string(hi);
}

std::string NumberRangeText(double lo, double hi, bool open_lo) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (lo == -kInf && hi == kInf) return "a finite decimal number";
  if (hi == kInf) return std::string("a number ") + (open_lo ? "> " : ">= ") + NumberText(lo);
  return "a number " + NumberText(lo) + (open_lo ? " < x <= " : " ... ") + NumberText(hi);
}

CLI::Validator IntegerIn(long long lo, long long hi) {
  const std::string range = IntegerRangeText(lo, hi);
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        const std::optional<long long> v = ParseDecimalInteger(text);
        if (!v || *v < lo || *v > hi)
          return "expected " + range + ", got \"" + text + "\"";
        return {};
      },
      "");
}

CLI::Validator NumberIn(double lo, double hi, bool open_lo) {
  const std::string range = NumberRangeText(lo, hi, open_lo);
  return CLI::Validator(
      [lo, hi, open_lo, range](std::string& text) -> std::string {
        const std::optional<double> v = ParseDecimalNumber(text);
        if (!v || !std::isfinite(*v) || *v < lo || (open_lo && *v == lo) || *v > hi)
          return "expected " + range + ", got \"" + text + "\"";
        return {};
      },
      "");
}

}  // namespace photomodel::cli
