// Pose errors on the object's model points, as the BOP toolkit defines them
// (bop_toolkit_lib/pose_error.py; Hodan et al., BOP challenge 2019/2020 evaluation):
//   ADD  = mean_x ||P_est x - P_gt x||            (Hinterstoisser et al. 2012), mm
//   MSSD = max_x  ||P_est x - P_gt x||            mm
//   MSPD = max_x  ||proj(P_est x) - proj(P_gt x)|| px
// for one truth; a caller with a symmetric object takes the minimum over its symmetric truths
// (reports/model_pose_accuracy.cc, engine/pose.h TurnedAboutModelZ), as BOP does.
// The model points x of a cloth are its photo-model's S_in points (z = 0 on the cloth plane);
// S_out lies off the cloth and is not part of the object. P = hand_from_model, and for MSPD
// camera_from_hand of the rig's left camera and its full projection (distortion included).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "engine/photo_model.h"
#include "engine/pose.h"
#include "engine/stereo_rig.h"

namespace photomodel {

struct ObjectModel {
  std::vector<Eigen::Vector3d> points_in_model;  // mm
  double diameter_mm = 0;  // largest distance between two model points (BOP's "diameter")
};

// The S_in points of a photo-model as 3D points; throws InputError naming `where` when the model
// has no inner points.
ObjectModel MakeObjectModel(const PhotoModel& model, const std::string& where);

double AddError(const Pose& estimate, const Pose& truth, const ObjectModel& object);
double MssdError(const Pose& estimate, const Pose& truth, const ObjectModel& object);
// Infinity when a point of either pose is not in front of the camera.
double MspdError(const Pose& estimate, const Pose& truth, const ObjectModel& object,
                 const RigCamera& camera);

// BOP's correctness thresholds: MSSD within tau * diameter, tau = 0.05, 0.10, ..., 0.50; MSPD
// within tau * width / 640 px, tau = 5, 10, ..., 50; ADD within 0.1 * diameter.
std::vector<double> MssdThresholdFractions();
std::vector<double> MspdThresholdsPx(int image_width);
constexpr double kAddThresholdFraction = 0.1;

// Average recall (BOP's AR_MSSD, AR_MSPD): the mean over thresholds of the fraction of errors
// <= threshold. NaN for no errors.
double AverageRecall(const std::vector<double>& errors, const std::vector<double>& thresholds);

}  // namespace photomodel
