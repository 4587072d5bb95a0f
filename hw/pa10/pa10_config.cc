#include "hw/pa10/pa10_config.h"

#include <cmath>

#include "engine/error.h"
#include "engine/stereo_rig.h"

namespace photomodel {

double DegToRad(double deg) { return deg * M_PI / 180.0; }
double RadToDeg(double rad) { return rad * 180.0 / M_PI; }

Pa10Config Pa10Config::Default7C() {
  Pa10Config c;
  // S1, S2, S3, E1, E2, W1, W2: a spherical shoulder (S1-S3), elbow E1, spherical wrist (E2-W2).
  // Straight up at zero angles: 317 + 450 + 480 + 70 = 1317 mm from the base to the flange.
  c.dh = {DhLink{0, -90, 317, 0}, DhLink{0, 90, 0, 0}, DhLink{0, -90, 450, 0}, DhLink{0, 90, 0, 0},
          DhLink{0, -90, 480, 0}, DhLink{0, 90, 0, 0}, DhLink{0, 0, 70, 0}};
  // To be verified against the controller's manual: ranges and rated speeds as commonly quoted.
  // Accelerations: our choice, full speed in 0.25 s (no public source gives the PA10's).
  c.limits = {JointLimit{-177, 177, 57, 228},   JointLimit{-94, 94, 57, 228},
              JointLimit{-174, 174, 114, 456},  JointLimit{-137, 137, 114, 456},
              JointLimit{-255, 255, 360, 1440}, JointLimit{-165, 165, 360, 1440},
              JointLimit{-255, 255, 360, 1440}};
  return c;
}

void Pa10Config::Validate(const std::string& where) const {
  for (int j = 0; j < kPa10Joints; ++j) {
    const std::string at = where + ": joint " + std::to_string(j + 1);
    const DhLink& l = dh[j];
    if (!std::isfinite(l.a_mm) || !std::isfinite(l.alpha_deg) || !std::isfinite(l.d_mm) ||
        !std::isfinite(l.theta_offset_deg)) {
      throw InputError(at, "DH parameters must be finite");
    }
    const JointLimit& lim = limits[j];
    if (!(lim.min_deg < lim.max_deg)) throw InputError(at, "expected min_deg < max_deg");
    if (!(lim.max_speed_deg_s > 0)) throw InputError(at, "expected max_speed_deg_s > 0");
    if (!(lim.max_accel_deg_s2 > 0)) throw InputError(at, "expected max_accel_deg_s2 > 0");
  }
  ValidateRotation(flange_from_hand.linear(), where + ": flange_from_hand");
}

bool Pa10Config::WithinLimits(const JointVector& q) const {
  for (int j = 0; j < kPa10Joints; ++j) {
    if (!(q[j] >= MinRad(j) && q[j] <= MaxRad(j))) return false;
  }
  return true;
}

double Pa10Config::MinRad(int j) const { return DegToRad(limits[j].min_deg); }
double Pa10Config::MaxRad(int j) const { return DegToRad(limits[j].max_deg); }
double Pa10Config::MaxSpeedRadS(int j) const { return DegToRad(limits[j].max_speed_deg_s); }
double Pa10Config::MaxAccelRadS2(int j) const { return DegToRad(limits[j].max_accel_deg_s2); }

Json Pa10ConfigToJson(const Pa10Config& c) {
  Json dh = Json::array(), limits = Json::array();
  for (int j = 0; j < kPa10Joints; ++j) {
    dh.push_back({{"a_mm", c.dh[j].a_mm},
                  {"alpha_deg", c.dh[j].alpha_deg},
                  {"d_mm", c.dh[j].d_mm},
                  {"theta_offset_deg", c.dh[j].theta_offset_deg}});
    limits.push_back({{"min_deg", c.limits[j].min_deg},
                      {"max_deg", c.limits[j].max_deg},
                      {"max_speed_deg_s", c.limits[j].max_speed_deg_s},
                      {"max_accel_deg_s2", c.limits[j].max_accel_deg_s2}});
  }
  return {{"format", "photomodel.pa10"},
          {"version", 1},
          {"dh", dh},
          {"joint_limits", limits},
          {"flange_from_hand", TransformToJson(c.flange_from_hand)}};
}

Pa10Config Pa10ConfigFromJson(const Json& json, const std::string& source) {
  JsonReader r(json, source);
  r.RequireObject();
  r.RejectUnknownKeys({"format", "version", "dh", "joint_limits", "flange_from_hand"});
  if (r.String("format", "photomodel.pa10") != "photomodel.pa10") {
    r.Fail("format", "expected \"photomodel.pa10\"");
  }
  if (r.Integer("version") != 1) r.Fail("version", "expected 1");
  Pa10Config c = Pa10Config::Default7C();
  if (r.Has("dh")) {
    const JsonReader dh(r.json().at("dh"), source, "dh");
    if (dh.ArraySize() != kPa10Joints)
      r.Fail("dh", "expected 7 links (S1, S2, S3, E1, E2, W1, W2)");
    for (int j = 0; j < kPa10Joints; ++j) {
      const JsonReader l = dh.Element(j);
      l.RejectUnknownKeys({"a_mm", "alpha_deg", "d_mm", "theta_offset_deg"});
      c.dh[j] = DhLink{l.Number("a_mm"), l.Number("alpha_deg"), l.Number("d_mm"),
                       l.Number("theta_offset_deg", 0.0)};
    }
  }
  if (r.Has("joint_limits")) {
    const JsonReader lims(r.json().at("joint_limits"), source, "joint_limits");
    if (lims.ArraySize() != kPa10Joints) r.Fail("joint_limits", "expected 7 entries");
    for (int j = 0; j < kPa10Joints; ++j) {
      const JsonReader l = lims.Element(j);
      l.RejectUnknownKeys({"min_deg", "max_deg", "max_speed_deg_s", "max_accel_deg_s2"});
      // 375 deg/s: the controller's speed word (s16, 5000 counts per rad/s) holds 6.55 rad/s.
      const double speed = l.NumberIn("max_speed_deg_s", 1e-6, 375);
      c.limits[j] = JointLimit{l.NumberIn("min_deg", -360, 360), l.NumberIn("max_deg", -360, 360),
                               speed, l.NumberIn("max_accel_deg_s2", 1e-6, 1e5, 4 * speed)};
      if (!(c.limits[j].min_deg < c.limits[j].max_deg)) {
        l.Fail("max_deg", "expected max_deg > min_deg");
      }
    }
  }
  if (r.Has("flange_from_hand"))
    c.flange_from_hand = TransformFromJson(r.Child("flange_from_hand"));
  c.Validate(source);
  return c;
}

Pa10Config LoadPa10Config(const std::string& path) {
  return Pa10ConfigFromJson(ReadJsonFile(path, InputKind::kRig), path);
}

}  // namespace photomodel
