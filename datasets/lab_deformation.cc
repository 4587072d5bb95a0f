#include "datasets/lab_deformation.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "engine/error.h"
#include "engine/rng.h"

namespace photomodel {
namespace {

constexpr int kModes = 6;
constexpr double kGridMm = 4.0;

}  // namespace

Eigen::Vector2d PlanarRigid::Apply(const Eigen::Vector2d& p) const {
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  return Eigen::Vector2d(c * p.x() - s * p.y(), s * p.x() + c * p.y()) + t;
}

PlanarRigid FitPlanarRigid(const std::vector<Eigen::Vector2d>& a,
                           const std::vector<Eigen::Vector2d>& b) {
  if (a.empty() || a.size() != b.size())
    throw InputError("FitPlanarRigid", "expected two equally long, non-empty point lists");
  Eigen::Vector2d ca = Eigen::Vector2d::Zero(), cb = Eigen::Vector2d::Zero();
  for (size_t i = 0; i < a.size(); ++i) {
    ca += a[i];
    cb += b[i];
  }
  ca /= static_cast<double>(a.size());
  cb /= static_cast<double>(b.size());
  // Maximize sum (b - cb) . R (a - ca): tan(angle) = sum(a x b) / sum(a . b).
  double cross = 0, dot = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    const Eigen::Vector2d u = a[i] - ca, v = b[i] - cb;
    cross += u.x() * v.y() - u.y() * v.x();
    dot += u.dot(v);
  }
  PlanarRigid m;
  m.angle_rad = std::atan2(cross, dot);
  m.t = cb - PlanarRigid{m.angle_rad, Eigen::Vector2d::Zero()}.Apply(ca);
  return m;
}

double RigidResidualRms(const PlanarRigid& motion, const std::vector<Eigen::Vector2d>& a,
                        const std::vector<Eigen::Vector2d>& b) {
  double sum = 0;
  for (size_t i = 0; i < a.size(); ++i) sum += (motion.Apply(a[i]) - b[i]).squaredNorm();
  return a.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(a.size()));
}

ClothDeformation::ClothDeformation(const std::vector<Eigen::Vector2d>& points,
                                   const DeformationSpec& spec, uint64_t seed) {
  if (!(spec.rms_mm >= 0) || !(spec.wavelength_mm > 0))
    throw InputError("deformation", "expected rms_mm >= 0 and wavelength_mm > 0");
  if (spec.rms_mm == 0 || points.size() < 3) return;
  Rng rng(seed);
  for (int k = 0; k < kModes; ++k) {
    const double direction = rng.Uniform(0, 2 * M_PI), push = rng.Uniform(0, 2 * M_PI);
    const double f = 2 * M_PI / (spec.wavelength_mm * rng.Uniform(0.7, 1.4));
    const double a = rng.Uniform(0.5, 1.0);
    modes_.push_back(Mode{Eigen::Vector2d(f * std::cos(direction), f * std::sin(direction)),
                          Eigen::Vector2d(a * std::cos(push), a * std::sin(push)),
                          rng.Uniform(0, 2 * M_PI)});
  }
  // Remove the affine part (shift, spin, uniform and one-axis stretch, shear) of the raw field by
  // least squares: a cloth does not stretch as a whole (its fabric is nearly inextensible), and a
  // uniform stretch would be a change of scale that the search could take for a depth or a tilt.
  scale_ = 1.0;
  Eigen::Matrix<double, 6, 6> ata = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> atb = Eigen::Matrix<double, 6, 1>::Zero();
  for (const auto& p : points) {
    const Eigen::Vector2d u = Displacement(p);
    Eigen::Matrix<double, 2, 6> a;
    a << 1, 0, p.x(), p.y(), 0, 0, 0, 1, 0, 0, p.x(), p.y();
    ata += a.transpose() * a;
    atb += a.transpose() * u;
  }
  const Eigen::Matrix<double, 6, 1> affine = ata.fullPivLu().solve(atb);
  shift_ = affine.head<2>();
  linear_ << affine[2], affine[3], affine[4], affine[5];
  // Scale to the wanted residual: nearly linear in the scale, so a few fixed-point steps suffice.
  std::vector<Eigen::Vector2d> deformed(points.size());
  for (int iteration = 0; iteration < 6; ++iteration) {
    for (size_t i = 0; i < points.size(); ++i) deformed[i] = Deform(points[i]);
    best_rigid_ = FitPlanarRigid(points, deformed);
    residual_rms_ = RigidResidualRms(best_rigid_, points, deformed);
    if (!(residual_rms_ > 0)) break;
    scale_ *= spec.rms_mm / residual_rms_;
  }
  for (size_t i = 0; i < points.size(); ++i) deformed[i] = Deform(points[i]);
  best_rigid_ = FitPlanarRigid(points, deformed);
  residual_rms_ = RigidResidualRms(best_rigid_, points, deformed);

  // The inverse map on a grid over the cloth's box, widened by the largest displacement.
  Eigen::Vector2d lo = points[0], hi = points[0];
  double reach = 0;
  for (const auto& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
    reach = std::max(reach, Displacement(p).norm());
  }
  const double margin = 1.5 * reach + 20.0;
  grid_origin_ = lo - Eigen::Vector2d::Constant(margin);
  grid_cols_ = static_cast<int>(std::ceil((hi.x() - lo.x() + 2 * margin) / kGridMm)) + 1;
  grid_rows_ = static_cast<int>(std::ceil((hi.y() - lo.y() + 2 * margin) / kGridMm)) + 1;
  grid_.resize(static_cast<size_t>(grid_cols_) * grid_rows_);
  for (int r = 0; r < grid_rows_; ++r)
    for (int c = 0; c < grid_cols_; ++c)
      grid_[static_cast<size_t>(r) * grid_cols_ + c] =
          SolveUndeform(grid_origin_ + kGridMm * Eigen::Vector2d(c, r)).cast<float>();
}

