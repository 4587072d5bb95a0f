#include "engine/pose_json.h"

namespace photomodel {

Json PoseToJson(const Pose& p) {
  return Json{{"x_mm", p.x_mm}, {"y_mm", p.y_mm}, {"z_mm", p.z_mm},
              {"e1", p.e1},     {"e2", p.e2},     {"e3", p.e3}};
}

Pose PoseFromJson(const JsonReader& r) {
  r.RejectUnknownKeys({"x_mm", "y_mm", "z_mm", "e1", "e2", "e3"});
  Pose p;
  p.x_mm = r.Number("x_mm");
  p.y_mm = r.Number("y_mm");
  p.z_mm = r.Number("z_mm");
  p.e1 = r.NumberIn("e1", -1, 1, 0);
  p.e2 = r.NumberIn("e2", -1, 1, 0);
  p.e3 = r.NumberIn("e3", -1, 1, 0);
  ValidatePose(p, r.Where());
  return p;
}

}  // namespace photomodel
