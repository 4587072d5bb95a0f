// BOP object models of the cloths: models/obj_<obj_id:06d>.ply (ASCII PLY, vertices only: the
// photo-model's S_in points, mm, z = 0 on the cloth plane) and models/models_info.json (per obj_id:
// diameter, min_x/y/z and size_x/y/z of the points' box, and symmetries_discrete: each declared turn
// of the cloth about its own z axis as a 4x4 row-major matrix [R t; 0 0 0 1] with t in mm, here 0
// as the turn is about the model origin, exactly the turn the report's MSSD and MSPD apply).
#pragma once

#include <string>
#include <vector>

#include "engine/batch/trial_record.h"
#include "reports/model_pose_errors.h"

namespace photomodel {

// The PLY text of the object's points; the values are the model's float coordinates, written in
// shortest round-trip form, so a reader gets exactly the points the report uses.
std::string BopPlyText(const ObjectModel& object);

// The symmetric turns (degrees) the trials of `cloth` declare (trial field symmetries_deg), each
// in (0, 360), sorted, without the identity, and the centre they turn about (symmetry_centre_mm).
// Throws InputError when two of its trials declare different sets or centres: models_info.json
// holds one set per object.
ClothSymmetry DeclaredSymmetries(const std::vector<TrialRecord>& trials, const std::string& cloth);

// The turn by `angle_deg` about the model's z through `centre_mm` as BOP's row-major 4x4 (16
// numbers): R = Rz(angle), t = c - R c, the transformation engine/truth_frame.h TurnedTruth applies.
std::vector<double> BopSymmetryMatrix(double angle_deg, const Eigen::Vector2d& centre_mm);

// One models_info.json entry.
OrderedJson BopModelInfo(const ObjectModel& object, const ClothSymmetry& symmetry);

}  // namespace photomodel
