// CLI11's parse errors in the project's wording: "unknown option --modle (did you mean --model?)",
// "missing required option --out", "--pose given more than once".
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace photomodel::cli {

// `command` is the subcommand the error happened in (its options are the suggestions).
std::string ParseErrorMessage(const CLI::ParseError& error, const CLI::App& command);

}  // namespace photomodel::cli
