#include "reports/bop_models.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include "engine/error.h"
#include "reports/table.h"

namespace photomodel {
namespace {

// A turn as an angle in (0, 360); the identity (any multiple of 360) as NaN.
double NormalizedTurn(double angle_deg) {
  double a = std::fmod(angle_deg, 360.0);
  if (a < 0) a += 360.0;
  return a == 0.0 ? std::numeric_limits<double>::quiet_NaN() : a;
}

std::string ListText(const std::vector<double>& values) {
  std::string out = "[";
  for (size_t i = 0; i < values.size(); ++i) out += (i ? ", " : "") + ExactNumber(values[i]);
  return out + "]";
}

}  // namespace

std::string BopPlyText(const ObjectModel& object) {
  std::ostringstream out;
  out << "ply\nformat ascii 1.0\ncomment photomodel: S_in points of the photo-model, mm\n"
      << "element vertex " << object.points_in_model.size() << "\n"
      << "property float x\nproperty float y\nproperty float z\nend_header\n";
  for (const auto& p : object.points_in_model)
    out << ExactNumber(p.x()) << " " << ExactNumber(p.y()) << " " << ExactNumber(p.z()) << "\n";
  return out.str();
}

ClothSymmetry DeclaredSymmetries(const std::vector<TrialRecord>& trials, const std::string& cloth) {
  std::optional<std::vector<double>> declared;
  const TrialRecord* first = nullptr;
  for (const auto& t : trials) {
    if (t.cloth != cloth) continue;
    std::vector<double> turns;
    for (double a : t.symmetries_deg)
      if (const double n = NormalizedTurn(a); !std::isnan(n)) turns.push_back(n);
    std::sort(turns.begin(), turns.end());
    turns.erase(std::unique(turns.begin(), turns.end()), turns.end());
    if (!declared) {
      declared = turns;
      first = &t;
    } else if (turns != *declared) {
      throw InputError("trials.jsonl:" + std::to_string(t.line),
                       "cloth " + cloth + " declares symmetries_deg " + ListText(turns) +
                           " but trial " + first->trial_id + " declares " + ListText(*declared) +
                           "; BOP's models_info.json holds one set of symmetries per object");
    } else if (!turns.empty() && (t.symmetry_centre_mm - first->symmetry_centre_mm).norm() > 1e-6) {
      throw InputError("trials.jsonl:" + std::to_string(t.line),
                       "cloth " + cloth + "'s symmetry_centre_mm differs from trial " + first->trial_id +
                           "'s (a model made from other images); BOP's models_info.json holds one "
                           "set of symmetries per object");
    }
  }
  if (!declared || declared->empty()) return {};
  return {*declared, first->symmetry_centre_mm};
}

std::vector<double> BopSymmetryMatrix(double angle_deg, const Eigen::Vector2d& centre_mm) {
  const Eigen::Matrix3d r =
      Eigen::AngleAxisd(angle_deg * M_PI / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d c(centre_mm.x(), centre_mm.y(), 0.0);
  const Eigen::Vector3d t = c - r * c;  // mm: the turn is about the centre, not the model origin
  std::vector<double> m;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m.push_back(r(i, j));
    m.push_back(t(i));
  }
  for (double v : {0.0, 0.0, 0.0, 1.0}) m.push_back(v);
  return m;
}

OrderedJson BopModelInfo(const ObjectModel& object, const ClothSymmetry& symmetry) {
  Eigen::Vector3d lo = object.points_in_model.front(), hi = lo;
  for (const auto& p : object.points_in_model) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Eigen::Vector3d size = hi - lo;
  OrderedJson info = {{"diameter", object.diameter_mm}, {"min_x", lo.x()},   {"min_y", lo.y()},
               {"min_z", lo.z()},                {"size_x", size.x()}, {"size_y", size.y()},
               {"size_z", size.z()}};
  if (!symmetry.turns_deg.empty()) {
    OrderedJson list = OrderedJson::array();
    for (double a : symmetry.turns_deg) list.push_back(BopSymmetryMatrix(a, symmetry.centre_mm));
    info["symmetries_discrete"] = list;
  }
  return info;
}

}  // namespace photomodel
