#include "engine/model_grid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "engine/error.h"
#include "engine/json_reader.h"
#include "engine/photo_model.h"
#include "engine/synthetic_scene.h"

namespace photomodel {
namespace {

const cv::Size kImage(240, 200);

TEST(ModelGridTest, ThePapersGridIsTheCellCentres) {
  ModelOptions options;  // 6 px, regular
  const std::vector<cv::Point> pixels = ModelGridPixels(kImage, 1000, options);
  ASSERT_EQ(pixels.size(), 40u * 33u);  // 240 / 6 columns; rows at 3, 9, ..., 195 (201 is out)
  for (const cv::Point& p : pixels) {
    EXPECT_EQ(p.x % 6, 3);
    EXPECT_EQ(p.y % 6, 3);
  }
}

TEST(ModelGridTest, AStratifiedGridHasOnePixelInEveryCellAtPhasesThatVary) {
  ModelOptions options;
  options.stratified_grid = true;
  const std::vector<cv::Point> pixels = ModelGridPixels(kImage, 1000, options);
  // 33 whole rows of 40 cells, and the last row's cells (2 of their 6 rows in the image) keep
  // their point when it falls in view: the density stays the same up to the border.
  ASSERT_GT(pixels.size(), 40u * 33u);
  ASSERT_LT(pixels.size(), 40u * 34u);
  std::set<std::pair<int, int>> cells, phases;
  for (const cv::Point& p : pixels) {
    EXPECT_TRUE(cells.insert({p.x / 6, p.y / 6}).second) << "two points in one cell at " << p;
    phases.insert({p.x % 6, p.y % 6});
  }
  // About 1330 draws over 36 phases: a regular grid would have one.
  EXPECT_EQ(phases.size(), 36u);
  // Fixed: the same images, the same points.
  EXPECT_EQ(ModelGridPixels(kImage, 1000, options), pixels);
  options.grid_seed = 1;
  const std::vector<cv::Point> other = ModelGridPixels(kImage, 1000, options);
  ASSERT_GT(other.size(), 40u * 33u);
  int moved = 0;  // over the whole rows (row by row: the first 33 x 40 points)
  for (size_t i = 0; i < 40u * 33u; ++i) moved += pixels[i] != other[i];
  EXPECT_GT(moved, 40 * 33 * 9 / 10);  // 1/36 stay by chance
}

TEST(ModelGridTest, GridPointsSetTheCellForThatManyPointsOnTheArea) {
  ModelOptions options;
  options.grid_points = 500;
  EXPECT_DOUBLE_EQ(ModelGridCellPx(12500, options), 5.0);
  EXPECT_DOUBLE_EQ(ModelGridCellPx(10, options), 1.0);  // never below a pixel
  options.grid_points = 0;
  EXPECT_DOUBLE_EQ(ModelGridCellPx(12500, options), 6.0);
  // On a whole image of 48000 pixels, 700 points asked: cells of 8.28 px, about 700 points.
  options.grid_points = 700;
  options.stratified_grid = true;
  const size_t n = ModelGridPixels(kImage, kImage.area(), options).size();
  EXPECT_GE(n, 680u);
  EXPECT_LE(n, 725u);
}

TEST(ModelGridTest, AModelWithGridPointsHasAboutThatManyInnerPoints) {
  const ModelCamera camera = DefaultModelCamera();
  const ModelImagePair images = RenderIdealModelImages(camera, DemoShirt(), DefaultBackgroundRgb());
  ModelOptions options;
  const PhotoModel paper =
      BuildPhotoModel(images.background_rgb, images.cloth_rgb, camera, options);
  options.stratified_grid = true;
  options.grid_points = 3 * paper.inner_count();
  const PhotoModel dense =
      BuildPhotoModel(images.background_rgb, images.cloth_rgb, camera, options);
  EXPECT_NEAR(dense.inner_count(), options.grid_points, 0.05 * options.grid_points);
  EXPECT_NEAR(dense.outer_count(), 3 * paper.outer_count(), 0.1 * 3 * paper.outer_count());
}

TEST(ModelGridTest, OptionsRoundTripAndBadValuesAreNamed) {
  ModelOptions options;
  options.stratified_grid = true;
  options.grid_seed = 7;
  options.grid_points = 2000;
  const Json written = ModelOptionsToJson(options);
  const ModelOptions back = ModelOptionsFromJson(JsonReader(written, "model options"));
  EXPECT_TRUE(back.stratified_grid);
  EXPECT_EQ(back.grid_seed, 7);
  EXPECT_EQ(back.grid_points, 2000);
  // The paper's options write none of the three, so older resolved specs stay as they were.
  const Json paper = ModelOptionsToJson(ModelOptions{});
  EXPECT_FALSE(paper.contains("stratified_grid") || paper.contains("grid_seed") ||
               paper.contains("grid_points"));
  try {
    const Json bad{{"grid_points", -1}};
    ModelOptionsFromJson(JsonReader(bad, "spec.json"));
    FAIL() << "a negative grid_points was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("grid_points"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace photomodel
