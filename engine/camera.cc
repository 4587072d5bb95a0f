#include "engine/camera.h"

#include <cmath>

#include "engine/error.h"

namespace photomodel {

bool PinholeCamera::HasDistortion() const {
  for (double d : distortion)
    if (d != 0.0) return true;
  return false;
}

bool PinholeCamera::ProjectPinhole(const Eigen::Vector3d& p, Eigen::Vector2d* pixel) const {
  if (p.z() <= 0) return false;
  const double inv_z = 1.0 / p.z();
  *pixel = Eigen::Vector2d(fx * p.x() * inv_z + cx, fy * p.y() * inv_z + cy);
  return true;
}

bool PinholeCamera::Project(const Eigen::Vector3d& p, Eigen::Vector2d* pixel) const {
  if (p.z() <= 0) return false;
  const double x = p.x() / p.z();
  const double y = p.y() / p.z();
  const double k1 = distortion[0], k2 = distortion[1], p1 = distortion[2], p2 = distortion[3],
               k3 = distortion[4];
  const double r2 = x * x + y * y;
  const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
  const double xd = x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x);
  const double yd = y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y;
  *pixel = Eigen::Vector2d(fx * xd + cx, fy * yd + cy);
  return true;
}

Eigen::Vector3d PinholeCamera::UnprojectPinhole(const Eigen::Vector2d& pixel) const {
  return Eigen::Vector3d((pixel.x() - cx) / fx, (pixel.y() - cy) / fy, 1.0);
}

Eigen::Vector3d PinholeCamera::UnprojectDistorted(const Eigen::Vector2d& pixel) const {
  const double xd = (pixel.x() - cx) / fx, yd = (pixel.y() - cy) / fy;
  if (!HasDistortion()) return Eigen::Vector3d(xd, yd, 1.0);
  const double k1 = distortion[0], k2 = distortion[1], p1 = distortion[2], p2 = distortion[3],
               k3 = distortion[4];
  double x = xd, y = yd;
  // Fixed-point iteration as in cv::undistortPoints; converges for realistic lenses.
  for (int i = 0; i < 20; ++i) {
    const double r2 = x * x + y * y;
    const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
    const double dx = 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x);
    const double dy = p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y;
    x = (xd - dx) / radial;
    y = (yd - dy) / radial;
  }
  return Eigen::Vector3d(x, y, 1.0);
}

cv::Mat PinholeCamera::CameraMatrix() const {
  return (cv::Mat_<double>(3, 3) << fx, 0, cx, 0, fy, cy, 0, 0, 1);
}

cv::Mat PinholeCamera::DistortionCoeffs() const {
  return (cv::Mat_<double>(1, 5) << distortion[0], distortion[1], distortion[2], distortion[3],
          distortion[4]);
}

PinholeCamera PinholeCamera::WithoutDistortion() const {
  PinholeCamera c = *this;
  c.distortion = {0, 0, 0, 0, 0};
  return c;
}

void PinholeCamera::Validate(const std::string& where) const {
  if (width <= 0 || height <= 0)
    throw InputError(where, "image size " + std::to_string(width) + "x" + std::to_string(height) +
                                " is invalid, expected positive width and height");
  if (!(fx > 0) || !(fy > 0) || !std::isfinite(fx) || !std::isfinite(fy))
    throw InputError(where, "focal length must be positive and finite (fx, fy)");
  if (!std::isfinite(cx) || !std::isfinite(cy))
    throw InputError(where, "principal point (cx, cy) must be finite");
  for (double d : distortion)
    if (!std::isfinite(d)) throw InputError(where, "distortion coefficients must be finite");
}

Json CameraToJson(const PinholeCamera& c) {
  return Json{{"width", c.width}, {"height", c.height}, {"fx", c.fx},
              {"fy", c.fy},       {"cx", c.cx},         {"cy", c.cy},
              {"distortion", std::vector<double>(c.distortion.begin(), c.distortion.end())}};
}

PinholeCamera CameraFromJson(const JsonReader& r) {
  r.RejectUnknownKeys({"width", "height", "fx", "fy", "cx", "cy", "distortion"});
  PinholeCamera c;
  c.width = r.IntegerIn("width", 1, 100000);
  c.height = r.IntegerIn("height", 1, 100000);
  c.fx = r.NumberIn("fx", 1e-9, NAN);
  c.fy = r.NumberIn("fy", 1e-9, NAN);
  c.cx = r.Number("cx");
  c.cy = r.Number("cy");
  if (r.Has("distortion")) {
    const auto d = r.NumberArray("distortion");
    if (d.size() != 4 && d.size() != 5)
      r.Fail("distortion", "expected 4 or 5 coefficients (k1, k2, p1, p2[, k3]), got " +
                               std::to_string(d.size()));
    for (size_t i = 0; i < d.size(); ++i) c.distortion[i] = d[i];
  }
  c.Validate(r.Where());
  return c;
}

}  // namespace photomodel
