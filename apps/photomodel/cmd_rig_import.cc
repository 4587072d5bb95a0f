// photomodel rig-import: OpenCV stereo calibration files -> rig JSON.
#include <iostream>
#include <memory>
#include <vector>

#include "apps/photomodel/cli_common.h"
#include "apps/photomodel/commands.h"
#include "engine/opencv_calibration.h"

namespace photomodel::cli {
namespace {

struct RigImportArgs {
  std::vector<std::string> files;
  std::optional<long long> width, height;
  std::optional<double> unit_mm;
  std::string out;
};

int RigImport(const RigImportArgs& a) {
  OpenCvImportOptions options;
  options.width = static_cast<int>(a.width.value_or(640));
  options.height = static_cast<int>(a.height.value_or(480));
  options.translation_scale_mm = a.unit_mm.value_or(1.0);
  const StereoRig rig = ImportOpenCvStereoCalibration(a.files, options);
  SaveRig(rig, a.out);
  std::cout << "wrote " << a.out << "\n";
  return kExitOk;
}

}  // namespace

Command AddRigImportCommand(CLI::App& parent) {
  CLI::App* cmd = parent.add_subcommand("rig-import", "OpenCV stereo calibration -> rig JSON");
  cmd->footer(
      "Converts OpenCV stereo calibration files (YAML/XML with M1, D1, M2, D2, R, T, as OpenCV's "
      "stereo_calib sample writes them; one file or several, e.g. intrinsics.yml extrinsics.yml) "
      "into a rig JSON. The hand frame is put at the left camera.");
  auto a = std::make_shared<RigImportArgs>();
  cmd->add_option("CALIBRATION", a->files, "OpenCV calibration files (YAML or XML)")
      ->required()
      ->type_name("FILE")
      ->check(InputGate(InputKind::kRig));
  AddInteger(*cmd, "--width", a->width, 1, 100000,
             "image width (OpenCV's files do not store it; default 640)");
  AddInteger(*cmd, "--height", a->height, 1, 100000, "image height (default 480)");
  AddNumber(*cmd, "--unit-mm", a->unit_mm, 0, 1e6, true,
            "millimetres per unit of T (e.g. the chessboard square size; default 1)");
  cmd->add_option("--out", a->out, "rig JSON to write")->required()->type_name("FILE");
  return {cmd, [a] { return RigImport(*a); }};
}

}  // namespace photomodel::cli
