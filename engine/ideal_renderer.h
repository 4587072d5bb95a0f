// A minimal ideal renderer for tests and demos: a planar textured cloth lying on a uniform
// background plane, seen by a pinhole camera (distortion included). No lighting, no noise: the
// physically based simulator lives in datasets/.
#pragma once

#include <opencv2/core.hpp>

#include "engine/camera.h"
#include "engine/pose.h"

namespace photomodel {

struct PlanarCloth {
  cv::Mat texture_rgba;        // CV_8UC4 RGBA; alpha > 0 is cloth
  double mm_per_texel = 1.0;   // texture scale on the cloth plane
  // The cloth frame's origin is the alpha-weighted centroid of the texture, x and y along the
  // texture's axes, z away from the viewer: the same frame a photo-model of it uses.
  cv::Point2d OriginTexel() const;
};

// Per pixel, the point on the cloth plane (x_mm, y_mm) that the pixel's centre sees, or NaN when
// the ray misses the plane. CV_32FC2. Shared by the ideal renderer and the simulator.
cv::Mat ComputePlaneMap(const PinholeCamera& camera, const RigidTransform& camera_from_plane);

// Renders RGB (CV_8UC3) with `supersample` x `supersample` samples per pixel.
cv::Mat RenderPlanarCloth(const PinholeCamera& camera, const RigidTransform& camera_from_cloth,
                          const PlanarCloth& cloth, const cv::Vec3b& background_rgb,
                          int supersample = 2);

}  // namespace photomodel
