#include "datasets/image_io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "engine/error.h"

namespace photomodel {
namespace {

std::filesystem::path TempPath(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("photomodel_io_" + name);
}

std::string ErrorOf(const std::string& path) {
  try {
    ReadImageRgb8(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ImageIoTest, PngRoundTripsEightAndSixteenBit) {
  cv::Mat rgb(37, 53, CV_8UC3);
  cv::randu(rgb, 0, 256);
  const auto p8 = TempPath("rgb8.png");
  WriteImage(p8.string(), rgb);
  const cv::Mat back = ReadImageRgb8(p8.string());
  ASSERT_EQ(back.size(), rgb.size());
  EXPECT_EQ(cv::norm(back, rgb, cv::NORM_INF), 0);

  cv::Mat rgb16;
  rgb.convertTo(rgb16, CV_16U, 257.0);
  const auto p16 = TempPath("rgb16.tif");
  WriteImage(p16.string(), rgb16);
  EXPECT_EQ(ReadImageRaw(p16.string()).depth(), CV_16U);
  EXPECT_EQ(cv::norm(ReadImageRgb8(p16.string()), rgb, cv::NORM_INF), 0);
}

TEST(ImageIoTest, GreyImagesBecomeRgb) {
  cv::Mat grey(10, 12, CV_8UC1, cv::Scalar(77));
  const auto p = TempPath("grey.png");
  WriteImage(p.string(), grey);
  const cv::Mat rgb = ReadImageRgb8(p.string());
  EXPECT_EQ(rgb.type(), CV_8UC3);
  EXPECT_EQ(rgb.at<cv::Vec3b>(3, 4), cv::Vec3b(77, 77, 77));
}

TEST(ImageIoTest, MissingEmptyCorruptAndTruncatedFilesGiveClearErrors) {
  EXPECT_NE(ErrorOf("/nonexistent/x.png").find("not found"), std::string::npos);
  const auto empty = TempPath("empty.png");
  std::ofstream(empty).close();
  EXPECT_NE(ErrorOf(empty.string()).find("empty"), std::string::npos);
  const auto corrupt = TempPath("corrupt.png");
  std::ofstream(corrupt) << "this is not an image at all";
  EXPECT_NE(ErrorOf(corrupt.string()).find(corrupt.string()), std::string::npos);
  // A PNG cut in half.
  cv::Mat rgb(200, 200, CV_8UC3);
  cv::randu(rgb, 0, 256);
  const auto whole = TempPath("whole.png");
  WriteImage(whole.string(), rgb);
  const auto size = std::filesystem::file_size(whole);
  const auto truncated = TempPath("truncated.png");
  std::filesystem::copy_file(whole, truncated, std::filesystem::copy_options::overwrite_existing);
  std::filesystem::resize_file(truncated, size / 2);
  EXPECT_NE(ErrorOf(truncated.string()).find(truncated.string()), std::string::npos);
}

}  // namespace
}  // namespace photomodel
