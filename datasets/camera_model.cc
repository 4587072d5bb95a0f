#include "datasets/camera_model.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "datasets/colorimetry.h"
#include "datasets/illuminant.h"
#include "datasets/natural_light.h"
#include "datasets/reflectance_basis.h"
#include "engine/error.h"

namespace photomodel {
namespace {

constexpr int kLutSize = 4096;
constexpr double kPlanckJs = 6.62607015e-34;
constexpr double kLightSpeedMs = 2.99792458e8;
constexpr double kNtscFieldMs = 1000.0 / 60.0;

double DbToLinear(double db) { return std::pow(10.0, db / 20.0); }

double Transfer(TransferCurve curve, double v) {
  v = std::clamp(v, 0.0, 1.0);
  switch (curve) {
    case TransferCurve::kBt709:
      return v < 0.018 ? 4.5 * v : 1.099 * std::pow(v, 0.45) - 0.099;
    case TransferCurve::kSrgb:
      return LinearToSrgb(v);
    case TransferCurve::kLinear:
      return v;
  }
  return v;
}

}  // namespace

std::string ToString(ExposureMode mode) {
  switch (mode) {
    case ExposureMode::kAuto:
      return "auto";
    case ExposureMode::kFixed:
      return "fixed";
    case ExposureMode::kFullAuto:
      return "full_auto";
  }
  return "?";
}
std::string ToString(WhiteBalanceMode mode) {
  switch (mode) {
    case WhiteBalanceMode::kCalibrated:
      return "calibrated";
    case WhiteBalanceMode::kFixed:
      return "fixed";
    case WhiteBalanceMode::kAuto:
      return "auto";
    case WhiteBalanceMode::kOnePush:
      return "one_push";
    case WhiteBalanceMode::kTemperature:
      return "temperature";
  }
  return "?";
}
std::string ToString(TransferCurve curve) {
  switch (curve) {
    case TransferCurve::kBt709:
      return "bt709";
    case TransferCurve::kSrgb:
      return "srgb";
    case TransferCurve::kLinear:
      return "linear";
  }
  return "?";
}

void SimCameraSettings::Validate(const std::string& where) const {
  auto positive = [&](double v, const char* name) {
    if (!(v > 0) || !std::isfinite(v))
      throw InputError(where, std::string(name) + ": expected a positive number");
  };
  positive(f_number, "f_number");
  positive(pixel_pitch_um, "pixel_pitch_um");
  positive(quantum_efficiency, "quantum_efficiency");
  positive(optics_transmission, "optics_transmission");
  positive(exposure_ms, "exposure.exposure_ms");
  positive(min_exposure_ms, "exposure.min_exposure_ms");
  positive(max_exposure_ms, "exposure.max_exposure_ms");
  positive(target_level, "exposure.target_level");
  positive(full_well_e, "full_well_e");
  if (quantum_efficiency > 1)
    throw InputError(where, "quantum_efficiency: expected a value in (0, 1]");
  if (optics_transmission > 1)
    throw InputError(where, "optics_transmission: expected a value in (0, 1]");
  if (min_exposure_ms > max_exposure_ms)
    throw InputError(where, "exposure.min_exposure_ms: must not exceed exposure.max_exposure_ms");
  if (target_level >= 1)
    throw InputError(where, "exposure.target_level: expected a value in (0, 1)");
  if (!(read_noise_e >= 0)) throw InputError(where, "read_noise_e: expected a number >= 0");
  if (!(gain_db >= 0 && gain_db <= 48)) throw InputError(where, "gain_db: expected 0-48 dB");
  if (!(max_gain_db >= 0 && max_gain_db <= 48))
    throw InputError(where, "exposure.max_gain_db: expected 0-48 dB");
  if (!(blur_px >= 0 && blur_px <= 10)) throw InputError(where, "blur_px: expected 0-10 pixels");
  if (!(chroma_blur_px >= 0 && chroma_blur_px <= 20))
    throw InputError(where, "chroma_blur_px: expected 0-20 pixels");
  if (!(max_f_number >= f_number))
    throw InputError(where, "exposure.max_f_number: must not be below f_number");
  if (!(min_cct_k >= 1000 && max_cct_k <= 25000 && min_cct_k < max_cct_k))
    throw InputError(where, "white_balance.min_cct_k/max_cct_k: expected 1000 <= min < max <= 25000");
  if (!(temperature_k >= 1000 && temperature_k <= 25000))
    throw InputError(where, "white_balance.temperature_k: expected 1000-25000 K");
  if (!(min_illumination_lux >= 0))
    throw InputError(where, "min_illumination_lux: expected a number >= 0");
  for (int c = 0; c < 3; ++c)
    if (!(white_balance_gains[c] > 0))
      throw InputError(where, "white_balance.gains: expected three positive numbers");
}

Json SimCameraSettingsToJson(const SimCameraSettings& s) {
  Json exposure = {{"mode", ToString(s.exposure_mode)},
                   {"exposure_ms", s.exposure_ms},
                   {"gain_db", s.gain_db},
                   {"min_exposure_ms", s.min_exposure_ms},
                   {"max_exposure_ms", s.max_exposure_ms},
                   {"max_gain_db", s.max_gain_db},
                   {"target_level", s.target_level},
                   {"max_f_number", s.max_f_number}};
  Json wb = {
      {"mode", ToString(s.white_balance)},
      {"reference", s.white_balance_reference},
      {"gains", {s.white_balance_gains[0], s.white_balance_gains[1], s.white_balance_gains[2]}},
      {"min_cct_k", s.min_cct_k},
      {"max_cct_k", s.max_cct_k},
      {"temperature_k", s.temperature_k},
      {"one_push", {{"light_source", s.one_push_light}, {"lux", s.one_push_lux}}}};
  return Json{{"sensitivity", s.sensitivity},
              {"f_number", s.f_number},
              {"pixel_pitch_um", s.pixel_pitch_um},
              {"quantum_efficiency", s.quantum_efficiency},
              {"optics_transmission", s.optics_transmission},
              {"exposure", exposure},
              {"full_well_e", s.full_well_e},
              {"read_noise_e", s.read_noise_e},
              {"noise", s.noise},
              {"white_balance", wb},
              {"color_matrix", s.color_matrix},
              {"transfer", ToString(s.transfer)},
              {"blur_px", s.blur_px},
              {"min_illumination_lux", s.min_illumination_lux},
              {"chroma_blur_px", s.chroma_blur_px},
              {"bayer", ToString(s.bayer)}};
}

SimCameraSettings SimCameraSettingsFromJson(const JsonReader& r) {
  r.RejectUnknownKeys({"sensitivity", "f_number", "pixel_pitch_um", "quantum_efficiency",
                       "optics_transmission", "exposure", "full_well_e", "read_noise_e", "noise",
                       "white_balance", "color_matrix", "transfer", "blur_px",
                       "min_illumination_lux", "chroma_blur_px", "bayer"});
  SimCameraSettings s;
  s.sensitivity = r.String("sensitivity", s.sensitivity);
  s.f_number = r.NumberIn("f_number", 0.5, 64, s.f_number);
  s.pixel_pitch_um = r.NumberIn("pixel_pitch_um", 0.5, 50, s.pixel_pitch_um);
  s.quantum_efficiency = r.NumberIn("quantum_efficiency", 0.001, 1, s.quantum_efficiency);
  s.optics_transmission = r.NumberIn("optics_transmission", 0.001, 1, s.optics_transmission);
  if (r.Has("exposure")) {
    const JsonReader e = r.Child("exposure");
    e.RejectUnknownKeys({"mode", "exposure_ms", "gain_db", "min_exposure_ms", "max_exposure_ms",
                         "max_gain_db", "target_level", "max_f_number"});
    const std::string mode = e.String("mode", ToString(s.exposure_mode));
    if (mode == "auto")
      s.exposure_mode = ExposureMode::kAuto;
    else if (mode == "fixed")
      s.exposure_mode = ExposureMode::kFixed;
    else if (mode == "full_auto")
      s.exposure_mode = ExposureMode::kFullAuto;
    else
      e.Fail("mode", "expected \"auto\", \"full_auto\" or \"fixed\", got \"" + mode + "\"");
    s.exposure_ms = e.NumberIn("exposure_ms", 0.001, 10000, s.exposure_ms);
    s.gain_db = e.NumberIn("gain_db", 0, 48, s.gain_db);
    s.min_exposure_ms = e.NumberIn("min_exposure_ms", 0.001, 10000, s.min_exposure_ms);
    s.max_exposure_ms = e.NumberIn("max_exposure_ms", 0.001, 10000, s.max_exposure_ms);
    s.max_gain_db = e.NumberIn("max_gain_db", 0, 48, s.max_gain_db);
    s.target_level = e.NumberIn("target_level", 0.001, 0.999, s.target_level);
    s.max_f_number = e.NumberIn("max_f_number", 0.5, 128, s.max_f_number);
  }
  s.full_well_e = r.NumberIn("full_well_e", 1, 1e7, s.full_well_e);
  s.read_noise_e = r.NumberIn("read_noise_e", 0, 1e4, s.read_noise_e);
  s.noise = r.Bool("noise", s.noise);
  if (r.Has("white_balance")) {
    const JsonReader w = r.Child("white_balance");
    w.RejectUnknownKeys(
        {"mode", "reference", "gains", "min_cct_k", "max_cct_k", "temperature_k", "one_push"});
    const std::string mode = w.String("mode", ToString(s.white_balance));
    if (mode == "calibrated")
      s.white_balance = WhiteBalanceMode::kCalibrated;
    else if (mode == "fixed")
      s.white_balance = WhiteBalanceMode::kFixed;
    else if (mode == "auto")
      s.white_balance = WhiteBalanceMode::kAuto;
    else if (mode == "one_push")
      s.white_balance = WhiteBalanceMode::kOnePush;
    else if (mode == "temperature")
      s.white_balance = WhiteBalanceMode::kTemperature;
    else
      w.Fail("mode", "expected \"calibrated\", \"fixed\", \"auto\", \"one_push\" or "
                     "\"temperature\", got \"" + mode + "\"");
    s.min_cct_k = w.NumberIn("min_cct_k", 1000, 25000, s.min_cct_k);
    s.max_cct_k = w.NumberIn("max_cct_k", 1000, 25000, s.max_cct_k);
    s.temperature_k = w.NumberIn("temperature_k", 1000, 25000, s.temperature_k);
    if (w.Has("one_push")) {
      const JsonReader o = w.Child("one_push");
      o.RejectUnknownKeys({"light_source", "lux"});
      s.one_push_light = o.String("light_source", s.one_push_light);
      s.one_push_lux = o.NumberIn("lux", 1e-3, 200000, s.one_push_lux);
    }
    s.white_balance_reference = w.String("reference", s.white_balance_reference);
    if (w.Has("gains")) {
      const std::vector<double> g = w.NumberArray("gains", 3);
      for (int c = 0; c < 3; ++c) {
        if (!(g[c] > 0)) w.Fail("gains", "expected three positive numbers");
        s.white_balance_gains[c] = g[c];
      }
    }
  }
  s.color_matrix = r.Bool("color_matrix", s.color_matrix);
  const std::string transfer = r.String("transfer", ToString(s.transfer));
  if (transfer == "bt709")
    s.transfer = TransferCurve::kBt709;
  else if (transfer == "srgb")
    s.transfer = TransferCurve::kSrgb;
  else if (transfer == "linear")
    s.transfer = TransferCurve::kLinear;
  else
    r.Fail("transfer", "expected \"bt709\", \"srgb\" or \"linear\", got \"" + transfer + "\"");
  s.blur_px = r.NumberIn("blur_px", 0, 10, s.blur_px);
  s.min_illumination_lux = r.NumberIn("min_illumination_lux", 0, 1000, s.min_illumination_lux);
  s.chroma_blur_px = r.NumberIn("chroma_blur_px", 0, 20, s.chroma_blur_px);
  const std::string bayer = r.String("bayer", ToString(s.bayer));
  if (bayer == "none")
    s.bayer = BayerDemosaic::kNone;
  else if (bayer == "bilinear")
    s.bayer = BayerDemosaic::kBilinear;
  else if (bayer == "edge_aware")
    s.bayer = BayerDemosaic::kEdgeAware;
  else
    r.Fail("bayer", "expected \"none\", \"bilinear\" or \"edge_aware\", got \"" + bayer + "\"");
  s.Validate(r.Where());
  return s;
}

Json ExposureInfoToJson(const ExposureInfo& info) {
  return Json{
      {"exposure_ms", info.exposure_ms},
      {"gain_db", info.gain_db},
      {"white_balance_gains",
       {info.white_balance_gains[0], info.white_balance_gains[1], info.white_balance_gains[2]}},
      {"exposure_limited", info.clipped_exposure},
      {"f_number", info.f_number},
      {"white_cct_k", info.white_cct_k}};
}

CameraModel::CameraModel(const SimCameraSettings& settings, const std::string& base_dir)
    : settings_(settings) {
  settings_.Validate("camera");
  sensitivity_ = LoadCameraSensitivity(settings_.sensitivity, "camera.sensitivity", base_dir);
  // Sensor irradiance of a Lambertian scene point: E * R * T / (4 N^2) (distant object); photons
  // per joule at lambda: lambda / (h c); one pixel's area; per millisecond.
  const double pitch_m = settings_.pixel_pitch_um * 1e-6;
  const double scale = settings_.optics_transmission /
                       (4.0 * settings_.f_number * settings_.f_number) * pitch_m * pitch_m *
                       settings_.quantum_efficiency * 1e-3;
  for (int c = 0; c < 3; ++c)
    for (int i = 0; i < kSpectrumSamples; ++i)
      electron_weights_[c][i] =
          scale * sensitivity_.rgb[c][i] * WavelengthNm(i) * 1e-9 / (kPlanckJs * kLightSpeedMs);
  if (settings_.min_illumination_lux > 0) {
    // The datasheet's minimum illumination: a 89.9 % white under 3200 K at that illuminance
    // reaches 50 IRE (50 % of the bt709 video signal, linear 0.259) at f_number, 1/60 s and full
    // gain, on the green channel (which white balance leaves as it is).
    const double fifty_ire_linear = std::pow((0.5 + 0.099) / 1.099, 1.0 / 0.45);
    const double electrons =
        Integrate(ScaleToLux(PlanckSpd(3200.0), settings_.min_illumination_lux) * 0.899,
                  electron_weights_[1]) * kNtscFieldMs;
    const double level = electrons * DbToLinear(settings_.max_gain_db) / settings_.full_well_e;
    responsivity_scale_ = fifty_ire_linear / level;
    for (auto& w : electron_weights_) w *= responsivity_scale_;
  }

  if (settings_.color_matrix) {
    // Fit camera RGB (white-balanced under D65) -> linear sRGB on the reference reflectances.
    const Spectrum d65 = LoadIlluminant("D65", "camera colour matrix");
    const Eigen::Vector3d white = WhiteResponse(d65);
    const ReflectanceBasis& basis = ReflectanceBasis::Default();
    Eigen::Matrix3d xxt = Eigen::Matrix3d::Zero(), yxt = Eigen::Matrix3d::Zero();
    for (const char* file : {"colorchecker_n_ohta_iso17321_reflectance.csv",
                             "cie224_2017_ces99_reflectance_5nm.csv"}) {
      for (const Spectrum& r : BuiltinTable(file).spectra) {
        Eigen::Vector3d x;
        // Camera RGB as rendered: photon counts (electron weights), not energy-weighted curves.
        for (int c = 0; c < 3; ++c) x[c] = Integrate(d65 * r, electron_weights_[c]) / white[c];
        const Eigen::Vector3d y = basis.ToLinearSrgb(r);
        xxt += x * x.transpose();
        yxt += y * x.transpose();
      }
    }
    color_matrix_ = yxt * xxt.inverse();
    // Keep white white: scale each row so that it sums to 1.
    for (int row = 0; row < 3; ++row) color_matrix_.row(row) /= color_matrix_.row(row).sum();
  }
  if (settings_.white_balance == WhiteBalanceMode::kCalibrated) {
    const Eigen::Vector3d white = WhiteResponse(LoadIlluminant(
        settings_.white_balance_reference, "camera.white_balance.reference", base_dir));
    calibrated_gains_ = Eigen::Vector3d(white[1] / white[0], 1.0, white[1] / white[2]);
  } else if (settings_.white_balance == WhiteBalanceMode::kFixed) {
    calibrated_gains_ = settings_.white_balance_gains;
  } else if (settings_.white_balance == WhiteBalanceMode::kTemperature) {
    calibrated_gains_ = GainsForWhite(PlanckSpd(settings_.temperature_k));
  } else if (settings_.white_balance == WhiteBalanceMode::kAuto) {
    // Planckian whites every 2 mired over the allowed range.
    const double mired_hi = 1e6 / settings_.min_cct_k, mired_lo = 1e6 / settings_.max_cct_k;
    const int steps = std::max(2, static_cast<int>(std::ceil((mired_hi - mired_lo) / 2.0)));
    for (int i = 0; i <= steps; ++i) {
      const double kelvin = 1e6 / (mired_lo + (mired_hi - mired_lo) * i / steps);
      planck_whites_.emplace_back(kelvin, WhiteResponse(PlanckSpd(kelvin)));
    }
  }
  transfer_lut_.resize(kLutSize + 1);
  for (int i = 0; i <= kLutSize; ++i)
    transfer_lut_[i] = static_cast<uint8_t>(
        std::lround(255.0 * Transfer(settings_.transfer, static_cast<double>(i) / kLutSize)));
}

Eigen::Vector3d CameraModel::GainsForWhite(const Spectrum& spd) const {
  const Eigen::Vector3d white = WhiteResponse(spd);
  return Eigen::Vector3d(white[1] / white[0], 1.0, white[1] / white[2]);
}

void CameraModel::SetOnePushWhite(const Spectrum& irradiance) {
  calibrated_gains_ = GainsForWhite(irradiance);
}

void CameraModel::SetOnePushWhite(const std::string& light_source, const Spectrum& irradiance) {
  lamp_gains_[light_source] = GainsForWhite(irradiance);
}

bool CameraModel::OnePushEachLamp() const {
  return settings_.white_balance == WhiteBalanceMode::kOnePush &&
         settings_.one_push_light == kOnePushEachLamp;
}

Eigen::Vector3d CameraModel::AutoWhiteGains(const Eigen::Vector3d& mean, double* cct_k) const {
  if (!(mean.minCoeff() > 0) || planck_whites_.empty()) {
    if (cct_k != nullptr) *cct_k = 0;
    return Eigen::Vector3d::Ones();
  }
  const double r = std::log(mean[0] / mean[1]), b = std::log(mean[2] / mean[1]);
  double best = 1e300;
  const std::pair<double, Eigen::Vector3d>* chosen = &planck_whites_.front();
  for (const auto& white : planck_whites_) {
    const double dr = std::log(white.second[0] / white.second[1]) - r;
    const double db = std::log(white.second[2] / white.second[1]) - b;
    if (dr * dr + db * db < best) {
      best = dr * dr + db * db;
      chosen = &white;
    }
  }
  if (cct_k != nullptr) *cct_k = chosen->first;
  const Eigen::Vector3d& w = chosen->second;
  return Eigen::Vector3d(w[1] / w[0], 1.0, w[1] / w[2]);
}

Eigen::Vector3d CameraModel::WhiteResponse(const Spectrum& spd) const {
  Eigen::Vector3d w;
  for (int c = 0; c < 3; ++c) w[c] = Integrate(spd, electron_weights_[c]);
  return w;
}

Eigen::Vector3d CameraModel::ElectronsPerMs(const Spectrum& irradiance,
                                            const Spectrum& reflectance) const {
  Eigen::Vector3d e;
  for (int c = 0; c < 3; ++c) e[c] = Integrate(irradiance, reflectance, electron_weights_[c]);
  return e;
}

ExposureInfo CameraModel::Meter(const cv::Mat& electrons_per_ms) const {
  return Meter(electrons_per_ms, std::string());
}

ExposureInfo CameraModel::Meter(const cv::Mat& electrons_per_ms,
                                const std::string& light_source) const {
  CV_Assert(electrons_per_ms.type() == CV_32FC3);
  ExposureInfo info;
  // Mean expected signal per channel on a sparse grid (the camera's metering is noiseless enough).
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  int n = 0;
  for (int y = 2; y < electrons_per_ms.rows; y += 4) {
    const cv::Vec3f* row = electrons_per_ms.ptr<cv::Vec3f>(y);
    for (int x = 2; x < electrons_per_ms.cols; x += 4, ++n)
      for (int c = 0; c < 3; ++c) mean[c] += row[x][c];
  }
  if (n > 0) mean /= n;
  info.f_number = settings_.f_number;
  if (settings_.white_balance == WhiteBalanceMode::kAuto) {
    // Grey world over the whole picture, limited to Planckian whites in the allowed range (the
    // FCB-IX11A's AUTO: 3000-7500 K), so a green sheet cannot turn the picture magenta.
    info.white_balance_gains = AutoWhiteGains(mean, &info.white_cct_k);
  } else if (OnePushEachLamp()) {
    const auto gains = lamp_gains_.find(light_source);
    if (gains == lamp_gains_.end())
      throw std::logic_error("CameraModel::Meter: no one-push white for lamp \"" + light_source +
                             "\"");
    info.white_balance_gains = gains->second;
  } else {
    info.white_balance_gains = calibrated_gains_;
  }
  if (settings_.exposure_mode == ExposureMode::kFixed) {
    info.exposure_ms = settings_.exposure_ms;
    info.gain_db = settings_.gain_db;
    return info;
  }
  // Mean white-balanced level per ms at 0 dB, as a fraction of full scale.
  const double level_per_ms =
      (mean.cwiseProduct(info.white_balance_gains)).mean() /
      (settings_.full_well_e * info.white_balance_gains.minCoeff());  // as Develop scales it
  if (!(level_per_ms > 0)) {
    info.exposure_ms = settings_.max_exposure_ms;
    info.gain_db = settings_.max_gain_db;
    info.clipped_exposure = true;
    return info;
  }
  const double wanted_ms = settings_.target_level / level_per_ms;
  if (settings_.exposure_mode == ExposureMode::kFullAuto) {
    // Shutter fixed at one field; the iris closes while there is too much light, then gain.
    info.exposure_ms = settings_.max_exposure_ms;
    const double excess = info.exposure_ms / wanted_ms;  // > 1: too bright wide open
    if (excess > 1.0) {
      info.f_number = std::min(settings_.max_f_number, settings_.f_number * std::sqrt(excess));
      info.clipped_exposure = info.f_number >= settings_.max_f_number &&
                              settings_.f_number * std::sqrt(excess) > settings_.max_f_number + 1e-9;
    } else if (excess < 1.0) {
      const double missing_db = -20.0 * std::log10(excess);
      info.gain_db = std::min(settings_.max_gain_db, missing_db);
      info.clipped_exposure = missing_db > settings_.max_gain_db + 1e-9;
    }
    return info;
  }
  info.exposure_ms = std::clamp(wanted_ms, settings_.min_exposure_ms, settings_.max_exposure_ms);
  const double missing = settings_.target_level / (level_per_ms * info.exposure_ms);
  if (missing > 1.0) {
    info.gain_db = std::min(settings_.max_gain_db, 20.0 * std::log10(missing));
    info.clipped_exposure = 20.0 * std::log10(missing) > settings_.max_gain_db + 1e-9;
  } else if (missing < 1.0 - 1e-9) {
    info.clipped_exposure = true;  // too bright even at the shortest exposure
  }
  return info;
}

cv::Mat CameraModel::Expose(const cv::Mat& electrons_per_ms, const ExposureInfo& info,
                            double light_factor, Rng& rng) const {
  CV_Assert(electrons_per_ms.type() == CV_32FC3);
  cv::Mat expected = electrons_per_ms;
  if (settings_.blur_px > 0)
    cv::GaussianBlur(electrons_per_ms, expected, cv::Size(0, 0), settings_.blur_px);
  // The iris passes (N0 / N)^2 of the light the electron weights assume (f_number N0).
  const double iris = info.f_number > 0 ? std::pow(settings_.f_number / info.f_number, 2) : 1.0;
  const double t = info.exposure_ms * light_factor * iris;
  const double full_well = settings_.full_well_e;
  const double to_signal = DbToLinear(info.gain_db) / full_well;
  const double read = settings_.read_noise_e;
  const bool noise = settings_.noise;
  auto signal = [&](float expected_rate) {  // one photosite: electrons -> linear signal
    double e = std::max(0.0, static_cast<double>(expected_rate)) * t;
    if (noise) {
      // Poisson shot noise by its normal approximation (exact enough above ~10 electrons; the
      // read noise dominates below), then read noise.
      e = std::max(0.0, e + std::sqrt(e) * rng.Normal()) + read * rng.Normal();
    }
    return static_cast<float>(std::clamp(e, 0.0, full_well) * to_signal);
  };
  if (settings_.bayer != BayerDemosaic::kNone) {  // one colour per photosite, then demosaiced
    cv::Mat mosaic(expected.size(), CV_32FC1);
    for (int y = 0; y < expected.rows; ++y) {
      const cv::Vec3f* in = expected.ptr<cv::Vec3f>(y);
      float* out = mosaic.ptr<float>(y);
      for (int x = 0; x < expected.cols; ++x) out[x] = signal(in[x][RggbChannel(x, y)]);
    }
    return DemosaicRggb(mosaic, settings_.bayer);
  }
  cv::Mat raw(expected.size(), CV_32FC3);
  for (int y = 0; y < expected.rows; ++y) {
    const cv::Vec3f* in = expected.ptr<cv::Vec3f>(y);
    cv::Vec3f* out = raw.ptr<cv::Vec3f>(y);
    for (int x = 0; x < expected.cols; ++x)
      for (int c = 0; c < 3; ++c) out[x][c] = signal(in[x][c]);
  }
  return raw;
}

cv::Mat CameraModel::Develop(const cv::Mat& raw, const ExposureInfo& info) const {
  CV_Assert(raw.type() == CV_32FC3);
  cv::Mat out(raw.size(), CV_8UC3);
  const Eigen::Matrix3f m = color_matrix_.cast<float>();
  const Eigen::Vector3f gains = info.white_balance_gains.cast<float>();
  // A channel saturated on the sensor must stay saturated after white balance: clip each
  // white-balanced channel at the smallest gain (the level every channel reaches at full scale),
  // so a clipped white is white, not magenta, then rescale to full scale.
  const float clip = gains.minCoeff();
  for (int y = 0; y < raw.rows; ++y) {
    const cv::Vec3f* in = raw.ptr<cv::Vec3f>(y);
    cv::Vec3b* o = out.ptr<cv::Vec3b>(y);
    for (int x = 0; x < raw.cols; ++x) {
      Eigen::Vector3f v;
      for (int c = 0; c < 3; ++c) v[c] = std::min(std::min(in[x][c], 1.0f) * gains[c], clip) / clip;
      const Eigen::Vector3f rgb = m * v;
      for (int c = 0; c < 3; ++c) {
        const float clamped = std::clamp(rgb[c], 0.0f, 1.0f);
        o[x][c] = transfer_lut_[static_cast<int>(clamped * kLutSize + 0.5f)];
      }
    }
  }
  if (settings_.chroma_blur_px > 0) {
    // Video chroma bandwidth: blur Cr and Cb along the lines, keep luma (BT.601 on the encoded
    // signal, as the video encoder does).
    cv::Mat ycrcb;
    cv::cvtColor(out, ycrcb, cv::COLOR_RGB2YCrCb);
    std::vector<cv::Mat> planes;
    cv::split(ycrcb, planes);
    for (int c = 1; c <= 2; ++c)
      cv::GaussianBlur(planes[c], planes[c], cv::Size(0, 0), settings_.chroma_blur_px, 1e-3);
    cv::merge(planes, ycrcb);
    cv::cvtColor(ycrcb, out, cv::COLOR_YCrCb2RGB);
  }
  return out;
}

cv::Mat CameraModel::Capture(const cv::Mat& electrons_per_ms, double light_factor, Rng& rng,
                             ExposureInfo* info) const {
  const ExposureInfo chosen = Meter(electrons_per_ms);
  if (info != nullptr) *info = chosen;
  return Develop(Expose(electrons_per_ms, chosen, light_factor, rng), chosen);
}

}  // namespace photomodel
