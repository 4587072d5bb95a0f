// A contact sheet: the left image of every (cloth, condition) of a source as a labelled grid
// (rows: cloths; columns: conditions), so a reader sees what the simulator (or a dataset) holds.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "engine/frame_source.h"

namespace photomodel {

// RGB CV_8UC3. Repeat 0 of each frame; `tile_width` px per tile (4:3).
cv::Mat MakeContactSheet(FrameSource& source, const std::vector<std::string>& cloths,
                         const std::vector<Condition>& conditions, int tile_width = 200);

}  // namespace photomodel
