// The paper's GA (Sect. 3.5): a binary chromosome of 6 genes x 12 bits decoded into the search
// space, 60 individuals. The paper does not give selection, crossover, mutation, elitism or the
// stop rule; they are options here, with defaults chosen by measurement (docs/ga.md).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/optim/optimizer.h"

namespace photomodel {

enum class Selection { kTournament, kRoulette, kTruncation };
enum class Crossover { kUniform, kOnePoint, kTwoPoint, kGeneWise };
std::string ToString(Selection s);
std::string ToString(Crossover c);
Selection SelectionFromString(const std::string& name, const std::string& where);
Crossover CrossoverFromString(const std::string& name, const std::string& where);

struct GaOptions {
  int population = 60;             // paper: 60 individuals
  int bits_per_gene = 12;          // paper: 12 bits per variable, 6 variables
  bool gray_code = true;           // Gray-coded genes (the paper says only "12 bits"; see docs/ga.md)
  Selection selection = Selection::kTournament;
  int tournament_size = 3;
  double truncation_fraction = 0.3;   // kTruncation: parents drawn from the best fraction
  Crossover crossover = Crossover::kUniform;
  double crossover_rate = 0.8;     // probability a pair is recombined
  double mutation_rate = 0.05;     // per-bit flip probability (about 3.6 bits per 72-bit child; docs/ga.md)
  int elite_count = 2;             // best individuals copied unchanged
  double immigrant_fraction = 0.1; // fraction of each generation replaced by random individuals
  int max_generations = 200;
  int stall_generations = 60;      // stop when the best has not improved for this many (0: never)
  double stall_tolerance = 1e-9;
  double target_fitness = 1e300;   // stop when reached (default: never)
  int64_t max_evaluations = 0;     // 0: unlimited
  void Validate(const std::string& where) const;
};
Json GaOptionsToJson(const GaOptions& options);
GaOptions GaOptionsFromJson(const JsonReader& reader);

class GeneticAlgorithm : public Optimizer {
 public:
  explicit GeneticAlgorithm(GaOptions options = {});
  std::string Name() const override { return "ga"; }
  OptimizerSummary Maximize(const Objective& objective, const SearchSpace& space, uint64_t seed,
                            const GenerationCallback& callback = {}) override;
  Json SettingsJson() const override;

  // Decoding, exposed for tests: gene value (0 .. 2^bits - 1) -> coordinate in [lo, hi].
  static double DecodeGene(uint32_t gene, int bits, bool gray, double lo, double hi);

  // Tracking mode: seed the next Maximize with these poses (encoded to the nearest genes).
  void SetInitialPoses(std::vector<Pose> poses) { initial_poses_ = std::move(poses); }
  const std::vector<Pose>& FinalPopulation() const { return final_population_; }

 private:
  GaOptions options_;
  std::vector<Pose> initial_poses_;
  std::vector<Pose> final_population_;
};

}  // namespace photomodel
