// Re-placement of a cloth between the model photo and the robot's view: a smooth, non-rigid,
// in-plane deformation field (a sum of a few long-wave modes with random directions, phases and
// amplitudes), with its affine part removed (no net stretch, shear or turn: those would be a change
// of scale or pose, not of drape) and scaled so that the rms distance of the cloth's
// points from their best rigid alignment is exactly the setting. The true pose of a deformed cloth
// is that best rigid alignment: the rotation about the normal and translation minimizing
// sum |R p + t - f(p)|^2 over the cloth's points p (docs/formats.md "Ground truth of a deformed
// cloth"). Deterministic in its seed.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace photomodel {

struct DeformationSpec {
  double rms_mm = 0.0;          // non-rigid residual, rms over the cloth's points (0: rigid)
  double wavelength_mm = 400.0;  // typical wavelength of the modes (0.7-1.4 x this)
};

// A rigid motion of the plane: p -> R(angle) p + t.
struct PlanarRigid {
  double angle_rad = 0.0;
  Eigen::Vector2d t = Eigen::Vector2d::Zero();
  Eigen::Vector2d Apply(const Eigen::Vector2d& p) const;
};

// The least-squares rigid motion (no scale) taking a[i] to b[i] (2-D Kabsch). a, b same size > 0.
PlanarRigid FitPlanarRigid(const std::vector<Eigen::Vector2d>& a,
                           const std::vector<Eigen::Vector2d>& b);
// rms over i of |motion(a[i]) - b[i]|.
double RigidResidualRms(const PlanarRigid& motion, const std::vector<Eigen::Vector2d>& a,
                        const std::vector<Eigen::Vector2d>& b);

class ClothDeformation {
 public:
  // `cloth_points`: material points of the cloth (mm, cloth frame), e.g. its texels on a grid.
  ClothDeformation(const std::vector<Eigen::Vector2d>& cloth_points, const DeformationSpec& spec,
                   uint64_t seed);

  // Where the material point p lies after re-placement (cloth frame of the placement).
  Eigen::Vector2d Deform(const Eigen::Vector2d& p) const { return p + Displacement(p); }
  // The material point that lies at q (the inverse of Deform), interpolated on a 4 mm grid.
  Eigen::Vector2d Undeform(const Eigen::Vector2d& q) const;
  // The best rigid alignment of the model onto the deformed cloth: the ground truth's correction.
  const PlanarRigid& BestRigid() const { return best_rigid_; }
  // The rms of |BestRigid(p) - Deform(p)| over the cloth points (== spec.rms_mm up to 0.1 %).
  double ResidualRms() const { return residual_rms_; }
  bool IsRigid() const { return scale_ == 0.0; }

 private:
  struct Mode {
    Eigen::Vector2d k, amplitude;
    double phase;
  };
  Eigen::Vector2d Displacement(const Eigen::Vector2d& p) const;
  Eigen::Matrix2d Gradient(const Eigen::Vector2d& p) const;  // d(displacement)/dp
  Eigen::Vector2d SolveUndeform(const Eigen::Vector2d& q) const;

  std::vector<Mode> modes_;
  Eigen::Vector2d shift_ = Eigen::Vector2d::Zero();  // the removed affine part
  Eigen::Matrix2d linear_ = Eigen::Matrix2d::Zero();
  double scale_ = 0.0;
  PlanarRigid best_rigid_;
  double residual_rms_ = 0.0;
  // Inverse map on a grid: material point per node.
  Eigen::Vector2d grid_origin_ = Eigen::Vector2d::Zero();
  int grid_cols_ = 0, grid_rows_ = 0;
  std::vector<Eigen::Vector2f> grid_;
};

}  // namespace photomodel
