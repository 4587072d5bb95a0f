// How a run's frames become BOP ids (reports/README.md, "BOP export"):
//   obj_id   = 1-based index of the cloth in natural order ("No.2" before "No.10");
//   scene_id = 1-based index of the (light source, lux) condition, light sources sorted, lux
//              ascending, conditions without trials left out;
//   im_id    = 0-based index of the frame in its scene, frames ordered by cloth (natural order)
//              then frame repeat.
// One frame (cloth, light source, lux, repeat) is one BOP image (the left image of the stereo
// pair) showing one object; all settings and trials of a frame are estimates in that image.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/batch/trial_record.h"

namespace photomodel {

struct BopScene {
  int scene_id = 0;
  std::string light_source;
  double lux = 0;
};

struct BopImage {
  int scene_id = 0;
  int im_id = 0;
  int obj_id = 0;
  std::string cloth, light_source;
  double lux = 0;
  int repeat = 0;
  std::optional<Pose> ground_truth;       // hand_from_model, from the frame's first record with one
  std::vector<const TrialRecord*> trials;  // every record of this frame, all settings, file order
};

struct BopLayout {
  std::vector<std::string> cloths;  // cloths[obj_id - 1]
  std::vector<BopScene> scenes;     // scenes[scene_id - 1]
  std::vector<BopImage> images;     // by scene_id, then im_id
};

// The layout of `trials` (pointers into it stay valid while it lives).
BopLayout MakeBopLayout(const std::vector<TrialRecord>& trials);

// "scene_id,im_id,obj_id,cloth,light_source,lux,repeat,ground_truth": the mapping, one image a line.
std::string BopFramesCsv(const BopLayout& layout);

}  // namespace photomodel
