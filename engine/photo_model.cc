#include "engine/photo_model.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

#include "engine/error.h"
#include "engine/model_contour.h"
#include "engine/model_grid.h"
#include "engine/sheet_value.h"
#include "engine/undistortion.h"

namespace photomodel {
namespace {

cv::Mat LargestRegion(const cv::Mat& mask) {
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  int best = 0, best_area = 0;
  for (int i = 1; i < n; ++i) {
    if (stats.at<int>(i, cv::CC_STAT_AREA) > best_area) {
      best_area = stats.at<int>(i, cv::CC_STAT_AREA);
      best = i;
    }
  }
  if (best == 0) return cv::Mat::zeros(mask.size(), CV_8U);
  return labels == best;
}

cv::Mat Dilate(const cv::Mat& mask, int radius) {
  if (radius <= 0) return mask.clone();
  cv::Mat out;
  cv::dilate(mask, out,
             cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * radius + 1, 2 * radius + 1)));
  return out;
}

}  // namespace

std::string ToString(AchromaticPoints a) { return a == AchromaticPoints::kHue ? "hue" : "value"; }

AchromaticPoints AchromaticPointsFromString(const std::string& name, const std::string& where) {
  if (name == "hue") return AchromaticPoints::kHue;
  if (name == "value") return AchromaticPoints::kValue;
  throw InputError(where, "unknown achromatic_points \"" + name + "\", expected hue or value");
}

void ModelCamera::Validate(const std::string& where) const {
  camera.Validate(where + ": camera");
  if (!(distance_to_table_mm > 0) || !std::isfinite(distance_to_table_mm))
    throw InputError(where + ": distance_to_table_mm", "expected a positive distance in mm");
}

Json ModelCameraToJson(const ModelCamera& m) {
  return Json{{"format", "photomodel.model_camera"},
              {"version", 1},
              {"camera", CameraToJson(m.camera)},
              {"distance_to_table_mm", m.distance_to_table_mm}};
}

ModelCamera ModelCameraFromJson(const Json& json, const std::string& source) {
  const JsonReader r(json, source);
  r.RejectUnknownKeys({"format", "version", "camera", "distance_to_table_mm", "comment"});
  if (r.String("format", "photomodel.model_camera") != "photomodel.model_camera")
    r.Fail("format", "expected \"photomodel.model_camera\"");
  ModelCamera m;
  m.camera = CameraFromJson(r.Child("camera"));
  m.distance_to_table_mm = r.NumberIn("distance_to_table_mm", 1e-6, NAN);
  m.Validate(source);
  return m;
}

ModelCamera LoadModelCamera(const std::string& path) {
  return ModelCameraFromJson(ReadJsonFile(path, InputKind::kRig), path);
}

void SaveModelCamera(const ModelCamera& m, const std::string& path) {
  WriteJsonFile(path, ModelCameraToJson(m));
}

void ModelOptions::Validate(const std::string& where) const {
  if (!(background_threshold > 0))
    throw InputError(where + ".background_threshold", "expected a positive hue threshold");
  if (background_threshold * DegreesPerUnit(hue_scale) >= 180.0)
    throw InputError(where + ".background_threshold", "must be below half a turn of hue");
  if (sampling_step_px < 1 || sampling_step_px > 100)
    throw InputError(where + ".sampling_step_px", "expected 1 <= value <= 100");
  if (open_radius_px < 0 || open_radius_px > 50)
    throw InputError(where + ".open_radius_px", "expected 0 <= value <= 50");
  if (outer_gap_px < 0 || outer_gap_px > 500)
    throw InputError(where + ".outer_gap_px", "expected 0 <= value <= 500");
  if (outer_width_px < 1 || outer_width_px > 500)
    throw InputError(where + ".outer_width_px", "expected 1 <= value <= 500");
  if (!(min_chroma > 0 && min_chroma < 1)) throw InputError(where + ".min_chroma", "expected 0 < value < 1");
  if (contour_step_px < 0 || contour_step_px > 100)
    throw InputError(where + ".contour_step_px", "expected 0 (none) <= value <= 100");
  if (!(contour_offset_px >= 0.5 && contour_offset_px <= 20))
    throw InputError(where + ".contour_offset_px", "expected 0.5 <= value <= 20 pixels");
  if (grid_seed < 0) throw InputError(where + ".grid_seed", "expected a value >= 0");
  if (grid_points < 0 || grid_points > 1000000)
    throw InputError(where + ".grid_points", "expected 0 (the step decides) <= value <= 1000000");
  hue.Validate(where + ".hue");
}

