// The simulated camera: spectral sensitivities, optics, exposure (fixed or auto), analog gain,
// shot noise, read noise, full-well clipping, white balance (fixed, calibrated under a reference
// light, or auto gray-world), a colour-correction matrix, a transfer curve ("gamma") and 8-bit
// output. Defaults model a 1/4-inch CCD block camera at 640x480 like the paper's Sony FCB-IX11A
// (F1.6-2.8 lens, ~5.6 um pixels, NTSC field time 1/60 s as the longest exposure, up to 18 dB
// gain). The JSON format ("camera" in a simulation spec) is documented in datasets/README.md.
#pragma once

#include <Eigen/Core>
#include <map>
#include <opencv2/core.hpp>
#include <string>
#include <utility>
#include <vector>

#include "datasets/bayer_mosaic.h"
#include "datasets/camera_sensitivity.h"
#include "engine/json_reader.h"
#include "engine/rng.h"

namespace photomodel {

// kAuto: shutter first, then gain; kFullAuto (FCB-IX11A "Full Auto"): shutter fixed at
// max_exposure_ms (1/60 s), auto iris (f_number .. max_f_number), then gain.
enum class ExposureMode { kAuto, kFixed, kFullAuto };
// kAuto (FCB-IX11A "AUTO"): grey world over the whole picture, limited to Planckian whites of
// min_cct_k..max_cct_k; kOnePush: a white card under the lab light of `one_push_*`, set by the
// simulator (CameraModel::SetOnePushWhite), or one card per lamp when one_push_light is
// kOnePushEachLamp; kTemperature: a Planckian white at temperature_k
// (the FCB's "Indoor" 3200 K and "Outdoor" 5800 K presets).
enum class WhiteBalanceMode { kCalibrated, kFixed, kAuto, kOnePush, kTemperature };
enum class TransferCurve { kBt709, kSrgb, kLinear };

// one_push_light naming no single light: the camera is one-pushed again under each lamp (at
// one_push_lux, with the mean ambient light), as an operator does after changing the lamp.
inline constexpr const char* kOnePushEachLamp = "each_lamp";

struct SimCameraSettings {
  std::string sensitivity = "nikon_d5100";  // built-in name or CSV (columns R, G, B)
  double f_number = 2.0;                    // lens aperture
  double pixel_pitch_um = 5.6;              // 3.6 mm x 2.7 mm (1/4 inch) over 640 x 480
  double quantum_efficiency = 0.45;         // at the peak of the sensitivity curves
  double optics_transmission = 0.9;
  ExposureMode exposure_mode = ExposureMode::kAuto;
  double exposure_ms = 16.7;      // kFixed: the exposure time
  double gain_db = 0.0;           // kFixed: the analog gain
  double min_exposure_ms = 0.1;   // kAuto: shutter range...
  double max_exposure_ms = 16.7;  // ...(NTSC field: 1/60 s)
  double max_gain_db = 18.0;      // kAuto: gain added when the longest exposure is not enough
  double target_level = 0.18;     // kAuto: mean white-balanced linear level (0-1 of full scale)
  double max_f_number = 26.0;     // kFullAuto: the iris closes down to this (FCB-IX11A: F1.8-F26)
  // > 0: the sensor's responsivity is set so that a 89.9 % white under a 3200 K light of this
  // illuminance gives 50 % video (bt709) at f_number, 1/60 s and max_gain_db (a camera
  // datasheet's "minimum illumination"; FCB-IX11A 1.5 lx). 0: quantum_efficiency as given.
  double min_illumination_lux = 0.0;
  double full_well_e = 20000.0;   // electrons at clipping (= full scale at 0 dB)
  double read_noise_e = 12.0;     // electrons rms
  bool noise = true;              // false: expected values only (for tests and references)
  WhiteBalanceMode white_balance = WhiteBalanceMode::kCalibrated;
  std::string white_balance_reference = "FL11";        // kCalibrated: SPD of the one-push WB light
  Eigen::Vector3d white_balance_gains{1.0, 1.0, 1.0};  // kFixed
  double min_cct_k = 3000.0, max_cct_k = 7500.0;       // kAuto: the whites it may choose
  double temperature_k = 3200.0;                       // kTemperature
  std::string one_push_light = "fluorescent";          // kOnePush: the lab light (lamp + ambient),
                                                       //   or kOnePushEachLamp
  double one_push_lux = 700.0;                         //   and its lux-meter reading
  bool color_matrix = true;  // apply the 3x3 matrix fitted to sRGB on ColorChecker/CES under D65
  TransferCurve transfer = TransferCurve::kBt709;
  double blur_px = 0.5;  // Gaussian optical blur sigma in pixels (0: none)
  // Horizontal Gaussian sigma (pixels) of the chroma (Cb, Cr) of the video signal: the narrow
  // chroma bandwidth of NTSC video (Y/C: about 1.3 MHz against 4.2 MHz for luma; at 640 pixels
  // per 52.6 us active line that is a -3 dB point at 0.107 cycles/pixel, sigma 1.24). 0: none.
  double chroma_blur_px = 0.0;
  // An RGGB Bayer filter on the sensor and how it is demosaiced (datasets/bayer_mosaic.h); kNone:
  // every pixel sees all three colours. The FCB-IX11A's filter is not documented in its manual.
  BayerDemosaic bayer = BayerDemosaic::kNone;
  void Validate(const std::string& where) const;
};
Json SimCameraSettingsToJson(const SimCameraSettings& settings);
// Unknown keys are rejected with the nearest valid name; every error names its field.
SimCameraSettings SimCameraSettingsFromJson(const JsonReader& reader);

// What the camera did for one image (recorded in capture metadata).
struct ExposureInfo {
  double exposure_ms = 0;
  double gain_db = 0;
  Eigen::Vector3d white_balance_gains{1, 1, 1};
  bool clipped_exposure = false;  // kAuto: the target could not be reached
  double f_number = 0;            // the iris (0: the settings' f_number)
  double white_cct_k = 0;         // white balance kAuto: the colour temperature chosen
};
Json ExposureInfoToJson(const ExposureInfo& info);

class CameraModel {
 public:
  // Loads sensitivities (CSV paths relative to `base_dir`), fits the colour matrix, calibrates WB.
  CameraModel(const SimCameraSettings& settings, const std::string& base_dir = "");
  const SimCameraSettings& settings() const { return settings_; }

