// photomodel calibrate: chessboard stereo pairs -> rig JSON, with the RMS reprojection error.
#include <cstdio>
#include <iostream>

#include "apps/photomodel/cli_args.h"
#include "apps/photomodel/commands.h"
#include "engine/error.h"
#include "hw/calibration/stereo_calibration.h"

namespace photomodel::cli {

int RunCalibrate(int argc, char** argv) {
  Args args(
      "calibrate",
      "Stereo calibration from chessboard pairs (findChessboardCorners + cornerSubPix, "
      "calibrateCamera per camera, then stereoCalibrate) -> rig JSON (docs/formats.md).\n"
      "The hand frame is put at the left camera. Give the pairs as --left/--right globs "
      "(sorted, paired in order) or as --list, an OpenCV image-list XML/YAML (stereo_calib.xml).",
      {{"left", "GLOB", "left images, e.g. 'calib/left*.png' (quote it)"},
       {"right", "GLOB", "right images, same count as --left"},
       {"list", "FILE", "OpenCV image list (<imagelist> left, right, left, right, ...)"},
       {"pattern", "CxR", "inner corners per row x per column (default 9x6)"},
       {"square-mm", "MM", "side of one chessboard square in mm (default 25)"},
       {"warn-rms", "PX", "warn when the stereo RMS reprojection error exceeds this (default 1)"},
       {"out", "FILE", "rig JSON to write"}},
      argc, argv, 2);
  if (args.HelpRequested()) {
    std::cout << args.HelpText();
    return 0;
  }
  StereoCalibrationOptions options;
  options.pattern = ParsePatternSize(args.Get("pattern", "9x6"), "--pattern");
  options.pattern.square_mm = args.GetDouble("square-mm", 25.0);
  if (!(options.pattern.square_mm > 0))
    throw InputError("--square-mm", "expected a positive length");
  options.warn_rms_px = args.GetDouble("warn-rms", 1.0);
  if (!(options.warn_rms_px > 0)) throw InputError("--warn-rms", "expected a positive value in px");
  const std::string out = args.Get("out");

  std::vector<StereoImagePaths> pairs;
  if (args.Has("list")) {
    if (args.Has("left") || args.Has("right")) {
      throw InputError("--list", "give either --list or --left/--right, not both");
    }
    pairs = PairsFromImageList(args.Get("list"));
  } else {
    if (!args.Has("left") || !args.Has("right")) {
      throw InputError("calibrate", "expected --list FILE or both --left GLOB and --right GLOB");
    }
    pairs = PairsFromGlobs(args.Get("left"), args.Get("right"));
  }
  const StereoCalibrationResult result = CalibrateStereo(pairs, options);
  for (const PairDetection& p : result.pairs) {
    if (!p.used)
      std::printf("skipped %s / %s: %s\n", p.paths.left.c_str(), p.paths.right.c_str(),
                  p.reason.c_str());
  }
  const auto& l = result.rig.left.camera;
  const auto& r = result.rig.right.camera;
  const Eigen::Vector3d t = result.rig.right.camera_from_hand.translation();
  std::printf("pairs used     %d of %zu\n", result.pairs_used, result.pairs.size());
  std::printf("left camera    fx %.2f fy %.2f cx %.2f cy %.2f  (alone: RMS %.3f px)\n", l.fx, l.fy,
              l.cx, l.cy, result.left_rms_px);
  std::printf("right camera   fx %.2f fy %.2f cx %.2f cy %.2f  (alone: RMS %.3f px)\n", r.fx, r.fy,
              r.cx, r.cy, result.right_rms_px);
  std::printf("baseline       %.2f mm, T = (%.2f, %.2f, %.2f) mm\n", result.baseline_mm, t.x(),
              t.y(), t.z());
  std::printf("stereo RMS     %.3f px\n", result.stereo_rms_px);
  if (result.Poor(options.warn_rms_px)) {
    std::fprintf(stderr,
                 "warning: stereo RMS reprojection error %.3f px exceeds %.3f px: check --pattern, "
                 "--square-mm, blurred or mismatched pairs\n",
                 result.stereo_rms_px, options.warn_rms_px);
  }
  SaveRig(result.rig, out);
  std::printf("wrote %s\n", out.c_str());
  return 0;
}

}  // namespace photomodel::cli
