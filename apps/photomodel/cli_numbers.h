// Strict decimal numbers on the command line. CLI11 (like strtol with base 0) reads "0x10" as 16
// and "010" as 8; a command line of this project means decimal only, so every number an option
// takes is parsed here and refused unless the whole text is one decimal number.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include <CLI/CLI.hpp>

namespace photomodel::cli {

// "-12", "0", "4096": an optional minus sign and decimal digits, nothing else (no "+", no
// spaces, no "0x", no exponent).
std::optional<long long> ParseDecimalInteger(std::string_view text);
// "685", "-0.5", "1e-3", also "nan" and "inf" (the caller decides whether those are allowed);
// never hexadecimal ("0x10", "0x1p3").
std::optional<double> ParseDecimalNumber(std::string_view text);

// Validators for CLI11 options whose value is kept as text: the error reads
// "expected an integer 1 ... 4096, got \"0x10\"" (CLI11 puts the option's name in front).
CLI::Validator IntegerIn(long long lo, long long hi);
// A finite number in [lo, hi]; with `open_lo` the lower bound itself is refused ("> 0").
CLI::Validator NumberIn(double lo, double hi, bool open_lo = false);
// "an integer 1 ... 4096", "a non-negative integer", "a number 0 < x <= 1": what a value must be, as
// the validators' messages and the help say it.
std::string IntegerRangeText(long long lo, long long hi);
std::string NumberRangeText(double lo, double hi, bool open_lo);

}  // namespace photomodel::cli
