#include "apps/photomodel/cli_options.h"

#include <limits>

#include "apps/photomodel/cli_numbers.h"
#include "datasets/image_io.h"
#include "engine/error.h"

namespace photomodel::cli {

CLI::Validator InputGate(InputKind kind) {
  return CLI::Validator(
      [kind](std::string& path) -> std::string {
        try {
          RequireRegularInput(path, kind);
        } catch (const InputError& e) {
          return e.what();
        }
        return {};
      },
      "");
}

namespace {

CLI::Validator ImageHeader() {
  return CLI::Validator(
      [](std::string& path) -> std::string {
        int width = 0, height = 0, channels = 0;
        std::string error;
        if (!ProbeImage(path, &width, &height, &channels, &error)) return path + ": " + error;
        return {};
      },
      "");
}

}  // namespace

CLI::Option* AddInteger(CLI::App& cmd, const std::string& name, std::optional<long long>& target,
                        long long lo, long long hi, const std::string& help) {
  return cmd
      .add_option_function<std::string>(
          name, [&target](const std::string& text) { target = ParseDecimalInteger(text); },
          help + " [" + IntegerRangeText(lo, hi) + "]")
      ->type_name("N")
      ->check(IntegerIn(lo, hi));
}

CLI::Option* AddNumber(CLI::App& cmd, const std::string& name, std::optional<double>& target,
                       double lo, double hi, bool open_lo, const std::string& help) {
  return cmd
      .add_option_function<std::string>(
          name, [&target](const std::string& text) { target = ParseDecimalNumber(text); },
          help + (lo == -std::numeric_limits<double>::infinity() ? std::string()
                                                                  : " [" + NumberRangeText(lo, hi, open_lo) + "]"))
      ->type_name("X")
      ->check(NumberIn(lo, hi, open_lo));
}

CLI::Option* AddInputFile(CLI::App& cmd, const std::string& name, std::optional<std::string>& target,
                          InputKind kind, const std::string& help) {
  return cmd.add_option(name, target, help)->type_name("FILE")->check(InputGate(kind));
}

CLI::Option* AddInputFile(CLI::App& cmd, const std::string& name, std::string& target,
                          InputKind kind, const std::string& help) {
  return cmd.add_option(name, target, help)->type_name("FILE")->check(InputGate(kind));
}

CLI::Option* AddImageFile(CLI::App& cmd, const std::string& name, std::optional<std::string>& target,
                          const std::string& help) {
  return cmd.add_option(name, target, help)->type_name("IMAGE")->check(ImageHeader());
}

CLI::Option* AddJobs(CLI::App& cmd, std::optional<long long>& target, const std::string& help) {
  return AddInteger(cmd, "--jobs", target, 1, kMaxJobs, help);
}

CLI::Option* AddSeed(CLI::App& cmd, std::optional<long long>& target, const std::string& help) {
  return AddInteger(cmd, "--seed", target, 0, std::numeric_limits<long long>::max(), help);
}

CLI::Option* AddJson(CLI::App& cmd, bool& target, const std::string& help) {
  return cmd.add_flag("--json", target, help);
}

CLI::Option* AddQuiet(CLI::App& cmd, bool& target, const std::string& help) {
  return cmd.add_flag("--quiet", target, help);
}

CLI::Option* AddOverwrite(CLI::App& cmd, bool& target, const std::string& help) {
  return cmd.add_flag("--overwrite", target, help);
}

void AddStereoInputs(CLI::App& cmd, StereoPaths& paths, bool required) {
  CLI::Option* options[] = {
      AddInputFile(cmd, "--model", paths.model, InputKind::kModel,
                   "photo-model JSON (from `photomodel model`)"),
      AddInputFile(cmd, "--rig", paths.rig, InputKind::kRig, "stereo rig JSON (docs/formats.md)"),
      AddImageFile(cmd, "--left", paths.left, "left camera image"),
      AddImageFile(cmd, "--right", paths.right, "right camera image")};
  if (required)
    for (CLI::Option* o : options) o->required();
}

CLI::Option* AddFitnessOptionsFile(CLI::App& cmd, std::optional<std::string>& target) {
  return AddInputFile(cmd, "--fitness-options", target, InputKind::kSpec,
                      "fitness options JSON (docs/fitness.md); default: the paper's");
}

CLI::Option* AddOptimizerFile(CLI::App& cmd, std::optional<std::string>& target) {
  return AddInputFile(cmd, "--optimizer", target, InputKind::kSpec,
                      "optimizer settings JSON, e.g. {\"kind\": \"ga\", \"population\": 60}");
}

CLI::Option* AddSearchFile(CLI::App& cmd, std::optional<std::string>& target) {
  return AddInputFile(cmd, "--search", target, InputKind::kSpec,
                      "search ranges JSON {\"x_mm\": [lo, hi], ...}; default docs/ga.md");
}

CLI::Option* AddLive(CLI::App& cmd, std::optional<std::string>& target) {
  return cmd
      .add_option("--live", target,
                  "grab the stereo pair from live sources instead of --left/--right (v4l2:N, "
                  "gst:PIPELINE, images:PATTERN, file:VIDEO; hw/README.md)")
      ->type_name("LEFT,RIGHT");
}

}  // namespace photomodel::cli
