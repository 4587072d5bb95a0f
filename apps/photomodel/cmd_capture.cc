// photomodel capture: run a capture session (model images, stereo pairs per light and lux) into
// a dataset folder; an interrupted session continues when run again.
#include <iostream>

#include "apps/photomodel/cli_args.h"
#include "apps/photomodel/commands.h"
#include "engine/batch/output_directory.h"
#include "engine/error.h"
#include "hw/session/capture_session.h"

namespace photomodel::cli {

int RunCapture(int argc, char** argv) {
  Args args(
      "capture",
      "Run a capture session SESSION.json (hw/README.md): for each cloth the model camera's "
      "background and cloth images, then stereo pairs at each light source and lux level, the "
      "lux reading from the file or the prompt, the hand pose when an arm is configured. Writes "
      "the dataset format (datasets/); the manifest is saved after every pair, so an "
      "interrupted session leaves a valid partial dataset and continues when run again.",
      {{"out", "DIR", "dataset folder to write (or continue)"},
       {"no-prompt", "", "do not wait for Enter between steps (overrides the session's prompt)"},
       {"overwrite", "", "write into a non-empty --out that is not a dataset (never a run directory)"}},
      argc, argv, 2);
  if (args.HelpRequested()) {
    std::cout << args.HelpText();
    return 0;
  }
  if (args.Positional().size() != 1) throw InputError("capture", "expected one SESSION.json");
  CaptureSessionSpec spec = LoadCaptureSession(args.Positional()[0]);
  RequireOwnOutput(args.Get("out"), OutputKind::kDataset, true, args.Has("overwrite"), "capture");
  if (args.Has("no-prompt")) spec.prompt = false;
  const CaptureSummary s = RunCaptureSession(spec, args.Get("out"), std::cin, std::cout);
  std::cout << "wrote " << args.Get("out") << ": " << s.model_images_written
            << " model image pairs, " << s.frames_written << " stereo pairs ("
            << s.frames_already_present << " already there, " << s.frames_total
            << " in the session)\n";
  return 0;
}

}  // namespace photomodel::cli