Json ModelOptionsToJson(const ModelOptions& o) {
  Json j{{"background_threshold", o.background_threshold},
              {"hue_scale", ToString(o.hue_scale)},
              {"achromatic", ToString(o.hue.achromatic)},
              {"min_saturation", o.hue.min_saturation},
              {"min_value", o.hue.min_value},
              {"sampling_step_px", o.sampling_step_px},
              {"open_radius_px", o.open_radius_px},
              {"keep_largest_region", o.keep_largest_region},
              {"outer_gap_px", o.outer_gap_px},
              {"outer_width_px", o.outer_width_px}};
  // Written only when set, so the resolved specs of runs made before they existed stay the same.
  const ModelOptions defaults;
  if (o.achromatic_points != defaults.achromatic_points) j["achromatic_points"] = ToString(o.achromatic_points);
  if (o.min_chroma != defaults.min_chroma) j["min_chroma"] = o.min_chroma;
  if (o.contour_step_px != defaults.contour_step_px) j["contour_step_px"] = o.contour_step_px;
  if (o.stratified_grid != defaults.stratified_grid) j["stratified_grid"] = o.stratified_grid;
  if (o.grid_seed != defaults.grid_seed) j["grid_seed"] = o.grid_seed;
  if (o.grid_points != defaults.grid_points) j["grid_points"] = o.grid_points;
  if (o.contour_offset_px != defaults.contour_offset_px)
    j["contour_offset_px"] = o.contour_offset_px;
  return j;
}

ModelOptions ModelOptionsFromJson(const JsonReader& r) {
  r.RejectUnknownKeys({"background_threshold", "hue_scale", "achromatic", "min_saturation",
                       "min_value", "sampling_step_px", "open_radius_px", "keep_largest_region",
                       "outer_gap_px", "outer_width_px", "achromatic_points", "min_chroma",
                       "contour_step_px", "contour_offset_px", "stratified_grid", "grid_seed",
                       "grid_points"});
  ModelOptions o;
  o.background_threshold = r.NumberIn("background_threshold", 1e-9, 255, o.background_threshold);
  if (r.Has("hue_scale")) o.hue_scale = HueScaleFromString(r.String("hue_scale"), r.Where("hue_scale"));
  if (r.Has("achromatic"))
    o.hue.achromatic = AchromaticPolicyFromString(r.String("achromatic"), r.Where("achromatic"));
  o.hue.min_saturation = r.NumberIn("min_saturation", 0, 1, o.hue.min_saturation);
  o.hue.min_value = r.NumberIn("min_value", 0, 1, o.hue.min_value);
  o.sampling_step_px = r.IntegerIn("sampling_step_px", 1, 100, o.sampling_step_px);
  o.open_radius_px = r.IntegerIn("open_radius_px", 0, 50, o.open_radius_px);
  o.keep_largest_region = r.Bool("keep_largest_region", o.keep_largest_region);
  o.outer_gap_px = r.IntegerIn("outer_gap_px", 0, 500, o.outer_gap_px);
  o.outer_width_px = r.IntegerIn("outer_width_px", 1, 500, o.outer_width_px);
  if (r.Has("achromatic_points"))
    o.achromatic_points = AchromaticPointsFromString(r.String("achromatic_points"), r.Where("achromatic_points"));
  o.min_chroma = r.NumberIn("min_chroma", 0, 1, o.min_chroma);
  o.contour_step_px = r.IntegerIn("contour_step_px", 0, 100, o.contour_step_px);
  o.contour_offset_px = r.NumberIn("contour_offset_px", 0.5, 20, o.contour_offset_px);
  o.stratified_grid = r.Bool("stratified_grid", o.stratified_grid);
  o.grid_seed = r.IntegerIn("grid_seed", 0, 1000000, o.grid_seed);
  o.grid_points = r.IntegerIn("grid_points", 0, 1000000, o.grid_points);
  o.Validate(r.Where());
  return o;
}

int PhotoModel::inner_count() const {
  int n = 0;
  for (const auto& p : points) n += p.inner ? 1 : 0;
  return n;
}

int PhotoModel::outer_count() const { return static_cast<int>(points.size()) - inner_count(); }

