#include "datasets/camera_model.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "datasets/colorimetry.h"
#include "datasets/illuminant.h"
#include "datasets/reflectance_basis.h"
#include "engine/error.h"

namespace photomodel {
namespace {

constexpr int kLutSize = 4096;
constexpr double kPlanckJs = 6.62607015e-34;
constexpr double kLightSpeedMs = 2.99792458e8;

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

std::string ToString(ExposureMode mode) { return mode == ExposureMode::kAuto ? "auto" : "fixed"; }
std::string ToString(WhiteBalanceMode mode) {
  switch (mode) {
    case WhiteBalanceMode::kCalibrated:
      return "calibrated";
    case WhiteBalanceMode::kFixed:
      return "fixed";
    case WhiteBalanceMode::kAuto:
      return "auto";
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
                   {"target_level", s.target_level}};
  Json wb = {
      {"mode", ToString(s.white_balance)},
      {"reference", s.white_balance_reference},
      {"gains", {s.white_balance_gains[0], s.white_balance_gains[1], s.white_balance_gains[2]}}};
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
              {"blur_px", s.blur_px}};
}

SimCameraSettings SimCameraSettingsFromJson(const JsonReader& r) {
  r.RejectUnknownKeys({"sensitivity", "f_number", "pixel_pitch_um", "quantum_efficiency",
                       "optics_transmission", "exposure", "full_well_e", "read_noise_e", "noise",
                       "white_balance", "color_matrix", "transfer", "blur_px"});
  SimCameraSettings s;
  s.sensitivity = r.String("sensitivity", s.sensitivity);
  s.f_number = r.NumberIn("f_number", 0.5, 64, s.f_number);
  s.pixel_pitch_um = r.NumberIn("pixel_pitch_um", 0.5, 50, s.pixel_pitch_um);
  s.quantum_efficiency = r.NumberIn("quantum_efficiency", 0.001, 1, s.quantum_efficiency);
  s.optics_transmission = r.NumberIn("optics_transmission", 0.001, 1, s.optics_transmission);
  if (r.Has("exposure")) {
    const JsonReader e = r.Child("exposure");
    e.RejectUnknownKeys({"mode", "exposure_ms", "gain_db", "min_exposure_ms", "max_exposure_ms",
                         "max_gain_db", "target_level"});
    const std::string mode = e.String("mode", ToString(s.exposure_mode));
    if (mode == "auto")
      s.exposure_mode = ExposureMode::kAuto;
    else if (mode == "fixed")
      s.exposure_mode = ExposureMode::kFixed;
    else
      e.Fail("mode", "expected \"auto\" or \"fixed\", got \"" + mode + "\"");
    s.exposure_ms = e.NumberIn("exposure_ms", 0.001, 10000, s.exposure_ms);
    s.gain_db = e.NumberIn("gain_db", 0, 48, s.gain_db);
    s.min_exposure_ms = e.NumberIn("min_exposure_ms", 0.001, 10000, s.min_exposure_ms);
    s.max_exposure_ms = e.NumberIn("max_exposure_ms", 0.001, 10000, s.max_exposure_ms);
    s.max_gain_db = e.NumberIn("max_gain_db", 0, 48, s.max_gain_db);
    s.target_level = e.NumberIn("target_level", 0.001, 0.999, s.target_level);
  }
  s.full_well_e = r.NumberIn("full_well_e", 1, 1e7, s.full_well_e);
  s.read_noise_e = r.NumberIn("read_noise_e", 0, 1e4, s.read_noise_e);
  s.noise = r.Bool("noise", s.noise);
  if (r.Has("white_balance")) {
    const JsonReader w = r.Child("white_balance");
    w.RejectUnknownKeys({"mode", "reference", "gains"});
    const std::string mode = w.String("mode", ToString(s.white_balance));
    if (mode == "calibrated")
      s.white_balance = WhiteBalanceMode::kCalibrated;
    else if (mode == "fixed")
      s.white_balance = WhiteBalanceMode::kFixed;
    else if (mode == "auto")
      s.white_balance = WhiteBalanceMode::kAuto;
    else
      w.Fail("mode", "expected \"calibrated\", \"fixed\" or \"auto\", got \"" + mode + "\"");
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
  s.Validate(r.Where());
  return s;
}

Json ExposureInfoToJson(const ExposureInfo& info) {
  return Json{
      {"exposure_ms", info.exposure_ms},
      {"gain_db", info.gain_db},
      {"white_balance_gains",
       {info.white_balance_gains[0], info.white_balance_gains[1], info.white_balance_gains[2]}},
      {"exposure_limited", info.clipped_exposure}};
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
        for (int c = 0; c < 3; ++c) x[c] = Integrate(d65 * r, sensitivity_.rgb[c]) / white[c];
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
  }
  transfer_lut_.resize(kLutSize + 1);
  for (int i = 0; i <= kLutSize; ++i)
    transfer_lut_[i] = static_cast<uint8_t>(
        std::lround(255.0 * Transfer(settings_.transfer, static_cast<double>(i) / kLutSize)));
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
  if (settings_.white_balance == WhiteBalanceMode::kAuto) {
    // Gray world, limited to a plausible range (real cameras restrict AWB to near-Planckian
    // lights).
    for (int c = 0; c < 3; ++c)
      info.white_balance_gains[c] = mean[c] > 0 ? std::clamp(mean[1] / mean[c], 0.25, 4.0) : 1.0;
    info.white_balance_gains[1] = 1.0;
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
      (mean.cwiseProduct(info.white_balance_gains)).mean() / settings_.full_well_e;
  if (!(level_per_ms > 0)) {
    info.exposure_ms = settings_.max_exposure_ms;
    info.gain_db = settings_.max_gain_db;
    info.clipped_exposure = true;
    return info;
  }
  const double wanted_ms = settings_.target_level / level_per_ms;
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
  cv::Mat raw(expected.size(), CV_32FC3);
  const double t = info.exposure_ms * light_factor;
  const double full_well = settings_.full_well_e;
  const double to_signal = DbToLinear(info.gain_db) / full_well;
  const double read = settings_.read_noise_e;
  const bool noise = settings_.noise;
  for (int y = 0; y < expected.rows; ++y) {
    const cv::Vec3f* in = expected.ptr<cv::Vec3f>(y);
    cv::Vec3f* out = raw.ptr<cv::Vec3f>(y);
    for (int x = 0; x < expected.cols; ++x) {
      for (int c = 0; c < 3; ++c) {
        double e = std::max(0.0, static_cast<double>(in[x][c])) * t;
        if (noise) {
          // Poisson shot noise by its normal approximation (exact enough above ~10 electrons; the
          // read noise dominates below), then read noise.
          e = std::max(0.0, e + std::sqrt(e) * rng.Normal()) + read * rng.Normal();
        }
        e = std::clamp(e, 0.0, full_well);
        out[x][c] = static_cast<float>(e * to_signal);
      }
    }
  }
  return raw;
}

cv::Mat CameraModel::Develop(const cv::Mat& raw, const ExposureInfo& info) const {
  CV_Assert(raw.type() == CV_32FC3);
  cv::Mat out(raw.size(), CV_8UC3);
  Eigen::Matrix3f m = (color_matrix_ * info.white_balance_gains.asDiagonal()).cast<float>();
  for (int y = 0; y < raw.rows; ++y) {
    const cv::Vec3f* in = raw.ptr<cv::Vec3f>(y);
    cv::Vec3b* o = out.ptr<cv::Vec3b>(y);
    for (int x = 0; x < raw.cols; ++x) {
      // Each channel saturates at full scale before the matrix, as in a real pipeline.
      const Eigen::Vector3f v(std::min(in[x][0], 1.0f), std::min(in[x][1], 1.0f),
                              std::min(in[x][2], 1.0f));
      const Eigen::Vector3f rgb = m * v;
      for (int c = 0; c < 3; ++c) {
        const float clamped = std::clamp(rgb[c], 0.0f, 1.0f);
        o[x][c] = transfer_lut_[static_cast<int>(clamped * kLutSize + 0.5f)];
      }
    }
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
