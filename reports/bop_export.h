// Export of a run directory as a BOP dataset with results, for bop_toolkit's pose evaluation
// (MSSD, MSPD; https://bop.felk.cvut.cz). Layout under OUT (reports/README.md, "BOP export"):
//   OUT/<dataset>/camera.json                  the left camera (fx, fy, cx, cy, width, height)
//   OUT/<dataset>/dataset_params.json          obj_ids, symmetric_obj_ids, scene_ids, im_size: what
//                                              the toolkit's dataset_params.py must list for <dataset>
//   OUT/<dataset>/test_targets_bop19.json      one target per image with a ground truth
//   OUT/<dataset>/frames.csv                   the id mapping (reports/bop_layout.h)
//   OUT/<dataset>/models/, models_eval/        obj_XXXXXX.ply and models_info.json (bop_models.h)
//   OUT/<dataset>/test/<scene_id:06d>/scene_camera.json, scene_gt.json, scene_gt_info.json
//   OUT/results/<METHOD>_<dataset>-test.csv    the estimates (bop_results.h)
//   OUT/result_files.csv                       file, setting, trial ("best" or k), estimates
// The world frame of scene_camera.json is the hand: cam_R_w2c, cam_t_w2c = camera_from_hand of the
// rig's left camera, and cam_K its K (the pinhole model of the undistorted image).
#pragma once

#include <string>
#include <vector>

#include "reports/run_reader.h"

namespace photomodel {

struct BopExportSummary {
  std::string dataset;
  std::string dataset_dir, results_dir;
  std::vector<std::string> result_files;  // written, in order
  std::vector<std::string> empty_files;   // not written: no estimate (the toolkit refuses them)
  int images = 0;
  int images_with_truth = 0;
};

// The dataset name for a run without --dataset: its experiment name's letters and digits.
std::string BopDatasetNameOf(const RunData& run);

// Writes the export. Throws InputError when the run has no rig.json, no trials, or lacks the
// models/<cloth>.json of a cloth its trials name; or when `dataset` is not a BOP dataset name.
// Result files of an earlier export (results/photomodel-*.csv) are removed first, so a re-export
// with fewer trials leaves no stale file.
BopExportSummary ExportBop(const RunData& run, const std::string& out_dir,
                           const std::string& dataset);

}  // namespace photomodel
