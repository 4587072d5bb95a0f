#include "engine/stereo_rig.h"

#include <cmath>

#include "engine/error.h"

namespace photomodel {

void ValidateRotation(const Eigen::Matrix3d& r, const std::string& where) {
  if (!r.allFinite()) throw InputError(where, "rotation has non-finite entries");
  const double orthogonality = (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (orthogonality > 1e-6 || std::abs(r.determinant() - 1.0) > 1e-6)
    throw InputError(where, "rotation is not orthonormal with determinant +1 (max |R^T R - I| = " +
                                std::to_string(orthogonality) + ")");
}

void StereoRig::Validate(const std::string& where) const {
  left.camera.Validate(where + ": left.camera");
  right.camera.Validate(where + ": right.camera");
  ValidateRotation(left.camera_from_hand.linear(), where + ": left.camera_from_hand");
  ValidateRotation(right.camera_from_hand.linear(), where + ": right.camera_from_hand");
}

Json TransformToJson(const RigidTransform& t) {
  Json rows = Json::array();
  for (int i = 0; i < 3; ++i)
    rows.push_back({t.linear()(i, 0), t.linear()(i, 1), t.linear()(i, 2)});
  return Json{{"rotation", rows},
              {"translation_mm",
               {t.translation().x(), t.translation().y(), t.translation().z()}}};
}

RigidTransform TransformFromJson(const JsonReader& r) {
  r.RejectUnknownKeys({"rotation", "translation_mm"});
  RigidTransform t = RigidTransform::Identity();
  if (!r.Has("rotation")) r.Fail("rotation", "missing required field");
  if (!r.json()["rotation"].is_array() || r.json()["rotation"].size() != 3)
    r.Fail("rotation", "expected 3 rows of 3 numbers");
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i) {
    const Json& row = r.json()["rotation"][i];
    if (!row.is_array() || row.size() != 3)
      r.Fail("rotation[" + std::to_string(i) + "]", "expected 3 numbers");
    for (int j = 0; j < 3; ++j) {
      if (!row[j].is_number())
        r.Fail("rotation[" + std::to_string(i) + "][" + std::to_string(j) + "]", "expected a number");
      m(i, j) = row[j].get<double>();
    }
  }
  ValidateRotation(m, r.Where("rotation"));
  t.linear() = m;
  const auto tr = r.NumberArray("translation_mm", 3);
  t.translation() = Eigen::Vector3d(tr[0], tr[1], tr[2]);
  return t;
}

Json RigToJson(const StereoRig& rig) {
  auto side = [](const RigCamera& c) {
    return Json{{"camera", CameraToJson(c.camera)},
                {"camera_from_hand", TransformToJson(c.camera_from_hand)}};
  };
  return Json{{"format", "photomodel.rig"}, {"version", 1}, {"left", side(rig.left)},
              {"right", side(rig.right)}};
}

StereoRig RigFromJson(const Json& json, const std::string& source) {
  const JsonReader r(json, source);
  r.RejectUnknownKeys({"format", "version", "left", "right", "comment"});
  if (r.String("format", "photomodel.rig") != "photomodel.rig")
    r.Fail("format", "expected \"photomodel.rig\"");
  r.IntegerIn("version", 1, 1, 1);
  StereoRig rig;
  auto side = [&](const std::string& name) {
    const JsonReader s = r.Child(name);
    s.RejectUnknownKeys({"camera", "camera_from_hand"});
    RigCamera c;
    c.camera = CameraFromJson(s.Child("camera"));
    c.camera_from_hand = TransformFromJson(s.Child("camera_from_hand"));
    return c;
  };
  rig.left = side("left");
  rig.right = side("right");
  rig.Validate(source);
  return rig;
}

StereoRig LoadRig(const std::string& path) { return RigFromJson(ReadJsonFile(path, InputKind::kRig), path); }

void SaveRig(const StereoRig& rig, const std::string& path) { WriteJsonFile(path, RigToJson(rig)); }

}  // namespace photomodel