  // Per-wavelength weights turning a spectral irradiance on the scene (W/m^2/nm) times a Lambertian
  // reflectance into electrons per millisecond in one pixel: e = sum(E * R * W_c) * step.
  const std::array<Spectrum, 3>& ElectronWeights() const { return electron_weights_; }
  Eigen::Vector3d ElectronsPerMs(const Spectrum& irradiance, const Spectrum& reflectance) const;

  // Chooses exposure, gain and white balance for an image of expected electrons per ms
  // (CV_32FC3, camera RGB). `spectrum_hint` is unused by kCalibrated/kFixed.
  ExposureInfo Meter(const cv::Mat& electrons_per_ms) const;
  // The same for a picture lit by the lamp `light_source`: a camera one-pushed under each lamp
  // (OnePushEachLamp()) uses that lamp's white; other cameras ignore the name.
  ExposureInfo Meter(const cv::Mat& electrons_per_ms, const std::string& light_source) const;
  // Exposes: Poisson shot noise (normal approximation), read noise, full-well clipping, gain.
  // Returns the linear raw signal (CV_32FC3, 1 = full scale). `light_factor` scales the light
  // (flicker averaged over the exposure).
  cv::Mat Expose(const cv::Mat& electrons_per_ms, const ExposureInfo& info, double light_factor,
                 Rng& rng) const;
  // White balance, colour matrix, clipping, transfer curve, 8-bit: RGB CV_8UC3.
  cv::Mat Develop(const cv::Mat& raw_linear, const ExposureInfo& info) const;
  // Meter + Expose + Develop.
  cv::Mat Capture(const cv::Mat& electrons_per_ms, double light_factor, Rng& rng,
                  ExposureInfo* info = nullptr) const;

  const Eigen::Matrix3d& ColorMatrix() const { return color_matrix_; }
  // One-push white balance: the gains that make a white under `irradiance` neutral.
  void SetOnePushWhite(const Spectrum& irradiance);
  // One-push white balance under each lamp: the white for pictures lit by `light_source`.
  void SetOnePushWhite(const std::string& light_source, const Spectrum& irradiance);
  bool OnePushEachLamp() const;
  // The white-balance gains (green 1) that make a white under `spd` neutral.
  Eigen::Vector3d GainsForWhite(const Spectrum& spd) const;
  // Auto white balance: the gains for a picture whose mean camera RGB is `mean`, and the
  // colour temperature chosen (the Planckian white nearest in log chromaticity, within the range).
  Eigen::Vector3d AutoWhiteGains(const Eigen::Vector3d& mean, double* cct_k = nullptr) const;
  // The factor applied to quantum_efficiency to meet min_illumination_lux (1 when it is 0).
  double ResponsivityScale() const { return responsivity_scale_; }
  // Raw camera RGB of a perfect white under `spd` (any scale): for white-balance calibration.
  Eigen::Vector3d WhiteResponse(const Spectrum& spd) const;

 private:
  SimCameraSettings settings_;
  CameraSensitivity sensitivity_;
  std::array<Spectrum, 3> electron_weights_;
  Eigen::Matrix3d color_matrix_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d calibrated_gains_{1, 1, 1};
  std::map<std::string, Eigen::Vector3d> lamp_gains_;  // OnePushEachLamp(): per lamp
  double responsivity_scale_ = 1.0;
  std::vector<std::pair<double, Eigen::Vector3d>> planck_whites_;  // kAuto: (K, camera RGB)
  std::vector<uint8_t> transfer_lut_;  // linear [0, 1] in kLutSize steps -> 8-bit
};

std::string ToString(ExposureMode mode);
std::string ToString(WhiteBalanceMode mode);
std::string ToString(TransferCurve curve);

}  // namespace photomodel
