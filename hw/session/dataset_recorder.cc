#include "hw/session/dataset_recorder.h"

#include <algorithm>
#include <filesystem>

#include "datasets/image_io.h"
#include "engine/error.h"

namespace photomodel {
namespace fs = std::filesystem;

DatasetRecorder::DatasetRecorder(std::string dir, const std::string& description,
                                 const std::string& program, StereoRig rig,
                                 ModelCamera model_camera)
    : dir_(std::move(dir)), rig_(std::move(rig)), model_camera_(std::move(model_camera)) {
  const fs::path manifest_path = fs::path(dir_) / "manifest.json";
  if (fs::exists(manifest_path)) {
    std::vector<std::string> problems;
    manifest_ =
        ManifestFromJson(ReadJsonFile(manifest_path.string(), InputKind::kManifest), manifest_path.string(), &problems);
    if (!problems.empty()) {
      throw InputError(manifest_path.string(), "cannot continue this dataset: " + problems.front());
    }
    continued_ = true;
  } else {
    manifest_.description = description;
    manifest_.generator = {{"program", program}};
  }
}

const FrameEntry* DatasetRecorder::FindFrame(const FrameKey& key) const {
  const auto it = std::find_if(manifest_.frames.begin(), manifest_.frames.end(),
                               [&](const FrameEntry& f) { return f.key == key; });
  return it == manifest_.frames.end() ? nullptr : &*it;
}

const ModelImageEntry* DatasetRecorder::FindModelImages(const std::string& cloth_id,
                                                        const Condition& condition) const {
  const auto it = std::find_if(
      manifest_.model_images.begin(), manifest_.model_images.end(),
      [&](const ModelImageEntry& e) { return e.cloth_id == cloth_id && e.condition == condition; });
  return it == manifest_.model_images.end() ? nullptr : &*it;
}

void DatasetRecorder::AddCloth(const std::string& cloth_id) {
  if (std::find(manifest_.cloths.begin(), manifest_.cloths.end(), cloth_id) ==
      manifest_.cloths.end())
    manifest_.cloths.push_back(cloth_id);
}

void DatasetRecorder::RecordModelImages(const std::string& cloth_id, const Condition& condition,
                                        const ModelImagePair& images) {
  ModelImageEntry e{cloth_id, condition, ModelImagePath(cloth_id, condition, "background"),
                    ModelImagePath(cloth_id, condition, "cloth")};
  WriteImageFile(e.background, images.background_rgb);
  WriteImageFile(e.cloth, images.cloth_rgb);
  manifest_.model_images.push_back(e);
  AddCloth(cloth_id);
  Save();
}

void DatasetRecorder::RecordFrame(FrameEntry entry, const cv::Mat& left_rgb,
                                  const cv::Mat& right_rgb) {
  entry.left = FrameImagePath(entry.key, "left");
  entry.right = FrameImagePath(entry.key, "right");
  WriteImageFile(entry.left, left_rgb);
  WriteImageFile(entry.right, right_rgb);
  manifest_.frames.push_back(std::move(entry));
  AddCloth(manifest_.frames.back().key.cloth_id);
  Save();
}

void DatasetRecorder::Save() {
  EnsureFolder();
  WriteJsonFile((fs::path(dir_) / "manifest.json").string(), ManifestToJson(manifest_));
}

void DatasetRecorder::EnsureFolder() {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) throw InputError(dir_, "cannot create the dataset folder: " + ec.message());
  if (!calibrations_written_) {
    SaveRig(rig_, (fs::path(dir_) / manifest_.rig).string());
    SaveModelCamera(model_camera_, (fs::path(dir_) / manifest_.model_camera).string());
    calibrations_written_ = true;
  }
}

StereoFrame DatasetRecorder::ReadFrame(const FrameEntry& entry) const {
  StereoFrame frame;
  frame.left_rgb = ReadImageRgb8((fs::path(dir_) / entry.left).string());
  frame.right_rgb = ReadImageRgb8((fs::path(dir_) / entry.right).string());
  frame.meta.key = entry.key;
  frame.meta.ground_truth = entry.ground_truth;
  frame.meta.measured_lux = entry.measured_lux;
  frame.meta.extra = entry.meta;
  return frame;
}

ModelImagePair DatasetRecorder::ReadModelImages(const ModelImageEntry& entry) const {
  return {ReadImageRgb8((fs::path(dir_) / entry.background).string()),
          ReadImageRgb8((fs::path(dir_) / entry.cloth).string())};
}

void DatasetRecorder::WriteImageFile(const std::string& relative, const cv::Mat& image) {
  EnsureFolder();
  const fs::path path = fs::path(dir_) / relative;
  fs::create_directories(path.parent_path());
  WriteImage(path.string(), image);
}

}  // namespace photomodel
