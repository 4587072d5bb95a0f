#include "engine/prepared_frame.h"

#include "engine/error.h"
#include "engine/undistortion.h"

namespace photomodel {
namespace {
std::string SizeText(const cv::Mat& m) {
  return std::to_string(m.cols) + "x" + std::to_string(m.rows);
}
}  // namespace

PreparedFrame PrepareFrame(const StereoRig& rig, const cv::Mat& left_rgb, const cv::Mat& right_rgb,
                           const HueOptions& hue_options, const std::string& where) {
  const cv::Mat* images[2] = {&left_rgb, &right_rgb};
  const char* names[2] = {"left", "right"};
  if (left_rgb.size() != right_rgb.size())
    throw InputError(where, "left image is " + SizeText(left_rgb) + " but right image is " +
                                SizeText(right_rgb) + "; expected the same size");
  PreparedFrame frame;
  for (int side = 0; side < 2; ++side) {
    const cv::Mat& image = *images[side];
    const PinholeCamera& camera = rig[side].camera;
    if (image.empty()) throw InputError(where, std::string(names[side]) + " image is empty");
    if (image.type() != CV_8UC3)
      throw InputError(where, std::string(names[side]) + " image must be 8-bit RGB");
    if (image.cols != camera.width || image.rows != camera.height)
      throw InputError(where, std::string(names[side]) + " image is " + SizeText(image) +
                                  " but the rig's " + names[side] + " camera is " +
                                  std::to_string(camera.width) + "x" +
                                  std::to_string(camera.height));
    frame.hue[side] = UndistortedHue(image, camera, hue_options, &frame.tone[side]);
    frame.camera[side] = camera.WithoutDistortion();
    frame.camera_from_hand[side] = rig[side].camera_from_hand;
  }
  return frame;
}

}  // namespace photomodel