void PhotoModel::Validate(const std::string& where) const {
  if (inner_count() == 0)
    throw InputError(where, "the photo-model is empty: no S_in points (is the cloth's hue the "
                            "same as the background's?)");
  if (!std::isfinite(background_hue_deg) || !(mm_per_px > 0))
    throw InputError(where, "background_hue_deg and mm_per_px must be finite (and mm_per_px > 0)");
  bool any_achromatic = false;
  for (const auto& p : points) {
    if (!std::isfinite(p.x_mm) || !std::isfinite(p.y_mm))
      throw InputError(where, "a model point has non-finite coordinates");
    any_achromatic = any_achromatic || p.achromatic;
  }
  if (any_achromatic && !(background_value > 0))
    throw InputError(where, "the model has achromatic points but no background_value (> 0) to relate their values to");
}

PhotoModel BuildPhotoModel(const cv::Mat& background_rgb, const cv::Mat& cloth_rgb,
                           const ModelCamera& model_camera, const ModelOptions& options,
                           ModelImages* images) {
  options.Validate("model options");
  model_camera.Validate("model camera");
  const cv::Size expected(model_camera.camera.width, model_camera.camera.height);
  if (background_rgb.empty() || cloth_rgb.empty())
    throw InputError("model images", "background or cloth image is empty");
  if (background_rgb.size() != cloth_rgb.size())
    throw InputError("model images", "background is " + std::to_string(background_rgb.cols) + "x" +
                                         std::to_string(background_rgb.rows) + " but cloth is " +
                                         std::to_string(cloth_rgb.cols) + "x" +
                                         std::to_string(cloth_rgb.rows) + "; expected equal sizes");
  if (background_rgb.size() != expected)
    throw InputError("model images", "images are " + std::to_string(cloth_rgb.cols) + "x" +
                                         std::to_string(cloth_rgb.rows) +
                                         " but the model camera is " +
                                         std::to_string(expected.width) + "x" +
                                         std::to_string(expected.height));
  CV_Assert(background_rgb.type() == CV_8UC3 && cloth_rgb.type() == CV_8UC3);
  if (cv::norm(background_rgb, cloth_rgb, cv::NORM_INF) == 0)
    throw InputError("model images",
                     "the cloth image is the background image, pixel for pixel: expected the "
                     "table with the cloth on it and the empty table");

  // The undistorted border has no hue: it is neither cloth nor part of the background's mean.
  cv::Mat background_tone, cloth_tone;
  const cv::Mat background_hue = UndistortedHue(background_rgb, model_camera.camera, options.hue, &background_tone);
  const cv::Mat cloth_hue = UndistortedHue(cloth_rgb, model_camera.camera, options.hue, &cloth_tone);
  const bool by_value = options.achromatic_points == AchromaticPoints::kValue;
  auto achromatic_at = [&](const cv::Mat& tone, int y, int x) {
    return by_value && IsAchromaticTone(tone.at<cv::Vec2b>(y, x)[1], options.min_chroma);
  };

  PhotoModel model;
  model.options = options;
  model.background_hue_deg = CircularMeanHueDeg(background_hue);
  if (by_value) {
    // Achromatic pixels join S_in: that needs a sheet that has none of them.
    int achromatic = 0, total = 0;
    for (int y = 0; y < background_tone.rows; ++y)
      for (int x = 0; x < background_tone.cols; ++x) {
        total += background_tone.at<cv::Vec2b>(y, x)[1] != kNoToneChroma;
        achromatic += achromatic_at(background_tone, y, x);
      }
    if (4 * achromatic > total)
      throw InputError("model background image", "more than a quarter of the sheet's pixels have a chroma below "
                                                 "min_chroma: achromatic_points \"value\" needs a coloured sheet");
  }
  if (!std::isfinite(model.background_hue_deg))
    throw InputError("model background image", "has no meaningful mean hue (achromatic or "
                                               "hues cancel out); use a coloured background sheet");
  const int threshold_tenths =
      static_cast<int>(std::lround(options.background_threshold * DegreesPerUnit(options.hue_scale) * 10));
  const int background_tenths = static_cast<int>(std::lround(model.background_hue_deg * 10)) %
                                kHueTenthsPerTurn;
  // The sheet around the cloth in the cloth image, whose exposure the points' values share (the
  // empty sheet's, in the background image, is another exposure).
  model.background_value = SheetValue(cloth_hue, cloth_tone, background_tenths, threshold_tenths, options.min_chroma)
                               .value_or(NAN);
  if (by_value && !std::isfinite(model.background_value))
    throw InputError("model cloth image", "less than 1 % of it shows the sheet: achromatic_points \"value\" needs "
                                          "the sheet's brightness around the cloth");

  cv::Mat mask_in(cloth_rgb.size(), CV_8U, cv::Scalar(0));
  for (int y = 0; y < cloth_rgb.rows; ++y) {
    const int16_t* h = cloth_hue.ptr<int16_t>(y);
    uint8_t* m = mask_in.ptr<uint8_t>(y);
    for (int x = 0; x < cloth_rgb.cols; ++x) {
      const bool achromatic = achromatic_at(cloth_tone, y, x);
      m[x] = (achromatic || (h[x] != kNoHue && CircularDifferenceTenths(h[x], background_tenths) > threshold_tenths))
                 ? 255 : 0;
    }
  }
  if (options.open_radius_px > 0) {
    const int k = 2 * options.open_radius_px + 1;
    cv::morphologyEx(mask_in, mask_in, cv::MORPH_OPEN,
                     cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(k, k)));
  }
  if (options.keep_largest_region) mask_in = LargestRegion(mask_in);
  if (cv::countNonZero(mask_in) == 0)
    throw InputError("model cloth image", "no pixel differs in hue from the background by more than "
                                          "the threshold: the photo-model would be empty");
  const cv::Mat inner_reach = Dilate(mask_in, options.outer_gap_px);
  const cv::Mat outer_reach = Dilate(mask_in, options.outer_gap_px + options.outer_width_px);
  cv::Mat mask_out = outer_reach & ~inner_reach;

  const cv::Moments moments = cv::moments(mask_in, true);
  const cv::Point2d origin(moments.m10 / moments.m00, moments.m01 / moments.m00);
  const double sx = model_camera.MmPerPixelX(), sy = model_camera.MmPerPixelY();
  model.mm_per_px = 0.5 * (sx + sy);
  model.origin_px = origin;
  // A model point at (px, py) of the model image, its colour from pixel (x, y).
  auto point_at = [&](double px, double py, int x, int y, bool in) {
    ModelPoint p;
    // The model camera looks straight down: a pixel maps to the table by similar triangles.
    p.x_mm = static_cast<float>((px - origin.x) * sx);
    p.y_mm = static_cast<float>((py - origin.y) * sy);
    const int16_t h = cloth_hue.at<int16_t>(y, x);
    p.hue_deg = h == kNoHue ? NAN : static_cast<float>(h / 10.0);
    p.inner = in;
    const cv::Vec2b tone = cloth_tone.at<cv::Vec2b>(y, x);
    if (tone[1] != kNoToneChroma) {
      p.value = static_cast<float>(tone[0] / 255.0);
      p.chroma = static_cast<float>(tone[1] / 255.0);
    }
    p.achromatic = in && achromatic_at(cloth_tone, y, x);
    return p;
  };
  for (const cv::Point& q : ModelGridPixels(cloth_rgb.size(), cv::countNonZero(mask_in), options)) {
    const bool in = mask_in.at<uint8_t>(q) != 0;
    const bool out = mask_out.at<uint8_t>(q) != 0;
    if (in || out) model.points.push_back(point_at(q.x, q.y, q.x, q.y, in));
  }
  if (options.contour_step_px > 0)
    for (const ContourPair& pair :
         ContourPairs(mask_in, options.contour_step_px, options.contour_offset_px))
      for (const bool in : {true, false}) {
        const cv::Point2d q = in ? pair.inner : pair.outer;
        const int x = std::clamp(static_cast<int>(std::lround(q.x)), 0, cloth_rgb.cols - 1);
        const int y = std::clamp(static_cast<int>(std::lround(q.y)), 0, cloth_rgb.rows - 1);
        model.points.push_back(point_at(q.x, q.y, x, y, in));
      }
  if (model.inner_count() == 0)
    throw InputError("model cloth image", "S_in is smaller than the sampling step: no model points");
  if (images) {
    images->mask_in = mask_in;
    images->mask_out = mask_out;
  }
  return model;
}

