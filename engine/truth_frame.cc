#include "engine/truth_frame.h"

#include <cmath>

#include "engine/error.h"

namespace photomodel {

std::optional<Pose> GroundTruthInModelFrame(const FrameMeta& meta, const PhotoModel& model,
                                            const ModelCamera& model_camera,
                                            const std::string& where) {
  if (!meta.ground_truth || meta.truth_frame == TruthFrame::kModel) return meta.ground_truth;
  if (!std::isfinite(model.origin_px.x) || !std::isfinite(model.origin_px.y))
    throw InputError(where,
                     "the ground truth is of the cloth's frame on the model camera's axis, and the "
                     "photo-model has no origin_px to move it to its own frame: rebuild the model");
  // The model camera looks straight down: the model's origin lies this far from the camera's axis.
  const Eigen::Vector2d origin_mm(
      (model.origin_px.x - model_camera.camera.cx) * model_camera.MmPerPixelX(),
      (model.origin_px.y - model_camera.camera.cy) * model_camera.MmPerPixelY());
  return WithModelOrigin(*meta.ground_truth, origin_mm);
}

Pose NearestSymmetricTruth(const Pose& estimate, const Pose& truth,
                           const std::vector<double>& symmetries_deg, double* turn_deg) {
  double best_turn = 0;
  double best_error = RotationErrorDeg(estimate, truth);
  for (double turn : symmetries_deg) {
    const double error = RotationErrorDeg(estimate, TurnedAboutModelZ(truth, turn));
    if (error < best_error) {
      best_error = error;
      best_turn = turn;
    }
  }
  if (turn_deg) *turn_deg = best_turn;
  return best_turn == 0 ? truth : TurnedAboutModelZ(truth, best_turn);
}

}  // namespace photomodel
