// A frame's ground truth as the pose of a photo-model's frame. The simulator and the ideal renderer
// know the pose of the cloth's own frame (TruthFrame::kModelCameraAxis), whose origin is where the
// cloth lay under the model camera's axis; the photo-model's origin is S_in's centroid, a few
// millimetres away on cloths with parts of the background's hue (docs/formats.md, "Which point a
// simulated ground truth locates"). Errors, F at the truth and distributions use this pose.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/frame_source.h"
#include "engine/photo_model.h"

namespace photomodel {

// The truth of `meta` as hand_from_model for `model`, made with `model_camera`; nullopt when the
// frame has none. Throws InputError (naming `where`) when the truth needs the model's origin and
// the model has none (a model file written before origin_px was kept).
std::optional<Pose> GroundTruthInModelFrame(const FrameMeta& meta, const PhotoModel& model,
                                            const ModelCamera& model_camera,
                                            const std::string& where);

// A cloth's symmetries as a truth in a photo-model's frame needs them: the turns
// (FrameMeta::symmetries_deg) about the normal of the cloth's plane through `centre_mm`, the point
// of the model's plane the cloth looks the same about. That is the cloth frame's origin (the
// centroid of all of the cloth's texels), not S_in's centroid, the model's origin: on the white
// towel the two lie a millimetre or more apart, and a half turn about the wrong one moves the
// truth by twice that (docs/formats.md, "Which point a simulated ground truth locates").
struct ClothSymmetry {
  std::vector<double> turns_deg;
  Eigen::Vector2d centre_mm = Eigen::Vector2d::Zero();
};

// `meta`'s symmetries for `model`: centred on the cloth's frame when the truth is of the cloth's
// frame, on the model's origin when it is given in the model's frame (a dataset's own truth: the
// centre is not known, and the model's origin is the best guess).
ClothSymmetry SymmetryInModelFrame(const FrameMeta& meta, const PhotoModel& model,
                                   const ModelCamera& model_camera);

// `truth` with the cloth turned by `turn_deg` about its plane's normal through `centre_mm` (model
// frame): an equally true pose of a cloth with that symmetry.
Pose TurnedTruth(const Pose& truth, double turn_deg, const Eigen::Vector2d& centre_mm);

// Of `truth` and its symmetric turns, the one nearest `estimate` in rotation (`truth` itself on a
// tie); `turn_deg`, when given, gets that turn (0 for `truth`).
Pose NearestSymmetricTruth(const Pose& estimate, const Pose& truth, const ClothSymmetry& symmetry,
                           double* turn_deg = nullptr);

}  // namespace photomodel
