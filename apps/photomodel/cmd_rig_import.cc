// photomodel rig-import: OpenCV stereo calibration files -> rig JSON.
#include <iostream>

#include "apps/photomodel/cli_common.h"
#include "engine/error.h"
#include "apps/photomodel/commands.h"
#include "engine/opencv_calibration.h"

namespace photomodel::cli {

int RunRigImport(int argc, char** argv) {
  Args args("rig-import",
            "Convert OpenCV stereo calibration files (YAML/XML with M1, D1, M2, D2, R, T, as "
            "OpenCV's stereo_calib sample writes them) into a rig JSON.\nThe hand frame is put at "
            "the left camera. Files are given as positional arguments.",
            {{"width", "PX", "image width (OpenCV's files do not store it; default 640)"},
             {"height", "PX", "image height (default 480)"},
             {"unit-mm", "MM", "millimetres per unit of T (e.g. the chessboard square size; default 1)"},
             {"out", "FILE", "rig JSON to write"}},
            argc, argv, 2);
  if (args.HelpRequested()) {
    std::cout << args.HelpText();
    return 0;
  }
  OpenCvImportOptions options;
  options.width = static_cast<int>(args.GetInt("width", 640));
  options.height = static_cast<int>(args.GetInt("height", 480));
  options.translation_scale_mm = args.GetDouble("unit-mm", 1.0);
  if (!(options.translation_scale_mm > 0)) throw InputError("--unit-mm", "expected a positive scale");
  const StereoRig rig = ImportOpenCvStereoCalibration(args.Positional(), options);
  SaveRig(rig, args.Get("out"));
  std::cout << "wrote " << args.Get("out") << "\n";
  return 0;
}

}  // namespace photomodel::cli
