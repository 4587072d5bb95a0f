#include "tests/reports/synthetic_run.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>

namespace photomodel::testing {
namespace fs = std::filesystem;

std::string MakeTempDir(const std::string& stem) {
  std::string pattern = (fs::temp_directory_path() / (stem + "_XXXXXX")).string();
  char* made = mkdtemp(pattern.data());
  return made ? std::string(made) : std::string();
}

double SyntheticFitness(const std::string& light, size_t cloth_index, double lux, int trial,
                        double offset) {
  const double trend = light == "led" ? lux / 3000.0 - 0.2 : -lux / 3000.0;
  return 0.9 + trend + 0.05 * static_cast<double>(cloth_index) + 0.013 * (trial - 1) + offset;
}

Json SyntheticTrial(const std::string& light, const std::string& cloth, size_t cloth_index,
                    double lux, int trial, const SyntheticRunOptions& o) {
  const double fitness = SyntheticFitness(light, cloth_index, lux, trial, o.fitness_offset);
  const Json truth = {{"x_mm", 0.0}, {"y_mm", 0.0}, {"z_mm", 685.0},
                      {"e1", 0.0},   {"e2", 0.0},   {"e3", 0.0}};
  const double te = 2.0 + 3.0 * trial, re = 1.0 + 2.0 * trial;
  const double half = re * std::numbers::pi / 360.0;
  Json history = Json::array();
  for (int g = 0; g <= 10; ++g)
    history.push_back({g, 60 * (g + 1), fitness * (1 - std::exp(-(g + 1) / 3.0)), 0.3});
  history.back()[2] = fitness;
  const std::string lux_text = std::to_string(static_cast<int>(lux));
  return Json{
      {"trial_id", cloth + "/" + light + "/" + lux_text + "lx/r0/t" + std::to_string(trial)},
      {"cloth", cloth},
      {"light_source", light},
      {"lux", lux},
      {"repeat", 0},
      {"trial", trial},
      {"setting", "default"},
      {"setting_values", Json::object()},
      {"seed", 12345678901ull + static_cast<unsigned long long>(trial)},
      {"optimizer", "ga"},
      {"best_pose",
       {{"x_mm", te},
        {"y_mm", 0.0},
        {"z_mm", 685.0},
        {"e1", 0.0},
        {"e2", 0.0},
        {"e3", std::sin(half)}}},
      {"fitness", fitness},
      {"f_left", fitness + 0.01},
      {"f_right", fitness - 0.01},
      {"recognized", fitness >= 0.3},
      {"ground_truth", truth},
      {"translation_error_mm", te},
      {"rotation_error_deg", re},
      {"in_plane_error_deg", re},
      {"depth_error_mm", 0.0},
      {"tilt_error_deg", 0.0},
      {"correct", te <= 10 && re <= 5},
      {"generations", 10},
      {"evaluations", 660},
      {"termination", "max_generations"},
      {"wall_seconds", o.seconds + 0.01 * trial},
      {"cpu_seconds", o.seconds},
      {"history", history},
      {"model",
       {{"reference_light_source", "fluorescent"},
        {"reference_lux", 700},
        {"inner_count", 500},
        {"outer_count", 200}}},
      {"future_field", "ignored by readers"}};
}

PhotoModel SyntheticObjectModel() {
  PhotoModel model;
  for (float x : {-50.f, 50.f})
    for (float y : {-30.f, 30.f}) model.points.push_back({x, y, 200.f, true});
  model.points.push_back({70.f, 0.f, 120.f, false});
  model.background_hue_deg = 120;
  model.mm_per_px = 1;
  return model;
}

StereoRig SyntheticRig() {
  StereoRig rig;
  for (RigCamera* c : {&rig.left, &rig.right}) {
    c->camera.fx = c->camera.fy = 1000;
    c->camera.cx = 320;
    c->camera.cy = 240;
  }
  rig.right.camera_from_hand.translation() = Eigen::Vector3d(-60, 0, 0);
  return rig;
}

void WriteSyntheticRun(const std::string& dir, const SyntheticRunOptions& o) {
  fs::create_directories(fs::path(dir) / "distributions");
  if (o.models) {
    fs::create_directories(fs::path(dir) / "models");
    for (const auto& cloth : o.cloths)
      SaveModel(SyntheticObjectModel(), dir + "/models/" + cloth + ".json");
    SaveRig(SyntheticRig(), dir + "/rig.json");
  }
  WriteJsonFile(dir + "/spec.resolved.json",
                Json{{"name", "synthetic"},
                     {"seed", 7},
                     {"recognition_threshold", 0.3},
                     {"pose_tolerance", {{"translation_mm", 10}, {"rotation_deg", 5}}},
                     {"fitness", {{"hue_scale", "deg360"}, {"normalisation", "per_point"}}},
                     {"optimizer", {{"kind", "ga"}, {"population", 60}, {"bits_per_gene", 12}}}});
  WriteJsonFile(dir + "/manifest.json",
                Json{{"program_version", "0.1.0"}, {"git_commit", "abcdef"}, {"host", "test"}});
  std::ofstream trials(dir + "/trials.jsonl", std::ios::binary);
  int count = 0;
  for (const auto& light : o.light_sources)
    for (size_t c = 0; c < o.cloths.size(); ++c)
      for (double lux : o.lux)
        for (int t = 0; t < o.trials; ++t) {
          trials << SyntheticTrial(light, o.cloths[c], c, lux, t, o).dump() << "\n";
          ++count;
        }
  if (o.torn_last_line) trials << R"({"trial_id": "No.2/led/100lx/r0/t9", "cloth": "No)";
  trials.close();
  WriteJsonFile(dir + "/status.json", Json{{"state", "done"},
                                           {"total", count},
                                           {"done", count},
                                           {"updated", "2026-12-12T05:00:00Z"}});
  if (!o.distributions) return;
  const Json truth = {{"x_mm", 0.0}, {"y_mm", 0.0}, {"z_mm", 685.0},
                      {"e1", 0.0},   {"e2", 0.0},   {"e3", 0.0}};
  for (const auto& light : o.light_sources)
    for (double lux : o.lux) {
      const std::string stem = dir + "/distributions/No.11_" + light + "_" +
                               std::to_string(static_cast<int>(lux)) + "lx_";
      Json xs = Json::array(), ys = Json::array(), grid = Json::array();
      for (int x = -20; x <= 20; x += 10) xs.push_back(x);
      for (int y = -10; y <= 10; y += 10) ys.push_back(y);
      for (int y = -10; y <= 10; y += 10) {
        Json row = Json::array();
        for (int x = -20; x <= 20; x += 10)
          row.push_back(1.0 - (x * x + y * y) / 1000.0 - lux / 5000.0);
        grid.push_back(row);
      }
      // As the runner writes them: the frame, the base pose is the truth, F there.
      const Json frame = {{"frame", "No.11/" + light + "/" + std::to_string(static_cast<int>(lux)) + "lx/r0"},
                          {"base", "ground_truth"},
                          {"fitness_at_base", 1.0 - lux / 5000.0}};
      Json xy{{"kind", "xy"}, {"base_pose", truth}, {"x_mm", xs}, {"y_mm", ys}, {"fitness", grid}};
      xy.update(frame);
      WriteJsonFile(stem + "xy.json", xy);
      // Off 0 at 1300 lx fluorescent and at 100 and 1300 lx LED (as the paper's C6 says).
      const bool off = (light == "led" && lux != 700) || (light == "fluorescent" && lux == 1300);
      Json angles = Json::array(), values = Json::array();
      for (int a = -30; a <= 30; a += 10) {
        angles.push_back(a);
        values.push_back(1.0 - std::abs(a - (off ? 10 : 0)) / 60.0);
      }
      Json angle{{"kind", "angle"},
                 {"axis", "z"},
                 {"base_pose", truth},
                 {"angle_deg", angles},
                 {"fitness", values}};
      angle.update(frame);
      WriteJsonFile(stem + "angle_z.json", angle);
    }
}

}  // namespace photomodel::testing