cv::Mat DrawModelOverlay(const cv::Mat& cloth_rgb, const PhotoModel& model, const ModelCamera& model_camera) {
  // The model's pixels are those of the undistorted image: draw there.
  cv::Mat overlay = UndistortImage(cloth_rgb, model_camera.camera).image.clone();
  const double sx = model_camera.MmPerPixelX(), sy = model_camera.MmPerPixelY();
  for (const auto& p : model.points) {
    const cv::Point center(static_cast<int>(std::lround(p.x_mm / sx + model.origin_px.x)),
                           static_cast<int>(std::lround(p.y_mm / sy + model.origin_px.y)));
    cv::circle(overlay, center, 1, p.inner ? cv::Scalar(0, 255, 0) : cv::Scalar(255, 0, 0),
               cv::FILLED);
  }
  cv::drawMarker(overlay, cv::Point(static_cast<int>(model.origin_px.x), static_cast<int>(model.origin_px.y)),
                 cv::Scalar(255, 255, 0), cv::MARKER_CROSS, 15, 2);
  return overlay;
}

Json ModelToJson(const PhotoModel& model) {
  Json points = Json::array();
  for (const auto& p : model.points) {
    Json hue = std::isfinite(p.hue_deg) ? Json(std::round(p.hue_deg * 10.0) / 10.0) : Json(nullptr);
    points.push_back({{"x_mm", std::round(p.x_mm * 1000.0) / 1000.0},
                      {"y_mm", std::round(p.y_mm * 1000.0) / 1000.0},
                      {"hue_deg", hue},
                      {"in", p.inner},
                      {"value", std::isfinite(p.value) ? Json(std::round(p.value * 1000.0) / 1000.0) : Json(nullptr)},
                      {"chroma", std::isfinite(p.chroma) ? Json(std::round(p.chroma * 1000.0) / 1000.0) : Json(nullptr)}});
    if (p.achromatic) points.back()["achromatic"] = true;
  }
  return Json{
      {"format", "photomodel.model"},
      {"version", 1},
      {"background_hue_deg", model.background_hue_deg},
      {"mm_per_px", model.mm_per_px},
      {"background_value",
       std::isfinite(model.background_value) ? Json(model.background_value) : Json(nullptr)},
      {"origin_px", std::isfinite(model.origin_px.x)
                        ? Json::array({model.origin_px.x, model.origin_px.y})
                        : Json(nullptr)},
      {"inner_count", model.inner_count()},
      {"outer_count", model.outer_count()},
      {"options", ModelOptionsToJson(model.options)},
      {"points", points}};
}

