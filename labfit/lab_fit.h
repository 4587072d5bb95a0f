// Fitting a simulated lab to a measured fitness table (issue 15 item 6, docs/lab_fit.md): CMA-ES
// over at most 6 physical parameters (labfit/fit_parameters.h), minimising the RMS distance (plain
// or cloth-centred, labfit/table_distance.h) between the simulator's F (labfit/lab_evaluator.h)
// and the measured table on the fit cells; the held-out cells are predicted by the fitted lab and scored, and the paper's claims
// C1-C4 are evaluated on the prediction.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "labfit/cell_split.h"
#include "labfit/cmaes_search.h"
#include "labfit/fit_parameters.h"
#include "labfit/lab_evaluator.h"
#include "labfit/measured_table.h"
#include "labfit/table_distance.h"
#include "reports/claims.h"

namespace photomodel {

struct LabFitInput {
  FitParameterSet parameters;
  // The --base simulate object; the parameter set's "simulate" is merged over it (objects key by
  // key, datasets/simulation_preset.h MergeJsonObjects).
  Json base = Json::object();
  std::string base_source;     // where `base` came from ("" : the plain clean lab, {})
  MeasuredTable table;
  CellSplit split;
  LabEvaluationOptions evaluation;
  DistanceKind distance = DistanceKind::kPlain;  // which RMS is minimised (--distance)
  CmaesSearchOptions search;
  double recognition_threshold = 0.3;  // for C1 (the paper's)
  std::FILE* progress = nullptr;       // progress lines (stderr); null: silent
  bool progress_terminal = false;      // a live line instead of periodic log lines
};

struct LabFitResult {
  Json start;                      // the simulate object the fit starts from (base + the set's)
  std::string start_preset;        // the preset it was spelled out from, if any
  Json fitted;                     // start with the fitted values written in
  std::vector<Json> fitted_values; // one per parameter
  std::vector<double> fitted_unit; // their unit-cube coordinates
  FitnessGrid fit_cells, held_out_cells;  // the measured table, split
  FitnessGrid start_prediction, fitted_prediction;  // every cell, by the start and the fitted lab
  TableDistance start_fit, start_held_out, fit, held_out, all;
  // The per-cloth offsets of the cloth-centred distance, estimated on the fit cells of each lab.
  ClothOffsets start_offsets, offsets;
  std::vector<ClaimResult> claims_measured, claims_held_out, claims_predicted;
  CmaesSearchResult search;
  int64_t labs_simulated = 0;  // distinct settings simulated (a choice parameter repeats some)
  // Cloths whose photo-model the lab could not make (their F counted 0; lab_evaluator.h).
  std::vector<std::string> start_without_model, fitted_without_model;
  int64_t labs_without_a_model = 0;  // simulated labs in the search that lost at least one cloth
  double cpu_seconds = 0, wall_seconds = 0;
};

// What a fit will do, checked before anything is simulated: InputError on a bad split, start
// settings or a parameter the simulator refuses.
struct LabFitPlan {
  Json start;     // `base` with the parameter set's "simulate" merged over it, a preset spelled out
  std::string start_preset;  // the preset the start named, if any
  Json resolved;  // the start with every default spelled out (SimulationSettingsToJson)
  SplitCells split;
  int64_t evaluations = 0;  // CMA-ES evaluations (population x (generations + 1))
  size_t frames = 0;        // frames rendered at most: the start and fitted labs on every cell,
                            // each evaluation on the fit cells, x repeats
};
LabFitPlan PlanLabFit(const LabFitInput& input);
std::string DescribePlan(const LabFitInput& input, const LabFitPlan& plan);

LabFitResult FitLab(const LabFitInput& input);

// What the fit minimises, in words: the distance (DistanceKindText) of the objective's cell values
// (ObjectiveText) to the measured best fitness.
std::string FitObjectiveText(const LabFitInput& input);

// One lab scored without a search (`photomodel fit-lab --evaluate`): the --base settings (a
// preset named there spelled out; the parameter set is not used) on every cell of the table.
struct LabScore {
  Json lab;
  std::string preset;
  FitnessGrid prediction;
  std::vector<std::string> without_model;
  TableDistance fit, held_out, all;  // on the split's fit cells, held-out cells, all cells
  ClothOffsets offsets;              // estimated on the fit cells
  std::vector<ClaimResult> claims_predicted, claims_measured;
  double cpu_seconds = 0;
};
LabScore ScoreLab(const LabFitInput& input);

}  // namespace photomodel
