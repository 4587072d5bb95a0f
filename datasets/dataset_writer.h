// Writes any FrameSource as a dataset directory (datasets/dataset_manifest.h): rig, model camera,
// the model images under `model_conditions` for every cloth, every frame of `keys`, manifest last.
// Images are 8-bit RGB PNG. No timestamps are written, so the same source gives the same bytes.
#pragma once

#include <string>
#include <vector>

#include "datasets/dataset_manifest.h"
#include "engine/frame_source.h"

namespace photomodel {

struct DatasetWriteOptions {
  std::string description;
  Json generator = Json::object();
  std::vector<Condition> model_conditions;  // required: at least one
  bool progress = false;                    // print a line per cloth to stderr
};

DatasetManifest WriteDataset(FrameSource& source, const std::vector<FrameKey>& keys,
                             const std::string& dir, const DatasetWriteOptions& options);

}  // namespace photomodel
