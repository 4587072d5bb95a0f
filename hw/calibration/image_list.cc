#include "hw/calibration/image_list.h"

#include <glob.h>

#include <algorithm>
#include <filesystem>
#include <opencv2/core.hpp>

#include "engine/error.h"

namespace photomodel {

std::vector<std::string> ExpandGlob(const std::string& pattern, const std::string& where) {
  glob_t matches{};
  const int rc = glob(pattern.c_str(), 0, nullptr, &matches);
  std::vector<std::string> paths;
  if (rc == 0) {
    for (size_t i = 0; i < matches.gl_pathc; ++i) paths.emplace_back(matches.gl_pathv[i]);
  }
  globfree(&matches);
  if (paths.empty()) {
    throw InputError(where, "pattern \"" + pattern + "\" matches no file");
  }
  std::sort(paths.begin(), paths.end());
  return paths;
}

std::vector<StereoImagePaths> PairsFromGlobs(const std::string& left_pattern,
                                             const std::string& right_pattern) {
  const auto left = ExpandGlob(left_pattern, "--left");
  const auto right = ExpandGlob(right_pattern, "--right");
  if (left.size() != right.size()) {
    throw InputError("--left/--right", "the patterns match " + std::to_string(left.size()) +
                                           " and " + std::to_string(right.size()) +
                                           " files, expected the same number (one per pair)");
  }
  std::vector<StereoImagePaths> pairs;
  for (size_t i = 0; i < left.size(); ++i) pairs.push_back({left[i], right[i]});
  return pairs;
}

std::vector<StereoImagePaths> PairsFromImageList(const std::string& path) {
  if (!std::filesystem::exists(path)) throw InputError(path, "image list file not found");
  cv::FileStorage storage;
  try {
    storage.open(path, cv::FileStorage::READ);
  } catch (const cv::Exception& e) {
    throw InputError(path, std::string("cannot parse as an OpenCV XML/YAML file: ") + e.what());
  }
  if (!storage.isOpened()) throw InputError(path, "cannot open as an OpenCV XML/YAML file");
  const cv::FileNode list = storage["imagelist"];
  if (list.empty() || list.type() != cv::FileNode::SEQ) {
    throw InputError(path, "imagelist: expected a sequence of image file names");
  }
  std::vector<std::string> names;
  for (const auto& node : list) {
    if (!node.isString()) throw InputError(path, "imagelist: expected only file names (strings)");
    names.push_back(static_cast<std::string>(node));
  }
  if (names.empty() || names.size() % 2 != 0) {
    throw InputError(path,
                     "imagelist: expected an even, non-zero number of names (left, right "
                     "alternating), found " +
                         std::to_string(names.size()));
  }
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  auto resolve = [&](const std::string& name) {
    const std::filesystem::path p(name);
    return (p.is_absolute() ? p : folder / p).string();
  };
  std::vector<StereoImagePaths> pairs;
  for (size_t i = 0; i < names.size(); i += 2) {
    pairs.push_back({resolve(names[i]), resolve(names[i + 1])});
  }
  return pairs;
}

}  // namespace photomodel
