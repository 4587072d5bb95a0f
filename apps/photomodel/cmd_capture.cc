// photomodel capture: run a capture session (model images, stereo pairs per light and lux) into
// a dataset folder; an interrupted session continues when run again.
#include <iostream>
#include <memory>

#include "apps/photomodel/cli_options.h"
#include "apps/photomodel/commands.h"
#include "engine/batch/output_directory.h"
#include "engine/error.h"
#include "hw/session/capture_session.h"

namespace photomodel::cli {

namespace {

struct CaptureArgs {
  std::string session, out;
  bool no_prompt = false, overwrite = false;
};

int Capture(const CaptureArgs& a) {
  CaptureSessionSpec spec = LoadCaptureSession(a.session);
  RequireOwnOutput(a.out, OutputKind::kDataset, true, a.overwrite, "capture");
  if (a.no_prompt) spec.prompt = false;
  const CaptureSummary s = RunCaptureSession(spec, a.out, std::cin, std::cout);
  std::cout << "wrote " << a.out << ": " << s.model_images_written << " model image pairs, "
            << s.frames_written << " stereo pairs (" << s.frames_already_present
            << " already there, " << s.frames_total << " in the session)\n";
  return kExitOk;
}

}  // namespace

Command AddCaptureCommand(CLI::App& parent) {
  CLI::App* cmd = parent.add_subcommand(
      "capture", "capture session -> dataset (model images, stereo pairs)");
  cmd->footer(
      "Runs a capture session SESSION (hw/README.md): for each cloth the model camera's "
      "background and cloth images, then stereo pairs at each light source and lux level, the "
      "lux reading from the file or the prompt, the hand pose when an arm is configured. Writes "
      "the dataset format (datasets/); the manifest is saved after every pair, so an interrupted "
      "session leaves a valid partial dataset and continues when run again.");
  auto a = std::make_shared<CaptureArgs>();
  AddInputFile(*cmd, "SESSION", a->session, InputKind::kManifest, "capture session JSON")
      ->required();
  cmd->add_option("--out", a->out, "dataset folder to write (or continue)")
      ->required()
      ->type_name("DIR");
  cmd->add_flag("--no-prompt", a->no_prompt,
                "do not wait for Enter between steps (overrides the session's prompt)");
  AddOverwrite(*cmd, a->overwrite,
               "write into a non-empty --out that is not a dataset (never a run directory)");
  return {cmd, [a] { return Capture(*a); }};
}

}  // namespace photomodel::cli
