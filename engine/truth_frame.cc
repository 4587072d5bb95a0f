#include "engine/truth_frame.h"

#include <cmath>

#include "engine/error.h"

namespace photomodel {

namespace {

// Where the model's origin lies in the cloth's frame: the model camera looks straight down with
// the cloth's frame on its axis, so S_in's centroid lies this far from the axis.
Eigen::Vector2d ModelOriginInClothFrame(const PhotoModel& model, const ModelCamera& model_camera) {
  return {(model.origin_px.x - model_camera.camera.cx) * model_camera.MmPerPixelX(),
          (model.origin_px.y - model_camera.camera.cy) * model_camera.MmPerPixelY()};
}

}  // namespace

std::optional<Pose> GroundTruthInModelFrame(const FrameMeta& meta, const PhotoModel& model,
                                            const ModelCamera& model_camera,
                                            const std::string& where) {
  if (!meta.ground_truth || meta.truth_frame == TruthFrame::kModel) return meta.ground_truth;
  if (!std::isfinite(model.origin_px.x) || !std::isfinite(model.origin_px.y))
    throw InputError(where,
                     "the ground truth is of the cloth's frame on the model camera's axis, and the "
                     "photo-model has no origin_px to move it to its own frame: rebuild the model");
  return WithModelOrigin(*meta.ground_truth, ModelOriginInClothFrame(model, model_camera));
}

ClothSymmetry SymmetryInModelFrame(const FrameMeta& meta, const PhotoModel& model,
                                   const ModelCamera& model_camera) {
  ClothSymmetry symmetry{meta.symmetries_deg, Eigen::Vector2d::Zero()};
  if (!symmetry.turns_deg.empty() && meta.truth_frame == TruthFrame::kModelCameraAxis &&
      std::isfinite(model.origin_px.x) && std::isfinite(model.origin_px.y))
    symmetry.centre_mm = -ModelOriginInClothFrame(model, model_camera);
  return symmetry;
}

Pose TurnedTruth(const Pose& truth, double turn_deg, const Eigen::Vector2d& centre_mm) {
  return WithModelOrigin(TurnedAboutModelZ(WithModelOrigin(truth, centre_mm), turn_deg), -centre_mm);
}

Pose NearestSymmetricTruth(const Pose& estimate, const Pose& truth, const ClothSymmetry& symmetry,
                           double* turn_deg) {
  double best_turn = 0;
  double best_error = RotationErrorDeg(estimate, truth);
  for (double turn : symmetry.turns_deg) {
    const double error = RotationErrorDeg(estimate, TurnedTruth(truth, turn, symmetry.centre_mm));
    if (error < best_error) {
      best_error = error;
      best_turn = turn;
    }
  }
  if (turn_deg) *turn_deg = best_turn;
  return best_turn == 0 ? truth : TurnedTruth(truth, best_turn, symmetry.centre_mm);
}

}  // namespace photomodel