PhotoModel ModelFromJson(const Json& json, const std::string& source) {
  const JsonReader r(json, source);
  r.RejectUnknownKeys({"format", "version", "background_hue_deg", "mm_per_px", "background_value",
                       "origin_px", "inner_count", "outer_count", "options", "points", "comment"});
  if (r.String("format", "photomodel.model") != "photomodel.model")
    r.Fail("format", "expected \"photomodel.model\"");
  r.IntegerIn("version", 1, 1, 1);
  PhotoModel model;
  model.background_hue_deg = r.NumberIn("background_hue_deg", 0, 360);
  model.mm_per_px = r.NumberIn("mm_per_px", 1e-9, NAN);
  if (r.Has("background_value")) model.background_value = r.NumberIn("background_value", 0, 1);
  if (r.Has("origin_px")) {
    const std::vector<double> origin = r.NumberArray("origin_px", 2);  // [u, v]
    model.origin_px = {origin[0], origin[1]};
  }
  if (r.Has("options")) model.options = ModelOptionsFromJson(r.Child("options"));
  if (!r.Has("points")) r.Fail("points", "missing required field");
  const JsonReader points(json["points"], source, "points");
  const size_t n = points.ArraySize();
  model.points.reserve(n);
  for (size_t i = 0; i < n; ++i) {
    const JsonReader e = points.Element(i);
    e.RejectUnknownKeys({"x_mm", "y_mm", "hue_deg", "in", "value", "chroma", "achromatic"});
    ModelPoint p;
    p.x_mm = static_cast<float>(e.Number("x_mm"));
    p.y_mm = static_cast<float>(e.Number("y_mm"));
    p.hue_deg = e.Has("hue_deg") ? static_cast<float>(e.NumberIn("hue_deg", 0, 360)) : NAN;
    p.inner = e.Bool("in");
    auto fraction = [&](const char* key) {
      return e.Has(key) ? static_cast<float>(e.NumberIn(key, 0, 1)) : NAN;
    };
    p.value = fraction("value");
    p.chroma = fraction("chroma");
    p.achromatic = e.Bool("achromatic", false);
    if (p.achromatic && (!p.inner || !std::isfinite(p.value)))
      e.Fail("achromatic", "an achromatic point must be in S_in and have a value");
    model.points.push_back(p);
  }
  model.Validate(source);
  return model;
}

PhotoModel LoadModel(const std::string& path) { return ModelFromJson(ReadJsonFile(path, InputKind::kModel), path); }

void SaveModel(const PhotoModel& model, const std::string& path) {
  WriteJsonFile(path, ModelToJson(model));
}

}  // namespace photomodel
