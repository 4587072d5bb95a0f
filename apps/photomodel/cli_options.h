// Options that several commands take, declared once (CLI11). Every number goes through the strict
// decimal parsers (cli_numbers.h); every input file through the project's own gate
// (engine/input_file.h) at parse time, so its messages (a FIFO, a device, a directory, a size
// over the cap) are the same as when the file is read. How a command uses these: README.md.
#pragma once

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "engine/input_file.h"

namespace photomodel::cli {

// The input gate (engine/input_file.h) as a CLI11 validator: its message ("PATH: is a FIFO (named
// pipe), expected a regular file (spec)") is the error; CLI11 puts the option's name in front.
CLI::Validator InputGate(InputKind kind);

// --NAME N: a decimal integer in [lo, hi] (the error names the range).
CLI::Option* AddInteger(CLI::App& cmd, const std::string& name, std::optional<long long>& target,
                        long long lo, long long hi, const std::string& help);
// --NAME X: a finite decimal number in [lo, hi] (or (lo, hi] with `open_lo`).
CLI::Option* AddNumber(CLI::App& cmd, const std::string& name, std::optional<double>& target,
                       double lo, double hi, bool open_lo, const std::string& help);
// An input file of `kind` (an option "--rig" or a positional "SPEC"), checked by the input gate.
CLI::Option* AddInputFile(CLI::App& cmd, const std::string& name, std::optional<std::string>& target,
                          InputKind kind, const std::string& help);
CLI::Option* AddInputFile(CLI::App& cmd, const std::string& name, std::string& target,
                          InputKind kind, const std::string& help);
// An image file (any format datasets/image_io reads), its header checked at parse time.
CLI::Option* AddImageFile(CLI::App& cmd, const std::string& name, std::optional<std::string>& target,
                          const std::string& help);

// --jobs N: worker threads, 1 ... 4096 (run; slurm's --cpus-per-task has the same range).
inline constexpr long long kMaxJobs = 4096;
CLI::Option* AddJobs(CLI::App& cmd, std::optional<long long>& target, const std::string& help);
// --seed N: a random seed, a non-negative integer.
CLI::Option* AddSeed(CLI::App& cmd, std::optional<long long>& target, const std::string& help);
CLI::Option* AddJson(CLI::App& cmd, bool& target, const std::string& help);
CLI::Option* AddQuiet(CLI::App& cmd, bool& target, const std::string& help);
// --overwrite: write into a non-empty output of another kind (never a run directory).
CLI::Option* AddOverwrite(CLI::App& cmd, bool& target, const std::string& help);

// --NAME X,Y,Z,E1,E2,E3: a pose, `target` a string, an optional one or (repeatable) a vector; the
// handler parses it with ParsePose (cli_common.h), which names the option in its messages.
inline constexpr const char* kPoseHelp =
    " (x, y, z in mm; E1-E3 the unit quaternion's vector part, not angles: 0.2 about z is a turn "
    "of 2 asin(0.2) = 23 deg)";
template <typename Target>
CLI::Option* AddPose(CLI::App& cmd, const std::string& name, Target& target,
                     const std::string& help) {
  return cmd.add_option(name, target, help + kPoseHelp)
      ->type_name("X,Y,Z,E1,E2,E3")
      ->allow_extra_args(false);
}

// --model, --rig, --left, --right.
struct StereoPaths {
  std::optional<std::string> model, rig, left, right;
};
// With `required`, CLI11 refuses a command line without them; otherwise the handler asks for them
// (estimate: not with --demo or --live).
void AddStereoInputs(CLI::App& cmd, StereoPaths& paths, bool required);
// --fitness-options FILE, --optimizer FILE, --search FILE (the optimizer's and fitness's JSON).
CLI::Option* AddFitnessOptionsFile(CLI::App& cmd, std::optional<std::string>& target);
CLI::Option* AddOptimizerFile(CLI::App& cmd, std::optional<std::string>& target);
CLI::Option* AddSearchFile(CLI::App& cmd, std::optional<std::string>& target);
// --live LEFT,RIGHT (live_input.h).
CLI::Option* AddLive(CLI::App& cmd, std::optional<std::string>& target);

}  // namespace photomodel::cli
