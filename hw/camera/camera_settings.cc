#include "hw/camera/camera_settings.h"

#include <cmath>

namespace photomodel {
namespace {

// V4L2's auto-exposure menu through OpenCV: 1 = manual, 3 = aperture priority (auto).
constexpr double kV4l2AutoExposureOn = 3;
constexpr double kV4l2AutoExposureOff = 1;

double Get(cv::VideoCapture* capture, int property) {
  try {
    return capture->get(property);
  } catch (const cv::Exception&) {
    return 0;
  }
}

void Set(cv::VideoCapture* capture, const char* name, int property, double value,
         AppliedSettings* applied) {
  AppliedProperty p;
  p.name = name;
  p.requested = value;
  try {
    p.accepted = capture->set(property, value);
  } catch (const cv::Exception&) {
    p.accepted = false;
  }
  p.read_back = Get(capture, property);
  applied->properties.push_back(p);
}

}  // namespace

bool CameraSettings::Empty() const {
  return !auto_exposure && !exposure && !gain && !auto_white_balance && !white_balance_k &&
         !width && !height;
}

CameraSettings CameraSettingsFromJson(const JsonReader& reader) {
  reader.RequireObject();
  reader.RejectUnknownKeys({"auto_exposure", "exposure", "gain", "auto_white_balance",
                            "white_balance_k", "width", "height"});
  CameraSettings s;
  if (reader.Has("auto_exposure")) s.auto_exposure = reader.Bool("auto_exposure");
  if (reader.Has("exposure")) s.exposure = reader.NumberIn("exposure", 0, NAN);
  if (reader.Has("gain")) s.gain = reader.NumberIn("gain", 0, NAN);
  if (reader.Has("auto_white_balance")) s.auto_white_balance = reader.Bool("auto_white_balance");
  if (reader.Has("white_balance_k"))
    s.white_balance_k = reader.NumberIn("white_balance_k", 1000, 20000);
  if (reader.Has("width")) s.width = reader.IntegerIn("width", 1, 100000);
  if (reader.Has("height")) s.height = reader.IntegerIn("height", 1, 100000);
  return s;
}

Json CameraSettingsToJson(const CameraSettings& s) {
  Json json = Json::object();
  if (s.auto_exposure) json["auto_exposure"] = *s.auto_exposure;
  if (s.exposure) json["exposure"] = *s.exposure;
  if (s.gain) json["gain"] = *s.gain;
  if (s.auto_white_balance) json["auto_white_balance"] = *s.auto_white_balance;
  if (s.white_balance_k) json["white_balance_k"] = *s.white_balance_k;
  if (s.width) json["width"] = *s.width;
  if (s.height) json["height"] = *s.height;
  return json;
}

AppliedSettings ApplyCameraSettings(const CameraSettings& s, cv::VideoCapture* capture) {
  AppliedSettings applied;
  try {
    applied.backend = capture->getBackendName();
  } catch (const cv::Exception&) {
    applied.backend = "unknown";
  }
  if (s.width) Set(capture, "width", cv::CAP_PROP_FRAME_WIDTH, *s.width, &applied);
  if (s.height) Set(capture, "height", cv::CAP_PROP_FRAME_HEIGHT, *s.height, &applied);
  // Auto modes first: a manual exposure or white balance is ignored while the auto mode is on.
  if (s.auto_exposure) {
    Set(capture, "auto_exposure", cv::CAP_PROP_AUTO_EXPOSURE,
        *s.auto_exposure ? kV4l2AutoExposureOn : kV4l2AutoExposureOff, &applied);
  }
  if (s.exposure) Set(capture, "exposure", cv::CAP_PROP_EXPOSURE, *s.exposure, &applied);
  if (s.gain) Set(capture, "gain", cv::CAP_PROP_GAIN, *s.gain, &applied);
  if (s.auto_white_balance) {
    Set(capture, "auto_white_balance", cv::CAP_PROP_AUTO_WB, *s.auto_white_balance ? 1 : 0,
        &applied);
  }
  if (s.white_balance_k) {
    Set(capture, "white_balance_k", cv::CAP_PROP_WB_TEMPERATURE, *s.white_balance_k, &applied);
  }
  applied.exposure = Get(capture, cv::CAP_PROP_EXPOSURE);
  applied.gain = Get(capture, cv::CAP_PROP_GAIN);
  applied.white_balance_k = Get(capture, cv::CAP_PROP_WB_TEMPERATURE);
  applied.auto_exposure = Get(capture, cv::CAP_PROP_AUTO_EXPOSURE);
  applied.auto_white_balance = Get(capture, cv::CAP_PROP_AUTO_WB);
  applied.width = Get(capture, cv::CAP_PROP_FRAME_WIDTH);
  applied.height = Get(capture, cv::CAP_PROP_FRAME_HEIGHT);
  applied.fps = Get(capture, cv::CAP_PROP_FPS);
  return applied;
}

Json AppliedSettingsToJson(const AppliedSettings& a) {
  Json requested = Json::array();
  for (const auto& p : a.properties) {
    requested.push_back({{"name", p.name},
                         {"requested", p.requested},
                         {"accepted", p.accepted},
                         {"read_back", p.read_back}});
  }
  return {{"backend", a.backend},
          {"requested", requested},
          {"read_back",
           {{"exposure", a.exposure},
            {"gain", a.gain},
            {"white_balance_k", a.white_balance_k},
            {"auto_exposure", a.auto_exposure},
            {"auto_white_balance", a.auto_white_balance},
            {"width", a.width},
            {"height", a.height},
            {"fps", a.fps}}}};
}

}  // namespace photomodel
