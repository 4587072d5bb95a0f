// The subcommands of `photomodel`, declared with CLI11 (how: apps/photomodel/README.md). Each
// AddXxxCommand adds its subcommand to `parent` with every option and positional argument, and
// returns the handler that runs it after a successful parse.
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace photomodel::cli {

// Exit codes of every command (README "Exit codes"). A handler returns one; an InputError thrown
// by it, or a command line CLI11 refuses, is kExitBadInput; any other exception kExitFailure.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitRegression = 3;  // report --compare --fail-on-regression found one

struct Command {
  CLI::App* app;             // the subcommand, owned by its parent
  std::function<int()> run;  // reads the values the parse stored; returns the exit code
};

Command AddModelCommand(CLI::App& parent);
Command AddFitnessCommand(CLI::App& parent);
Command AddEstimateCommand(CLI::App& parent);
Command AddTrackCommand(CLI::App& parent);
Command AddScanCommand(CLI::App& parent);
Command AddRenderCommand(CLI::App& parent);
Command AddRigImportCommand(CLI::App& parent);
Command AddSimulateCommand(CLI::App& parent);
Command AddFitLabCommand(CLI::App& parent);
Command AddDatasetCommand(CLI::App& parent);
Command AddReportCommand(CLI::App& parent);
Command AddExportBopCommand(CLI::App& parent);
Command AddCalibrateCommand(CLI::App& parent);
Command AddCaptureTestCommand(CLI::App& parent);
Command AddArmCommand(CLI::App& parent);
Command AddCaptureCommand(CLI::App& parent);
Command AddRunCommand(CLI::App& parent);
Command AddMergeCommand(CLI::App& parent);
Command AddSlurmCommand(CLI::App& parent);

}  // namespace photomodel::cli
