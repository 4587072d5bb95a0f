#include "hw/calibration/hand_eye.h"

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include "engine/error.h"
#include "hw/calibration/hand_eye_refinement.h"
#include "hw/pa10/pa10_kinematics.h"

namespace photomodel {
namespace {

cv::HandEyeCalibrationMethod MethodFromName(const std::string& name, const std::string& where) {
  if (name == "tsai") return cv::CALIB_HAND_EYE_TSAI;
  if (name == "park") return cv::CALIB_HAND_EYE_PARK;
  if (name == "horaud") return cv::CALIB_HAND_EYE_HORAUD;
  if (name == "andreff") return cv::CALIB_HAND_EYE_ANDREFF;
  if (name == "daniilidis") return cv::CALIB_HAND_EYE_DANIILIDIS;
  throw InputError(where,
                   "method \"" + name + "\": expected tsai, park, horaud, andreff or daniilidis");
}

cv::Mat ToCv(const Eigen::Matrix3d& m) {
  cv::Mat out;
  cv::eigen2cv(m, out);
  return out;
}

cv::Mat ToCv(const Eigen::Vector3d& v) {
  cv::Mat out;
  cv::eigen2cv(v, out);
  return out;
}

RigidTransform FromCv(const cv::Mat& rotation, const cv::Mat& translation) {
  Eigen::Matrix3d r;
  Eigen::Vector3d t;
  cv::Mat r64, t64;
  rotation.convertTo(r64, CV_64F);
  translation.convertTo(t64, CV_64F);
  if (r64.total() == 3) cv::Rodrigues(r64.clone(), r64);
  cv::cv2eigen(r64, r);
  cv::cv2eigen(t64.reshape(1, 3), t);
  RigidTransform out = RigidTransform::Identity();
  out.linear() = r;
  out.translation() = t;
  return out;
}

// The board's pose in the camera from its detected corners (solvePnP, the camera's distortion).
RigidTransform CameraFromBoard(const HandEyeObservation& view, const PinholeCamera& camera,
                               const std::vector<cv::Point3f>& board) {
  cv::Mat rvec, tvec;
  if (!cv::solvePnP(board, view.corners, camera.CameraMatrix(), camera.DistortionCoeffs(), rvec,
                    tvec)) {
    throw InputError(view.label, "solvePnP found no board pose from the detected corners");
  }
  return FromCv(rvec, tvec);
}

// Mean of rigid transforms: arithmetic mean of translations, normalised sum of sign-aligned
// quaternions for the rotation (accurate for the small scatter a calibration has).
RigidTransform MeanTransform(const std::vector<RigidTransform>& transforms) {
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  Eigen::Vector4d q_sum = Eigen::Vector4d::Zero();
  const Eigen::Quaterniond first(transforms.front().linear());
  for (const auto& x : transforms) {
    t += x.translation();
    Eigen::Quaterniond q(x.linear());
    if (q.dot(first) < 0) q.coeffs() = -q.coeffs();
    q_sum += q.coeffs();
  }
  RigidTransform mean = RigidTransform::Identity();
  mean.linear() = Eigen::Quaterniond(q_sum.normalized()).toRotationMatrix();
  mean.translation() = t / static_cast<double>(transforms.size());
  return mean;
}

}  // namespace

void HandEyeOptions::Validate(const std::string& where) const {
  pattern.Validate(where);
  if (camera_side != 0 && camera_side != 1)
    throw InputError(where, "camera: expected left or right");
  MethodFromName(method, where);
  if (min_views < 3) throw InputError(where, "min_views: expected at least 3");
  if (!(warn_spread_mm > 0)) throw InputError(where, "warn_spread_mm: expected a positive value");
}

HandEyeResult SolveHandEye(const std::vector<HandEyeObservation>& views, const StereoRig& rig,
                           const HandEyeOptions& options) {
  options.Validate("hand-eye options");
  if (static_cast<int>(views.size()) < options.min_views) {
    throw InputError("hand-eye calibration",
                     std::to_string(views.size()) +
                         " views with the board found, expected at "
                         "least " +
                         std::to_string(options.min_views) +
                         " (arm poses whose rotations differ about two or more axes)");
  }
  const RigCamera& rig_camera = rig[options.camera_side];
  const std::vector<cv::Point3f> board = options.pattern.ObjectPoints();
  std::vector<cv::Mat> r_flange, t_flange, r_board, t_board;
  std::vector<RigidTransform> camera_from_board;
  for (const HandEyeObservation& view : views) {
    if (view.corners.size() != board.size()) {
      throw InputError(view.label, std::to_string(view.corners.size()) + " corners, expected " +
                                       std::to_string(board.size()));
    }
    camera_from_board.push_back(CameraFromBoard(view, rig_camera.camera, board));
    r_flange.push_back(ToCv(Eigen::Matrix3d(view.world_from_flange.linear())));
    t_flange.push_back(ToCv(Eigen::Vector3d(view.world_from_flange.translation())));
    r_board.push_back(ToCv(Eigen::Matrix3d(camera_from_board.back().linear())));
    t_board.push_back(ToCv(Eigen::Vector3d(camera_from_board.back().translation())));
  }
  cv::Mat r_x, t_x;
  cv::calibrateHandEye(r_flange, t_flange, r_board, t_board, r_x, t_x,
                       MethodFromName(options.method, "hand-eye options"));

  HandEyeResult result;
  result.views_used = static_cast<int>(views.size());
  result.flange_from_camera = FromCv(r_x, t_x);

  // The board through the closed-form estimate, averaged; then both refined on all corners.
  std::vector<RigidTransform> board_in_world;
  for (size_t i = 0; i < views.size(); ++i)
    board_in_world.push_back(views[i].world_from_flange * result.flange_from_camera *
                             camera_from_board[i]);
  result.world_from_board = MeanTransform(board_in_world);
  result.closed_form_reprojection_rms_px = HandEyeReprojectionRms(
      views, rig_camera.camera, board, result.flange_from_camera, result.world_from_board);
  if (options.refine) {
    RefineHandEye(views, rig_camera.camera, board, &result.flange_from_camera,
                  &result.world_from_board);
  }
  result.flange_from_hand = result.flange_from_camera * rig_camera.camera_from_hand;
  result.reprojection_rms_px = HandEyeReprojectionRms(
      views, rig_camera.camera, board, result.flange_from_camera, result.world_from_board);

  // The scatter of the views' own board poses (solvePnP) about the estimate's board pose.
  double position_sq = 0, angle_sq = 0;
  for (size_t i = 0; i < views.size(); ++i) {
    const RigidTransform delta = result.world_from_board.inverse() * views[i].world_from_flange *
                                 result.flange_from_camera * camera_from_board[i];
    position_sq += delta.translation().squaredNorm();
    angle_sq += std::pow(Eigen::AngleAxisd(delta.linear()).angle(), 2);
  }
  const double n = static_cast<double>(views.size());
  result.board_spread_mm = std::sqrt(position_sq / n);
  result.board_spread_deg = RadToDeg(std::sqrt(angle_sq / n));
  return result;
}

std::vector<HandEyeViewFile> LoadHandEyeViews(const std::string& path, const Pa10Config& pa10) {
  const Json json = ReadJsonFile(path);
  const JsonReader r(json, path);
  r.RequireObject();
  r.RejectUnknownKeys({"format", "version", "description", "views"});
  if (r.String("format") != "photomodel.hand_eye_views")
    r.Fail("format", "expected \"photomodel.hand_eye_views\"");
  if (r.Integer("version") != 1) r.Fail("version", "expected 1");
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  const JsonReader list = r.ArrayMember("views");
  std::vector<HandEyeViewFile> views;
  for (size_t i = 0; i < list.ArraySize(); ++i) {
    const JsonReader v = list.Element(i);
    v.RejectUnknownKeys({"image", "joints_deg", "world_from_flange"});
    HandEyeViewFile view;
    const std::filesystem::path image = v.String("image");
    view.image = image.is_absolute() ? image.string() : (folder / image).string();
    if (v.Has("joints_deg") == v.Has("world_from_flange"))
      v.Fail("", "expected exactly one of \"joints_deg\" (7 angles) or \"world_from_flange\"");
    if (v.Has("joints_deg")) {
      const std::vector<double> deg = v.NumberArray("joints_deg", kPa10Joints);
      JointVector q;
      for (int j = 0; j < kPa10Joints; ++j) q[j] = DegToRad(deg[j]);
      if (!pa10.WithinLimits(q)) v.Fail("joints_deg", "outside the PA10's joint limits");
      view.world_from_flange = WorldFromFlange(pa10, q);
    } else {
      view.world_from_flange = TransformFromJson(v.Child("world_from_flange"));
    }
    views.push_back(view);
  }
  return views;
}

HandEyeImageResult CalibrateHandEyeFromImages(const std::vector<HandEyeViewFile>& views,
                                              const StereoRig& rig, const HandEyeOptions& options) {
  options.Validate("hand-eye options");
  const PinholeCamera& camera = rig[options.camera_side].camera;
  HandEyeImageResult out;
  std::vector<HandEyeObservation> observations;
  for (const HandEyeViewFile& view : views) {
    const cv::Mat grey = ReadGreyImage(view.image);
    if (grey.cols != camera.width || grey.rows != camera.height) {
      throw InputError(view.image, "image is " + std::to_string(grey.cols) + "x" +
                                       std::to_string(grey.rows) + ", the rig's camera expects " +
                                       std::to_string(camera.width) + "x" +
                                       std::to_string(camera.height));
    }
    auto corners = FindChessboard(grey, options.pattern);
    if (!corners) {
      out.skipped.push_back(view.image);
      continue;
    }
    observations.push_back({view.image, view.world_from_flange, std::move(*corners)});
  }
  out.result = SolveHandEye(observations, rig, options);
  return out;
}

}  // namespace photomodel
