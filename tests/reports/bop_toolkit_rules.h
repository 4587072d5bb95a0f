// The BOP toolkit's acceptance rules and pose-error formulas, re-implemented for the tests from
// the toolkit's documented behaviour (bop_toolkit_lib/inout.py: parse_result_filename,
// load_bop_results, check_bop_results; misc.get_symmetry_transformations; pose_error.mssd, mspd;
// scripts/eval_calc_errors.py and eval_calc_scores.py), independently of reports/, so the export
// is checked against the rules and not against itself.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "engine/json_reader.h"

namespace photomodel::testing {

// inout.parse_result_filename: the base name up to its first '.' is the result name; split at
// '_', part 0 is the method, part 1 is DATASET-SPLIT[-SPLITTYPE] split at '-'. A name without
// part 1 or without a split makes the toolkit fail (it raises); `error` then says why.
struct ParsedResultName {
  std::string error;  // empty: parsed
  std::string result_name, method, dataset, split, ext;
  std::optional<std::string> split_type;
};
ParsedResultName ParseResultFilename(const std::string& path);

struct BopResultRow {
  long scene_id = 0, im_id = 0, obj_id = 0;
  double score = 0;
  Eigen::Matrix3d R;
  Eigen::Vector3d t;
  double time = 0;
};

// inout.load_bop_results (version bop19) and check_bop_results: the first line is skipped when it
// holds the header "scene_id,im_id,obj_id,score,R,t,time"; every other line has 7 comma-separated
// fields: three integers (Python int()), a float score, 9 white-space separated floats (R), 3 (t),
// a float time. The check fails on a load error, on no results, and when two estimates of one
// (scene_id, im_id) have times more than 0.001 s apart.
struct BopCheck {
  bool passed = false;
  std::string message;  // "OK" or why not
  std::vector<BopResultRow> rows;
};
BopCheck CheckBopResults(const std::string& csv_text);

// The largest number of estimates any (scene_id, im_id, obj_id) has in the rows (the BOP Challenge
// expects one per target; with more, the toolkit keeps the top-scored ones).
int MaxEstimatesPerTarget(const std::vector<BopResultRow>& rows);

struct Symmetry {
  Eigen::Matrix3d R;
  Eigen::Vector3d t;
};
// misc.get_symmetry_transformations for discrete symmetries: the identity, then each entry of
// models_info's "symmetries_discrete" read as a row-major 4x4 [R t; 0 1].
std::vector<Symmetry> SymmetryTransformations(const Json& model_info);

// pose_error.mssd: min over symmetries S of max over points x of
// ||(R_e x + t_e) - (R_g S_R x + R_g S_t + t_g)||.
double ToolkitMssd(const Eigen::Matrix3d& Re, const Eigen::Vector3d& te,
                   const Eigen::Matrix3d& Rg, const Eigen::Vector3d& tg,
                   const std::vector<Eigen::Vector3d>& pts, const std::vector<Symmetry>& syms);
// pose_error.mspd: the same with both points projected by K (K (R x + t), divided by its z).
double ToolkitMspd(const Eigen::Matrix3d& Re, const Eigen::Vector3d& te,
                   const Eigen::Matrix3d& Rg, const Eigen::Vector3d& tg, const Eigen::Matrix3d& K,
                   const std::vector<Eigen::Vector3d>& pts, const std::vector<Symmetry>& syms);

// The vertices of an ASCII PLY file (inout.load_ply's reading of x, y, z).
std::vector<Eigen::Vector3d> LoadPlyVertices(const std::string& path);

// A row-major JSON array of 9 (or 3) numbers.
Eigen::Matrix3d Matrix3FromJson(const Json& values);
Eigen::Vector3d Vector3FromJson(const Json& values);

}  // namespace photomodel::testing