Eigen::Vector2d ClothDeformation::Displacement(const Eigen::Vector2d& p) const {
  if (scale_ == 0.0) return Eigen::Vector2d::Zero();
  Eigen::Vector2d u = -shift_ - linear_ * p;
  for (const Mode& m : modes_) u += m.amplitude * std::cos(m.k.dot(p) + m.phase);
  return scale_ * u;
}

Eigen::Matrix2d ClothDeformation::Gradient(const Eigen::Vector2d& p) const {
  Eigen::Matrix2d g = -linear_;
  for (const Mode& m : modes_) g -= m.amplitude * m.k.transpose() * std::sin(m.k.dot(p) + m.phase);
  return scale_ * g;
}

Eigen::Vector2d ClothDeformation::SolveUndeform(const Eigen::Vector2d& q) const {
  // Newton on p + u(p) = q from the first fixed-point guess; a plain fixed-point step where the
  // field folds (Jacobian near singular).
  Eigen::Vector2d p = q - Displacement(q);
  for (int i = 0; i < 12; ++i) {
    const Eigen::Vector2d residual = Deform(p) - q;
    if (residual.norm() < 1e-4) break;
    const Eigen::Matrix2d j = Eigen::Matrix2d::Identity() + Gradient(p);
    if (j.determinant() > 0.05)
      p -= j.inverse() * residual;
    else
      p = q - Displacement(p);
  }
  return p;
}

Eigen::Vector2d ClothDeformation::Undeform(const Eigen::Vector2d& q) const {
  if (scale_ == 0.0) return q;
  const Eigen::Vector2d g = (q - grid_origin_) / kGridMm;
  const int c0 = static_cast<int>(std::floor(g.x())), r0 = static_cast<int>(std::floor(g.y()));
  if (c0 < 0 || r0 < 0 || c0 + 1 >= grid_cols_ || r0 + 1 >= grid_rows_)
    return q - Displacement(q);  // far from the cloth: precision does not matter there
  const double fx = g.x() - c0, fy = g.y() - r0;
  auto at = [&](int r, int c) {
    return grid_[static_cast<size_t>(r) * grid_cols_ + c].cast<double>();
  };
  return (1 - fy) * ((1 - fx) * at(r0, c0) + fx * at(r0, c0 + 1)) +
         fy * ((1 - fx) * at(r0 + 1, c0) + fx * at(r0 + 1, c0 + 1));
}

}  // namespace photomodel
