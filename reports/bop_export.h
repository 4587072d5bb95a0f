// Export of trial poses as a BOP results CSV (https://bop.felk.cvut.cz, "scene_id,im_id,obj_id,
// score,R,t,time"), so bop_toolkit can evaluate them.
//
// Mapping (written to bop/ids.csv beside the results): obj_id = 1-based index of the cloth in
// natural order; scene_id = 1-based index of the (light source, lux) condition (light sources
// sorted, lux ascending); im_id = the frame repeat. Every trial is one hypothesis with
// score = fitness. R (row-major, 9 values) and t (mm) are the best pose's hand_from_model: the
// run directory has no rig, so the hand frame stands in for the camera frame (apply
// camera_from_hand to obtain BOP's camera_from_model). time = the trial's wall seconds.
#pragma once

#include <string>
#include <vector>

#include "reports/trial_record.h"

namespace photomodel {

// One CSV for the given trials (e.g. one setting).
std::string BopResultsCsv(const std::vector<const TrialRecord*>& trials,
                          const std::vector<TrialRecord>& all);
// The id mapping of all trials: kind,id,name.
std::string BopIdsCsv(const std::vector<TrialRecord>& all);

}  // namespace photomodel
