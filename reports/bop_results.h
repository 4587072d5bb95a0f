// BOP results files (bop_toolkit: inout.load_bop_results / check_bop_results; the BOP Challenge
// format "scene_id,im_id,obj_id,score,R,t,time", R row-major, t in mm, time in seconds).
// Per setting, one file with the best trial of each frame and one file per trial index; in every
// file each (image, object) has at most one estimate, so each image's time is its only estimate's.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/pose.h"
#include "reports/bop_layout.h"

namespace photomodel {

struct BopEstimate {
  int scene_id = 0, im_id = 0, obj_id = 0;
  double score = 0;                  // the trial's fitness F
  RigidTransform camera_from_model;  // left camera: camera_from_hand * best pose
  double seconds = 0;
};

struct BopResultFile {
  std::string name;              // METHOD_DATASET-test.csv (reports/bop_names.h)
  std::string setting;
  std::optional<int> trial;      // absent: the best trial of each frame
  std::vector<BopEstimate> estimates;
};

// For every setting (file order): the best-trial file, then one file per trial index (ascending).
// Best trial = the highest fitness among the frame's trials of that setting with an estimate
// (ties: lowest trial index); its time = the wall seconds of all of the frame's trials of that
// setting, as the best of them is known only after all ran. A trial's own file takes its wall
// seconds. Trials without an estimate (termination "no_estimate") or with a non-finite fitness
// or pose give no row. A file may come out empty (the caller does not write it).
std::vector<BopResultFile> MakeBopResults(const BopLayout& layout,
                                          const std::vector<TrialRecord>& trials,
                                          const RigidTransform& camera_from_hand,
                                          const std::string& dataset);

// The CSV text: header, then one line per estimate, numbers in shortest round-trip form.
std::string BopResultsCsv(const std::vector<BopEstimate>& estimates);

}  // namespace photomodel
