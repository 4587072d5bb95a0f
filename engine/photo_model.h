// The photo-model (paper Sect. 3.2): points on the cloth plane with their hue, made from the fixed
// model camera's background image and cloth image. S_in: pixels whose hue differs from the
// background's circular-mean hue; S_out: a band enveloping S_in. Point coordinates are in mm on the
// cloth plane (z = 0), origin at the centroid of S_in, x and y along the model image's axes.
// The JSON format is documented in docs/formats.md ("Model JSON").
#pragma once

#include <opencv2/core.hpp>

#include <cmath>

#include <string>
#include <vector>

#include "engine/camera.h"
#include "engine/hue.h"

namespace photomodel {

// The model camera: fixed above the table, optical axis perpendicular to it.
struct ModelCamera {
  PinholeCamera camera;
  double distance_to_table_mm = 685.0;
  double MmPerPixelX() const { return distance_to_table_mm / camera.fx; }
  double MmPerPixelY() const { return distance_to_table_mm / camera.fy; }
  void Validate(const std::string& where) const;
};
Json ModelCameraToJson(const ModelCamera& model_camera);
ModelCamera ModelCameraFromJson(const Json& json, const std::string& source);
ModelCamera LoadModelCamera(const std::string& path);
void SaveModelCamera(const ModelCamera& model_camera, const std::string& path);

// How the model treats cloth pixels whose hue means little (black, grey, white: docs/fitness.md,
// "Achromatic points").
enum class AchromaticPoints {
  kHue,    // the paper's: a pixel joins S_in by its hue alone, and every point votes by its hue
  kValue,  // a pixel below `min_chroma` is achromatic: it joins S_in (a coloured sheet has no such
           // pixels), and its point votes by its HSV value instead of its hue
};
std::string ToString(AchromaticPoints a);
AchromaticPoints AchromaticPointsFromString(const std::string& name, const std::string& where);

struct ModelOptions {
  // A cloth pixel joins S_in when its hue differs from the background mean by more than this,
  // on `hue_scale` (the paper's Eq. (3) calls hues within 30 "similar to the background").
  double background_threshold = 30.0;
  HueScale hue_scale = HueScale::kDegrees360;
  HueOptions hue;
  int sampling_step_px = 6;        // grid step of model points in the model image
  // Not the paper's (docs/fitness.md, "The model grid"): each grid point at a fixed pseudo-random
  // pixel of its cell instead of the cell's centre (stratified sampling; `grid_seed` picks the
  // draw), and, with grid_points > 0, the cell's side chosen so that about this many points fall
  // on S_in (sampling_step_px is then not used). false and 0: the paper's regular grid.
  bool stratified_grid = false;
  int grid_seed = 0;
  int grid_points = 0;
  int open_radius_px = 2;          // morphological opening of S_in: removes noise specks
  bool keep_largest_region = true; // drop S_in pixels outside the largest connected region
  int outer_gap_px = 6;            // S_out starts this far outside S_in's edge...
  int outer_width_px = 12;         // ...and is this wide
  AchromaticPoints achromatic_points = AchromaticPoints::kHue;
  // With kValue: the chroma (max - min of R, G, B, as a fraction of full scale) below which a
  // pixel's hue is taken as unreliable, in the model image and in the frames (docs/fitness.md).
  double min_chroma = 0.1;
  // Not the paper's: > 0 adds, every this many pixels along S_in's outline, an S_in point
  // `contour_offset_px` inside the edge and an S_out point as far outside it
  // (engine/model_contour.h; docs/fitness.md, "Contour points"). 0: the grid alone.
  int contour_step_px = 0;
  double contour_offset_px = 1.5;
  void Validate(const std::string& where) const;
};
Json ModelOptionsToJson(const ModelOptions& options);
ModelOptions ModelOptionsFromJson(const JsonReader& reader);

struct ModelPoint {
  float x_mm = 0;
  float y_mm = 0;
  float hue_deg = 0;  // hue of the model image at this point (NaN for achromatic, when marked)
  bool inner = true;  // true: S_in; false: S_out
  // The model image's HSV value and chroma here (0-1; NaN in models made before they were kept).
  float value = NAN, chroma = NAN;
  // An achromatic S_in point (AchromaticPoints::kValue, chroma below min_chroma): it votes by its
  // value, not its hue.
  bool achromatic = false;
};

struct PhotoModel {
  std::vector<ModelPoint> points;
  double background_hue_deg = 0;  // circular mean hue of the background image
  double mm_per_px = 1;           // model-camera scale on the table (mean of x and y)
  // Median HSV value (0-1) of the sheet in the cloth image (engine/sheet_value.h), which achromatic
  // points' values are relative to (NaN in older models, or with too little sheet in view).
  double background_value = NAN;
  // S_in's centroid in the (undistorted) model image, the model's origin: where a simulated ground
  // truth is moved from (engine/truth_frame.h). NaN in models made before it was kept.
  cv::Point2d origin_px{NAN, NAN};
  ModelOptions options;           // how it was made
  int inner_count() const;
  int outer_count() const;
  // Throws InputError if the model cannot be used (no inner points, non-finite values).
  void Validate(const std::string& where) const;
};

struct ModelImages {  // the origin is PhotoModel::origin_px
  cv::Mat mask_in;    // CV_8U, 255 on S_in
  cv::Mat mask_out;   // CV_8U, 255 on S_out
};

// Builds the model. `background_rgb` and `cloth_rgb` are CV_8UC3 RGB images from the model camera,
// of its size. Throws InputError on mismatched images or when no cloth is found.
PhotoModel BuildPhotoModel(const cv::Mat& background_rgb, const cv::Mat& cloth_rgb,
                           const ModelCamera& model_camera, const ModelOptions& options,
                           ModelImages* images = nullptr);

// The cloth image with S_in points in green and S_out points in red, for people.
cv::Mat DrawModelOverlay(const cv::Mat& cloth_rgb, const PhotoModel& model, const ModelCamera& model_camera);

Json ModelToJson(const PhotoModel& model);
PhotoModel ModelFromJson(const Json& json, const std::string& source);
PhotoModel LoadModel(const std::string& path);
void SaveModel(const PhotoModel& model, const std::string& path);

}  // namespace photomodel
