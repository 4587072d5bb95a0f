// Exposure, gain and white balance of one live camera: what was asked for, whether the backend
// accepted it, and what it reports back (cv::VideoCapture::get) — backends silently ignore
// properties they do not have, so only the read-back value is evidence.
#pragma once

#include <opencv2/videoio.hpp>
#include <optional>
#include <string>
#include <vector>

#include "engine/json_reader.h"

namespace photomodel {

struct CameraSettings {
  std::optional<bool> auto_exposure;  // CAP_PROP_AUTO_EXPOSURE
  std::optional<double> exposure;     // CAP_PROP_EXPOSURE, in the backend's unit (V4L2: 100 us)
  std::optional<double> gain;         // CAP_PROP_GAIN, backend units
  std::optional<bool> auto_white_balance;  // CAP_PROP_AUTO_WB
  std::optional<double> white_balance_k;   // CAP_PROP_WB_TEMPERATURE, kelvin
  std::optional<int> width, height;        // CAP_PROP_FRAME_WIDTH / HEIGHT

  bool Empty() const;
};

// {"auto_exposure": false, "exposure": 100, "gain": 0, "auto_white_balance": false,
//  "white_balance_k": 4500, "width": 640, "height": 480}; all keys optional.
CameraSettings CameraSettingsFromJson(const JsonReader& reader);
Json CameraSettingsToJson(const CameraSettings& settings);

struct AppliedProperty {
  std::string name;  // "exposure"
  double requested = 0;
  bool accepted = false;  // VideoCapture::set returned true
  double read_back = 0;   // VideoCapture::get afterwards (0 when the backend has no such property)
};

struct AppliedSettings {
  std::vector<AppliedProperty> properties;
  std::string backend;  // VideoCapture::getBackendName()
  // The properties every capture records even when nothing was requested.
  double exposure = 0, gain = 0, white_balance_k = 0, auto_exposure = 0, auto_white_balance = 0;
  double width = 0, height = 0, fps = 0;
};

// Sets what `settings` asks for, then reads back every property.
AppliedSettings ApplyCameraSettings(const CameraSettings& settings, cv::VideoCapture* capture);
Json AppliedSettingsToJson(const AppliedSettings& applied);

}  // namespace photomodel
