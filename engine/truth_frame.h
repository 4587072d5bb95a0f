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

// Of `truth` and its turns about the model's z by `symmetries_deg` (FrameMeta::symmetries_deg), the
// one nearest `estimate` in rotation (`truth` itself on a tie); `turn_deg`, when given, gets that
// turn (0 for `truth`).
Pose NearestSymmetricTruth(const Pose& estimate, const Pose& truth,
                           const std::vector<double>& symmetries_deg, double* turn_deg = nullptr);

}  // namespace photomodel
