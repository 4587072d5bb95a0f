// lab_truth_fitness: the fitness F at the true pose of every simulated frame of a lab, no search.
// Measures what the simulator's physics does to F (datasets/README.md "The lab twin", the
// one-change-at-a-time table) in seconds instead of a GA run's minutes.
//
//   lab_truth_fitness SPEC.json [--set /json/pointer=JSON]... [--cells]
//
// SPEC is a simulation spec or an experiment spec (its dataset.simulate is used; its
// model.reference light/lux, default fluorescent 700 lx, makes each cloth's photo-model once).
// --set overrides one value of the simulate object by JSON pointer (e.g. --set
// /deformation/rms_mm=30, --set '/camera/white_balance/mode="one_push"'). Prints per light the mean
// F, the within-cloth RMS over lux, the mean Spearman rank correlation of F with lux over cloths,
// and the fluorescent - LED mean over matched cells; --cells also every cell (mean over repeats).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "datasets/simulated_frame_source.h"
#include "engine/error.h"
#include "engine/fitness.h"
#include "engine/json_reader.h"
#include "engine/photo_model.h"
#include "engine/prepared_frame.h"
#include "reports/statistics.h"

namespace photomodel {
namespace {

struct Cell {
  std::string cloth, light;
  double lux;
};

int Run(int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]) == "--help") {
    std::cout << "usage: lab_truth_fitness SPEC.json [--set /json/pointer=JSON]... [--cells]\n";
    return argc < 2 ? 2 : 0;
  }
  const std::string spec_path = argv[1];
  Json spec = ReadJsonFile(spec_path);
  Condition reference{"fluorescent", 700.0};
  Json simulate = spec;
  if (spec.contains("dataset")) {
    if (!spec["dataset"].contains("simulate"))
      throw InputError(spec_path, "dataset: expected a \"simulate\" object");
    simulate = spec["dataset"]["simulate"];
    if (spec.contains("model") && spec["model"].contains("reference")) {
      reference.light_source = spec["model"]["reference"].value("light_source", "fluorescent");
      reference.lux = spec["model"]["reference"].value("lux", 700.0);
    }
  }
  bool cells = false;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--cells") {
      cells = true;
    } else if (a == "--set" && i + 1 < argc) {
      const std::string set = argv[++i];
      const size_t eq = set.find('=');
      if (eq == std::string::npos || set.empty() || set[0] != '/')
        throw InputError("--set", "expected /json/pointer=JSON, got \"" + set + "\"");
      simulate[Json::json_pointer(set.substr(0, eq))] =
          ParseJsonText(set.substr(eq + 1), "--set " + set.substr(0, eq));
    } else {
      throw InputError(a, "unknown argument (expected --set or --cells)");
    }
  }
  const std::string base_dir = std::filesystem::path(spec_path).parent_path().string();
  SimulatedFrameSource source(
      SimulationSettingsFromJson(JsonReader(simulate, spec_path, "simulate"), base_dir));
  const SimulationSettings& s = source.simulator().settings();
  const std::vector<FrameKey> keys = source.Keys();
  std::vector<std::string> cloths;
  for (const auto& k : keys)
    if (std::find(cloths.begin(), cloths.end(), k.cloth_id) == cloths.end())
      cloths.push_back(k.cloth_id);

  // Cloths in parallel (2 threads): one photo-model per cloth, then its frames.
  std::map<std::string, double> sum;  // "cloth|light|lux" -> sum of F over repeats
  std::map<std::string, int> count;
  std::mutex mutex;
  size_t next = 0;
  auto worker = [&] {
    for (;;) {
      std::string cloth;
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (next >= cloths.size()) return;
        cloth = cloths[next++];
      }
      const ModelImagePair images = source.LoadModelImages(cloth, reference);
      const PhotoModel model = BuildPhotoModel(images.background_rgb, images.cloth_rgb,
                                               source.GetModelCamera(), ModelOptions{});
      for (const auto& key : keys) {
        if (key.cloth_id != cloth) continue;
        const StereoFrame frame = source.LoadFrame(key);
        const FitnessOptions options;
        const FitnessEvaluator fitness(
            model, PrepareFrame(source.Rig(), frame.left_rgb, frame.right_rgb, options.hue), options);
        const double f = fitness.F(*frame.meta.ground_truth);
        std::lock_guard<std::mutex> lock(mutex);
        const std::string id = cloth + "|" + key.condition.light_source + "|" +
                               NumberText(key.condition.lux);
        sum[id] += f;
        count[id] += 1;
      }
    }
  };
  // An error in either thread is reported after both stopped (a thread must not throw).
  std::string error;
  auto guarded = [&] {
    try {
      worker();
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> lock(mutex);
      if (error.empty()) error = e.what();
      next = cloths.size();
    }
  };
  std::thread other(guarded);
  guarded();
  other.join();
  if (!error.empty()) throw InputError(spec_path, error);

  auto cell_mean = [&](const std::string& cloth, const std::string& light, double lux) {
    const std::string id = cloth + "|" + light + "|" + NumberText(lux);
    return sum.at(id) / count.at(id);
  };
  std::printf("lab_truth_fitness %s: %zu frames (%d repeats), model under %s %g lx\n",
              spec_path.c_str(), keys.size(), s.repeats, reference.light_source.c_str(),
              reference.lux);
  if (cells) {
    std::printf("cloth");
    for (const auto& l : s.light_sources)
      for (double x : s.lux) std::printf(",%s %g", l.c_str(), x);
    std::printf("\n");
    for (const auto& c : cloths) {
      std::printf("%s", c.c_str());
      for (const auto& l : s.light_sources)
        for (double x : s.lux) std::printf(",%.3f", cell_mean(c, l, x));
      std::printf("\n");
    }
  }
  std::map<std::string, double> mean_rho;
  for (const auto& l : s.light_sources) {
    std::vector<double> all, deviations, rhos;
    for (const auto& c : cloths) {
      std::vector<double> f;
      for (double x : s.lux) f.push_back(cell_mean(c, l, x));
      const double m = Mean(f);
      for (double v : f) deviations.push_back((v - m) * (v - m));
      all.insert(all.end(), f.begin(), f.end());
      const double rho = SpearmanRho(s.lux, f);
      if (std::isfinite(rho)) rhos.push_back(rho);
    }
    mean_rho[l] = Mean(rhos);
    std::printf("%-12s mean F %.3f  min cell %.3f  within-cloth RMS over lux %.3f  mean Spearman(F, lux) %+.2f\n",
                l.c_str(), Mean(all), Min(all), std::sqrt(Mean(deviations)), mean_rho[l]);
  }
  if (mean_rho.count("fluorescent") && mean_rho.count("led")) {
    std::vector<double> d;
    for (const auto& c : cloths)
      for (double x : s.lux) d.push_back(cell_mean(c, "fluorescent", x) - cell_mean(c, "led", x));
    const double m = Mean(d), se = SampleSd(d) / std::sqrt(static_cast<double>(d.size()));
    const double t = m / se;
    const double p = 2 * (1 - StudentTCdf(std::abs(t), static_cast<double>(d.size() - 1)));
    std::printf("fluorescent - led over %zu matched cells: %+.3f (paired t %.2f, p %.2g); "
                "led - fluorescent mean Spearman %+.2f\n",
                d.size(), m, t, p, mean_rho["led"] - mean_rho["fluorescent"]);
  }
  return 0;
}

}  // namespace
}  // namespace photomodel

int main(int argc, char** argv) {
  try {
    return photomodel::Run(argc, argv);
  } catch (const photomodel::InputError& e) {
    std::cerr << "lab_truth_fitness: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "lab_truth_fitness: " << e.what() << "\n";
    return 2;
  }
}
