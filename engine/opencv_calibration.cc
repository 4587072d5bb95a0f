#include "engine/opencv_calibration.h"

#include <opencv2/core/persistence.hpp>

#include <filesystem>

#include "engine/error.h"

namespace photomodel {
namespace {

cv::Mat FindMatrix(const std::vector<cv::FileStorage>& files, const std::vector<std::string>& paths,
                   const std::string& key, int rows, int cols_min, int cols_max) {
  for (size_t i = 0; i < files.size(); ++i) {
    const cv::FileNode node = files[i][key];
    if (node.empty()) continue;
    cv::Mat m;
    try {
      node >> m;
    } catch (const cv::Exception&) {
      throw InputError(paths[i] + ": " + key, "not a matrix");
    }
    if (m.empty()) throw InputError(paths[i] + ": " + key, "empty matrix");
    m.convertTo(m, CV_64F);
    if (m.total() >= static_cast<size_t>(cols_min) && rows == 1) m = m.reshape(1, 1);
    if (m.rows != rows || m.cols < cols_min || m.cols > cols_max)
      throw InputError(paths[i] + ": " + key, "has shape " + std::to_string(m.rows) + "x" +
                                                 std::to_string(m.cols) + ", expected " +
                                                 std::to_string(rows) + "x" +
                                                 std::to_string(cols_min));
    return m;
  }
  std::string names;
  for (const auto& p : paths) names += (names.empty() ? "" : ", ") + p;
  throw InputError(names, "no matrix \"" + key + "\" found (expected M1, D1, M2, D2, R, T)");
}

PinholeCamera CameraFrom(const cv::Mat& k, const cv::Mat& d, const OpenCvImportOptions& o,
                         const std::string& where) {
  PinholeCamera c;
  c.width = o.width;
  c.height = o.height;
  c.fx = k.at<double>(0, 0);
  c.fy = k.at<double>(1, 1);
  c.cx = k.at<double>(0, 2);
  c.cy = k.at<double>(1, 2);
  // Every coefficient is kept: dropping k4..tau_y of a rational or tilted calibration would shift
  // projections by tens of pixels.
  c.distortion.assign(d.begin<double>(), d.end<double>());
  DistortionModelName(c.distortion.size(), where);
  return c;
}

}  // namespace

StereoRig ImportOpenCvStereoCalibration(const std::vector<std::string>& paths,
                                        const OpenCvImportOptions& options) {
  if (paths.empty()) throw InputError("OpenCV calibration import: no files given");
  std::vector<cv::FileStorage> files;
  for (const auto& p : paths) {
    if (!std::filesystem::exists(p)) throw InputError(p, "file not found");
    cv::FileStorage fs;
    try {
      fs.open(p, cv::FileStorage::READ);
    } catch (const cv::Exception& e) {
      throw InputError(p, "cannot parse as OpenCV YAML/XML");
    }
    if (!fs.isOpened()) throw InputError(p, "cannot parse as OpenCV YAML/XML");
    files.push_back(std::move(fs));
  }
  const cv::Mat m1 = FindMatrix(files, paths, "M1", 3, 3, 3);
  const cv::Mat d1 = FindMatrix(files, paths, "D1", 1, 4, 14);
  const cv::Mat m2 = FindMatrix(files, paths, "M2", 3, 3, 3);
  const cv::Mat d2 = FindMatrix(files, paths, "D2", 1, 4, 14);
  const cv::Mat r = FindMatrix(files, paths, "R", 3, 3, 3);
  const cv::Mat t = FindMatrix(files, paths, "T", 1, 3, 3);

  StereoRig rig;
  std::string names;
  for (const auto& p : paths) names += (names.empty() ? "" : ", ") + p;
  rig.left.camera = CameraFrom(m1, d1, options, names + ": D1");
  rig.right.camera = CameraFrom(m2, d2, options, names + ": D2");
  Eigen::Matrix3d rotation;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) rotation(i, j) = r.at<double>(i, j);
  rig.right.camera_from_hand.linear() = rotation;
  rig.right.camera_from_hand.translation() =
      Eigen::Vector3d(t.at<double>(0, 0), t.at<double>(0, 1), t.at<double>(0, 2)) *
      options.translation_scale_mm;
  rig.Validate(names);
  return rig;
}

}  // namespace photomodel
