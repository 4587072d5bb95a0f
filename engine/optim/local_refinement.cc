#include "engine/optim/local_refinement.h"

#include <nlopt.hpp>

#include <cmath>

#include "engine/error.h"

namespace photomodel {
namespace {

constexpr double kRadiansPerDegree = M_PI / 180.0;

// The pose at local coordinates u = (dx, dy, dz in mm in the hand frame, rotation vector in
// degrees about the model's axes) from `start`.
Pose LocalPose(const RigidTransform& start, const double* u) {
  RigidTransform t = start;
  t.translation() += Eigen::Vector3d(u[0], u[1], u[2]);
  const Eigen::Vector3d w(u[3] * kRadiansPerDegree, u[4] * kRadiansPerDegree, u[5] * kRadiansPerDegree);
  const double angle = w.norm();
  if (angle > 0) t.linear() = start.linear() * Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
  return CanonicalPose(TransformToPose(t));
}

nlopt::algorithm ToNlopt(RefineMethod m) {
  switch (m) {
    case RefineMethod::kBobyqa: return nlopt::LN_BOBYQA;
    case RefineMethod::kNelderMead: return nlopt::LN_NELDERMEAD;
    case RefineMethod::kSubplex: return nlopt::LN_SBPLX;
  }
  return nlopt::LN_BOBYQA;
}

struct Context {
  const Objective* objective;
  RigidTransform start;
  int64_t evaluations = 0;
};

double NloptObjective(unsigned n, const double* u, double* gradient, void* data) {
  (void)n;
  (void)gradient;  // derivative-free methods only
  auto* context = static_cast<Context*>(data);
  context->evaluations++;
  return (*context->objective)(LocalPose(context->start, u));
}

}  // namespace

std::string ToString(RefineMethod m) {
  switch (m) {
    case RefineMethod::kBobyqa: return "bobyqa";
    case RefineMethod::kNelderMead: return "nelder_mead";
    case RefineMethod::kSubplex: return "subplex";
  }
  return "?";
}

RefineMethod RefineMethodFromString(const std::string& name, const std::string& where) {
  if (name == "bobyqa") return RefineMethod::kBobyqa;
  if (name == "nelder_mead") return RefineMethod::kNelderMead;
  if (name == "subplex") return RefineMethod::kSubplex;
  throw InputError(where, "unknown refinement method \"" + name + "\", expected bobyqa, nelder_mead or subplex");
}

void RefineOptions::Validate(const std::string& where) const {
  const std::pair<const char*, double> positive[] = {{"step_mm", step_mm},           {"step_deg", step_deg},
                                                     {"range_mm", range_mm},         {"range_deg", range_deg},
                                                     {"tolerance_mm", tolerance_mm}, {"tolerance_deg", tolerance_deg}};
  for (const auto& [name, v] : positive)
    if (!(v > 0) || !std::isfinite(v)) throw InputError(where + "." + name, "expected a finite value > 0");
  if (!(step_mm < range_mm)) throw InputError(where + ".step_mm", "expected step_mm < range_mm");
  if (!(step_deg < range_deg)) throw InputError(where + ".step_deg", "expected step_deg < range_deg");
  if (range_deg > 90) throw InputError(where + ".range_deg", "expected range_deg <= 90");
  if (max_evaluations < 0) throw InputError(where + ".max_evaluations", "expected value >= 0");
}

Json RefineOptionsToJson(const RefineOptions& o) {
  return Json{{"method", ToString(o.method)},         {"step_mm", o.step_mm},
              {"step_deg", o.step_deg},               {"range_mm", o.range_mm},
              {"range_deg", o.range_deg},             {"tolerance_mm", o.tolerance_mm},
              {"tolerance_deg", o.tolerance_deg},     {"max_evaluations", o.max_evaluations}};
}

RefineOptions RefineOptionsFromJson(const JsonReader& r) {
  r.RejectUnknownKeys({"method", "step_mm", "step_deg", "range_mm", "range_deg", "tolerance_mm", "tolerance_deg",
                       "max_evaluations"});
  RefineOptions o;
  if (r.Has("method")) o.method = RefineMethodFromString(r.String("method"), r.Where("method"));
  o.step_mm = r.NumberIn("step_mm", 1e-9, NAN, o.step_mm);
  o.step_deg = r.NumberIn("step_deg", 1e-9, 90, o.step_deg);
  o.range_mm = r.NumberIn("range_mm", 1e-9, NAN, o.range_mm);
  o.range_deg = r.NumberIn("range_deg", 1e-9, 90, o.range_deg);
  o.tolerance_mm = r.NumberIn("tolerance_mm", 1e-12, NAN, o.tolerance_mm);
  o.tolerance_deg = r.NumberIn("tolerance_deg", 1e-12, 90, o.tolerance_deg);
  o.max_evaluations = r.IntegerIn("max_evaluations", 0, 100000000, o.max_evaluations);
  o.Validate(r.Where());
  return o;
}

RefineResult RefinePose(const Objective& objective, const Pose& start, const RefineOptions& o) {
  Context context{&objective, PoseToTransform(start)};
  RefineResult result;
  result.pose = CanonicalPose(start);
  result.fitness = objective(result.pose);
  result.evaluations = 1;
  if (o.max_evaluations <= 1) return result;

  nlopt::opt opt(ToNlopt(o.method), 6);
  opt.set_max_objective(NloptObjective, &context);
  const std::vector<double> lower{-o.range_mm, -o.range_mm, -o.range_mm, -o.range_deg, -o.range_deg, -o.range_deg};
  opt.set_lower_bounds(lower);
  opt.set_upper_bounds(std::vector<double>{o.range_mm, o.range_mm, o.range_mm, o.range_deg, o.range_deg, o.range_deg});
  opt.set_initial_step(std::vector<double>{o.step_mm, o.step_mm, o.step_mm, o.step_deg, o.step_deg, o.step_deg});
  opt.set_xtol_abs(std::vector<double>{o.tolerance_mm, o.tolerance_mm, o.tolerance_mm, o.tolerance_deg,
                                       o.tolerance_deg, o.tolerance_deg});
  opt.set_maxeval(o.max_evaluations - 1);
  std::vector<double> u(6, 0.0);
  double best = result.fitness;
  try {
    opt.optimize(u, best);
  } catch (const nlopt::roundoff_limited&) {
    // The best point so far is in u: a flat stretch stopped the method, not an error.
  } catch (const nlopt::forced_stop&) {
  }
  result.evaluations += context.evaluations;
  if (best > result.fitness) {
    result.pose = LocalPose(context.start, u.data());
    result.fitness = best;
  }
  return result;
}

}  // namespace photomodel
