// Lists of stereo calibration images: two shell globs (--left, --right) or an OpenCV image-list
// file (the <imagelist> of OpenCV's stereo_calib.xml: left and right names alternating).
#pragma once

#include <string>
#include <vector>

namespace photomodel {

struct StereoImagePaths {
  std::string left;
  std::string right;
};

// Expands a glob pattern (glob(3)) into sorted paths; throws InputError naming `where` if nothing
// matches.
std::vector<std::string> ExpandGlob(const std::string& pattern, const std::string& where);

// Pairs the sorted matches of two globs in order; throws InputError if the counts differ.
std::vector<StereoImagePaths> PairsFromGlobs(const std::string& left_pattern,
                                             const std::string& right_pattern);

// Reads an OpenCV FileStorage (XML/YAML) with a sequence node `imagelist` of file names,
// alternating left, right. Relative names are resolved against the list file's folder.
std::vector<StereoImagePaths> PairsFromImageList(const std::string& path);

}  // namespace photomodel
