// The built-in synthetic example: a rig modelled on the paper's (two 640x480 Sony FCB-IX11A-like
// cameras on the hand, cloth at z = 685 mm), a model camera above the table, and a procedural
// asymmetric shirt on a green sheet. Used by tests, `photomodel render` and the demo estimate.
// The rig's numbers are assumptions (the paper gives none): see docs/formats.md.
#pragma once

#include "engine/frame_source.h"
#include "engine/ideal_renderer.h"
#include "engine/stereo_rig.h"

namespace photomodel {

inline constexpr double kObservationDistanceMm = 685.0;  // paper Sect. 4
Pose ObservationPose();                                  // (0, 0, 685 mm), identity rotation

// 640x480, fx = fy = 750 px (4.2 mm lens on a 1/4-inch CCD at 640 px), no distortion.
PinholeCamera DefaultCamera();
// Baseline 120 mm, each camera toed in to look at the cloth frame at z = 685 mm.
StereoRig DefaultRig();
// The same camera 1000 mm above the table, looking straight down.
ModelCamera DefaultModelCamera();

cv::Vec3b DefaultBackgroundRgb();  // a green sheet
// A T-shirt of about 300 x 330 mm: blue body, red sleeves, a yellow patch off-centre so that no
// rotation maps it onto itself.
PlanarCloth DemoShirt();

StereoFrame RenderIdealStereoFrame(const StereoRig& rig, const PlanarCloth& cloth,
                                   const Pose& hand_from_cloth, const cv::Vec3b& background_rgb);
ModelImagePair RenderIdealModelImages(const ModelCamera& model_camera, const PlanarCloth& cloth,
                                      const cv::Vec3b& background_rgb);

}  // namespace photomodel
