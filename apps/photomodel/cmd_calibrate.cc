// photomodel calibrate: chessboard stereo pairs -> rig JSON, with the RMS reprojection error;
// --hand-eye: chessboard views from several arm poses -> the PA10 JSON's flange_from_hand.
#include <cstdio>
#include <iostream>
#include <memory>

#include "apps/photomodel/cli_options.h"
#include "apps/photomodel/commands.h"
#include "engine/error.h"
#include "hw/calibration/hand_eye.h"
#include "hw/calibration/stereo_calibration.h"
#include "hw/pa10/pa10_kinematics.h"

namespace photomodel::cli {
namespace {

struct CalibrateArgs {
  std::optional<std::string> left, right, list, hand_eye, rig, config;
  std::string pattern = "9x6", camera = "left", method = "tsai", out;
  std::optional<double> square_mm, warn_rms, warn_spread_mm;
  std::optional<long long> distortion_model;
};

void PrintPose(const char* name, const RigidTransform& t) {
  const Eigen::AngleAxisd r(t.linear());
  const Eigen::Vector3d p = t.translation();
  std::printf(
      "%-18s translation (%.2f, %.2f, %.2f) mm, rotation %.3f deg about (%.4f, %.4f, "
      "%.4f)\n",
      name, p.x(), p.y(), p.z(), RadToDeg(r.angle()), r.axis().x(), r.axis().y(), r.axis().z());
}

// The views file's arm poses with --config's kinematics, the board in --rig's camera -> --out,
// the PA10 JSON with flange_from_hand replaced (hw/README.md, "Hand-eye calibration").
int RunHandEye(const CalibrateArgs& args, const ChessboardPattern& pattern) {
  HandEyeOptions options;
  options.pattern = pattern;
  options.camera_side = args.camera == "left" ? 0 : 1;
  options.method = args.method;
  options.warn_spread_mm = args.warn_spread_mm.value_or(2.0);
  options.Validate("--method / --warn-spread-mm");
  Pa10Config config = args.config ? LoadPa10Config(*args.config) : Pa10Config::Default7C();
  const StereoRig rig = LoadRig(*args.rig);
  const std::string& out = args.out;
  const HandEyeImageResult r =
      CalibrateHandEyeFromImages(LoadHandEyeViews(*args.hand_eye, config), rig, options);
  for (const std::string& image : r.skipped)
    std::printf("skipped %s: board not found\n", image.c_str());
  std::printf("views used       %d\n", r.result.views_used);
  PrintPose("flange_from_camera", r.result.flange_from_camera);
  PrintPose("flange_from_hand", r.result.flange_from_hand);
  PrintPose("board in world", r.result.world_from_board);
  std::printf("board spread     %.3f mm, %.4f deg (RMS over the views)\n", r.result.board_spread_mm,
              r.result.board_spread_deg);
  std::printf("reprojection RMS %.3f px (closed form %s alone: %.3f px)\n",
              r.result.reprojection_rms_px, options.method.c_str(),
              r.result.closed_form_reprojection_rms_px);
  if (r.result.Poor(options.warn_spread_mm)) {
    std::fprintf(stderr,
                 "warning: the board's world position scatters by %.3f mm (> %.3f mm) over the "
                 "views: check the recorded arm poses, the DH parameters and the rig calibration\n",
                 r.result.board_spread_mm, options.warn_spread_mm);
  }
  config.flange_from_hand = r.result.flange_from_hand;
  WriteJsonFile(out, Pa10ConfigToJson(config));
  std::printf("wrote %s\n", out.c_str());
  return 0;
}

int Calibrate(const CalibrateArgs& args) {
  StereoCalibrationOptions options;
  options.pattern = ParsePatternSize(args.pattern, "--pattern");
  options.pattern.square_mm = args.square_mm.value_or(25.0);
  if (args.hand_eye) return RunHandEye(args, options.pattern);
  options.warn_rms_px = args.warn_rms.value_or(1.0);
  options.distortion_coefficients = static_cast<int>(args.distortion_model.value_or(5));
  options.Validate("--distortion-model");
  const std::string& out = args.out;
  std::vector<StereoImagePaths> pairs;
  if (args.list) {
    pairs = PairsFromImageList(*args.list);
  } else {
    if (!args.left || !args.right)
      throw InputError("expected --list FILE or both --left GLOB and --right GLOB");
    pairs = PairsFromGlobs(*args.left, *args.right);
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
  std::printf("distortion     %zu coefficients (%s)\n", l.distortion.size(),
              DistortionModelName(l.distortion.size(), "calibration result").c_str());
  std::printf("stereo RMS     %.3f px\n", result.stereo_rms_px);
  if (result.Poor(options.warn_rms_px)) {
    std::fprintf(stderr,
                 "warning: stereo RMS reprojection error %.3f px exceeds %.3f px: check --pattern, "
                 "--square-mm, blurred or mismatched pairs\n",
                 result.stereo_rms_px, options.warn_rms_px);
  }
  SaveRig(result.rig, out);
  std::printf("wrote %s\n", out.c_str());
  return kExitOk;
}

}  // namespace

Command AddCalibrateCommand(CLI::App& parent) {
  CLI::App* cmd = parent.add_subcommand("calibrate", "chessboard stereo pairs -> rig JSON");
  cmd->footer(
      "Stereo calibration from chessboard pairs (findChessboardCorners + cornerSubPix, "
      "calibrateCamera per camera, then stereoCalibrate) -> rig JSON (docs/formats.md). The hand "
      "frame is put at the left camera. Give the pairs as --left/--right globs (sorted, paired in "
      "order) or as --list, an OpenCV image-list XML/YAML (stereo_calib.xml).\n"
      "--hand-eye VIEWS.json --rig RIG.json: hand-eye calibration (cv::calibrateHandEye) from one "
      "camera's views of a fixed board at recorded arm poses -> --out, the PA10 JSON (--config or "
      "the defaults) with flange_from_hand set (hw/README.md).");
  auto a = std::make_shared<CalibrateArgs>();
  CLI::Option* left =
      cmd->add_option("--left", a->left, "left images, e.g. 'calib/left*.png' (quote it)")
          ->type_name("GLOB");
  CLI::Option* right =
      cmd->add_option("--right", a->right, "right images, same count as --left")->type_name("GLOB");
  left->needs(right);
  right->needs(left);
  CLI::Option* list = AddInputFile(*cmd, "--list", a->list, InputKind::kManifest,
                                   "OpenCV image list (<imagelist> left, right, left, right, ...)")
                          ->excludes(left)
                          ->excludes(right);
  cmd->add_option("--pattern", a->pattern, "inner corners per row x per column (default 9x6)")
      ->type_name("CxR");
  AddNumber(*cmd, "--square-mm", a->square_mm, 0, 1e6, true,
            "side of one chessboard square in mm (default 25)");
  AddNumber(*cmd, "--warn-rms", a->warn_rms, 0, 1e6, true,
            "warn when the stereo RMS reprojection error exceeds this many px (default 1)");
  AddInteger(*cmd, "--distortion-model", a->distortion_model, 4, 14,
             "OpenCV distortion coefficients to fit: 5 plumb-bob (default), 8 rational, 12 + thin "
             "prism, 14 + tilted sensor");
  cmd->add_option("--out", a->out, "rig JSON to write (with --hand-eye: the PA10 JSON)")
      ->required()
      ->type_name("FILE");
  CLI::Option* hand_eye =
      AddInputFile(*cmd, "--hand-eye", a->hand_eye, InputKind::kJson,
                   "hand-eye calibration from this views file (images + arm poses)")
          ->excludes(left)
          ->excludes(right)
          ->excludes(list);
  AddInputFile(*cmd, "--rig", a->rig, InputKind::kRig,
               "with --hand-eye: the stereo rig JSON (intrinsics, camera_from_hand)")
      ->needs(hand_eye);
  hand_eye->needs("--rig");
  cmd->add_option("--camera", a->camera,
                  "with --hand-eye: the camera that saw the board, left (default) or right")
      ->type_name("SIDE")
      ->check(CLI::IsMember({"left", "right"}))
      ->needs(hand_eye);
  AddInputFile(*cmd, "--config", a->config, InputKind::kRig,
               "with --hand-eye: PA10 JSON for the kinematics (default: PA10-7C)")
      ->needs(hand_eye);
  cmd->add_option("--method", a->method,
                  "with --hand-eye: tsai (default), park, horaud, andreff, daniilidis")
      ->type_name("NAME")
      ->needs(hand_eye);
  AddNumber(*cmd, "--warn-spread-mm", a->warn_spread_mm, 0, 1e6, true,
            "with --hand-eye: warn when the board scatters more (default 2)")
      ->needs(hand_eye);
  return {cmd, [a] { return Calibrate(*a); }};
}

}  // namespace photomodel::cli
