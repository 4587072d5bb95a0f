#include "engine/camera.h"

#include <Eigen/LU>

#include <cmath>

#include "engine/error.h"

namespace photomodel {

namespace {

// Coefficient i of OpenCV's order, 0 where the model has fewer.
double Coefficient(const std::vector<double>& d, size_t i) { return i < d.size() ? d[i] : 0.0; }

// OpenCV's tilted-sensor projection (the documented computeTiltProjectionMatrix): a rotation by
// tau_x about x, then tau_y about y, projected back onto the z = 1 plane.
Eigen::Matrix3d TiltMatrix(double tau_x, double tau_y) {
  const double cx = std::cos(tau_x), sx = std::sin(tau_x), cy = std::cos(tau_y), sy = std::sin(tau_y);
  Eigen::Matrix3d rot_x, rot_y;
  rot_x << 1, 0, 0, 0, cx, sx, 0, -sx, cx;
  rot_y << cy, 0, -sy, 0, 1, 0, sy, 0, cy;
  const Eigen::Matrix3d rot = rot_y * rot_x;
  Eigen::Matrix3d project_z;
  project_z << rot(2, 2), 0, -rot(0, 2), 0, rot(2, 2), -rot(1, 2), 0, 0, 1;
  return project_z * rot;
}

}  // namespace

std::string DistortionModelName(size_t count, const std::string& where) {
  switch (count) {
    case 0: return "none";
    case 4: return "plumb-bob without k3";
    case 5: return "plumb-bob";
    case 8: return "rational";
    case 12: return "rational + thin prism";
    case 14: return "rational + thin prism + tilted sensor";
    default:
      throw InputError(where, "has " + std::to_string(count) +
                                  " distortion coefficients; OpenCV's models have 4, 5, 8, 12 or 14 "
                                  "(k1 k2 p1 p2 [k3 [k4 k5 k6 [s1 s2 s3 s4 [tau_x tau_y]]]])");
  }
}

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

Eigen::Vector2d PinholeCamera::Distort(const Eigen::Vector2d& normalized) const {
  if (!HasDistortion()) return normalized;
  const auto& d = distortion;
  const double x = normalized.x(), y = normalized.y();
  const double r2 = x * x + y * y, r4 = r2 * r2, r6 = r4 * r2;
  const double radial = (1.0 + Coefficient(d, 0) * r2 + Coefficient(d, 1) * r4 + Coefficient(d, 4) * r6) /
                        (1.0 + Coefficient(d, 5) * r2 + Coefficient(d, 6) * r4 + Coefficient(d, 7) * r6);
  const double p1 = Coefficient(d, 2), p2 = Coefficient(d, 3);
  Eigen::Vector2d out(x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x) +
                          Coefficient(d, 8) * r2 + Coefficient(d, 9) * r4,
                      y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y +
                          Coefficient(d, 10) * r2 + Coefficient(d, 11) * r4);
  const double tau_x = Coefficient(d, 12), tau_y = Coefficient(d, 13);
  if (tau_x != 0.0 || tau_y != 0.0) {
    const Eigen::Vector3d tilted = TiltMatrix(tau_x, tau_y) * Eigen::Vector3d(out.x(), out.y(), 1.0);
    if (tilted.z() != 0.0) out = tilted.head<2>() / tilted.z();
  }
  return out;
}

bool PinholeCamera::Project(const Eigen::Vector3d& p, Eigen::Vector2d* pixel) const {
  if (p.z() <= 0) return false;
  const Eigen::Vector2d distorted = Distort(Eigen::Vector2d(p.x() / p.z(), p.y() / p.z()));
  *pixel = Eigen::Vector2d(fx * distorted.x() + cx, fy * distorted.y() + cy);
  return true;
}

Eigen::Vector3d PinholeCamera::UnprojectPinhole(const Eigen::Vector2d& pixel) const {
  return Eigen::Vector3d((pixel.x() - cx) / fx, (pixel.y() - cy) / fy, 1.0);
}

Eigen::Vector3d PinholeCamera::UnprojectDistorted(const Eigen::Vector2d& pixel) const {
  const Eigen::Vector2d target((pixel.x() - cx) / fx, (pixel.y() - cy) / fy);
  if (!HasDistortion()) return Eigen::Vector3d(target.x(), target.y(), 1.0);
  // Newton's method with a central-difference Jacobian: unlike the fixed-point iteration of
  // cv::undistortPoints (5 steps by default) it converges to 1e-12 for every OpenCV model,
  // including the rational and tilted ones, in a few steps.
  Eigen::Vector2d x = target;
  constexpr double kStep = 1e-7;
  for (int i = 0; i < 30; ++i) {
    const Eigen::Vector2d residual = Distort(x) - target;
    if (residual.squaredNorm() < 1e-26) break;
    Eigen::Matrix2d jacobian;
    for (int k = 0; k < 2; ++k) {
      Eigen::Vector2d step = Eigen::Vector2d::Zero();
      step[k] = kStep;
      jacobian.col(k) = (Distort(x + step) - Distort(x - step)) / (2 * kStep);
    }
    x -= jacobian.partialPivLu().solve(residual);
  }
  return Eigen::Vector3d(x.x(), x.y(), 1.0);
}

cv::Mat PinholeCamera::CameraMatrix() const {
  return (cv::Mat_<double>(3, 3) << fx, 0, cx, 0, fy, cy, 0, 0, 1);
}

cv::Mat PinholeCamera::DistortionCoeffs() const {
  if (distortion.empty()) return cv::Mat::zeros(1, 4, CV_64F);
  return cv::Mat(distortion, true).reshape(1, 1);
}

PinholeCamera PinholeCamera::WithoutDistortion() const {
  PinholeCamera c = *this;
  c.distortion.clear();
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
  DistortionModelName(distortion.size(), where);
  for (double d : distortion)
    if (!std::isfinite(d)) throw InputError(where, "distortion coefficients must be finite");
}

Json CameraToJson(const PinholeCamera& c) {
  return Json{{"width", c.width}, {"height", c.height}, {"fx", c.fx},
              {"fy", c.fy},       {"cx", c.cx},         {"cy", c.cy},
              {"distortion", c.distortion}};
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
    c.distortion = r.NumberArray("distortion");
    DistortionModelName(c.distortion.size(), r.Where("distortion"));
  }
  c.Validate(r.Where());
  return c;
}

}  // namespace photomodel
