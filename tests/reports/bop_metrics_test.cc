// MSSD and MSPD by the BOP toolkit's formulas (tests/reports/bop_toolkit_rules.h), computed from
// the exported files alone (PLY points, models_info symmetries, scene_gt, scene_camera, results),
// equal the hand-computed values and the report's own (tables/pose_errors_model_by_cloth.csv).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "reports/bop_export.h"
#include "reports/report.h"
#include "tests/reports/bop_toolkit_rules.h"
#include "tests/reports/synthetic_run.h"
#include "tests/util/file_text.h"

namespace photomodel {
namespace {
namespace fs = std::filesystem;

using testing::ReadFileText;

// The tiny case. Both cloths: S_in = the corners (+-50, +-30, 0) mm (diameter sqrt(13600));
// truth at (0, 0, 685) mm, unturned. The left camera: f = 1000 px, centre (320, 240), 640 x 480,
// camera_from_hand = Rz(90 deg) and then (-30, 5, 0) mm: a hand point (x, y, z) is at camera
// (-y - 30, x + 5, z).
//   No.2 (no symmetry): estimate Rz(90 deg), at (3, 4, 685). The corner (50, -30) goes to (30, 50),
//     3 + 30 - 50 = -17 and 4 + 50 + 30 = 84 mm off: MSSD = sqrt(17^2 + 84^2) = sqrt(7345) mm, the
//     largest of the four corners. All points stay at z = 685 and the camera turns about its z, so
//     MSPD = 1000 / 685 * sqrt(7345) px.
//   No.11 (declares a half turn): estimate Rz(180 deg) at (3, 4, 695). Against the turned truth
//     every point is (3, 4, 10) mm off: MSSD = sqrt(125). Projections: the estimate puts the model
//     point (x, y) at camera (y - 34, 8 - x, 695), the turned truth at (y - 30, 5 - x, 685); the
//     largest distance is at (50, 30): 1000 * hypot(4 / 695, 45 / 685 - 42 / 695) px.
struct TinyRun {
  std::string dir;
  static constexpr double kNo2Mssd = 85.702975444263;   // sqrt(7345)
  static constexpr double kNo2Mspd = 125.113832765348;  // 1000 / 685 * sqrt(7345)
  static constexpr double kNo11Mssd = 11.180339887499;  // sqrt(125)
  static constexpr double kNo11Mspd = 7.798132208672;
};

Json PoseJson(double x, double y, double z, double e3) {
  return {{"x_mm", x}, {"y_mm", y}, {"z_mm", z}, {"e1", 0.0}, {"e2", 0.0}, {"e3", e3}};
}

TinyRun WriteTinyRun() {
  TinyRun run{testing::MakeTempDir("bop_tiny")};
  fs::create_directories(run.dir + "/models");
  for (const char* cloth : {"No.2", "No.11"})
    SaveModel(testing::SyntheticObjectModel(), run.dir + "/models/" + cloth + ".json");
  StereoRig rig = testing::SyntheticRig();
  rig.left.camera_from_hand.linear() =
      Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  rig.left.camera_from_hand.translation() = Eigen::Vector3d(-30, 5, 0);
  SaveRig(rig, run.dir + "/rig.json");
  WriteJsonFile(run.dir + "/spec.resolved.json", Json{{"name", "tiny"}, {"seed", 1}});
  testing::SyntheticRunOptions options;
  std::ofstream trials(run.dir + "/trials.jsonl", std::ios::binary);
  Json no2 = testing::SyntheticTrial("fluorescent", "No.2", 0, 700, 0, options);
  no2["best_pose"] = PoseJson(3, 4, 685, std::sin(M_PI / 4));
  no2["symmetries_deg"] = Json::array();
  Json no11 = testing::SyntheticTrial("fluorescent", "No.11", 1, 700, 0, options);
  no11["best_pose"] = PoseJson(3, 4, 695, 1.0);
  no11["symmetries_deg"] = Json::array({180});
  trials << no2.dump() << "\n" << no11.dump() << "\n";
  return run;
}

// The report's per-cloth row of pose_errors_model_by_cloth.csv: column name -> text.
std::map<std::string, std::string> ReportRow(const std::string& csv, const std::string& cloth) {
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> columns;
  for (std::stringstream h(line); std::getline(h, line, ',');) columns.push_back(line);
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    for (std::stringstream r(line); std::getline(r, line, ',');) cells.push_back(line);
    if (cells.size() > 1 && cells[1] == cloth) {
      std::map<std::string, std::string> row;
      for (size_t i = 0; i < columns.size() && i < cells.size(); ++i) row[columns[i]] = cells[i];
      return row;
    }
  }
  return {};
}

// BOP's average recall: the fraction of thresholds the error is strictly below (pose_matching:
// "error < threshold"), averaged.
double ToolkitAverageRecall(double error, double first, double step) {
  int below = 0;
  for (int i = 0; i < 10; ++i) below += error < first + step * i;
  return below / 10.0;
}

TEST(BopMetrics, ToolkitFormulasOnTheExportEqualHandValuesAndTheReport) {
  const TinyRun tiny = WriteTinyRun();
  const std::string out = tiny.dir + "/report";
  setenv("PHOTOMODEL_GNUPLOT", "/nonexistent/gnuplot", 1);  // the tables suffice: no figures
  WriteReport(tiny.dir, out);                                 // writes bop/ too
  unsetenv("PHOTOMODEL_GNUPLOT");
  const std::string root = out + "/bop/tiny";

  const Json info = ReadJsonFile(root + "/models_eval/models_info.json");
  const Json gt = ReadJsonFile(root + "/test/000001/scene_gt.json");
  const Json camera = ReadJsonFile(root + "/test/000001/scene_camera.json");
  const auto results =
      testing::CheckBopResults(ReadFileText(out + "/bop/results/photomodel-default_tiny-test.csv"));
  ASSERT_TRUE(results.passed) << results.message;
  ASSERT_EQ(results.rows.size(), 2u);
  const std::string report_csv = ReadFileText(out + "/tables/pose_errors_model_by_cloth.csv");

  struct Expected {
    const char* cloth;
    double mssd, mspd;
  };
  for (const Expected& want : {Expected{"No.2", TinyRun::kNo2Mssd, TinyRun::kNo2Mspd},
                               Expected{"No.11", TinyRun::kNo11Mssd, TinyRun::kNo11Mspd}}) {
    SCOPED_TRACE(want.cloth);
    const int obj_id = std::string(want.cloth) == "No.2" ? 1 : 2;
    const std::string key = std::to_string(obj_id);
    char ply[32];
    std::snprintf(ply, sizeof ply, "/models_eval/obj_%06d.ply", obj_id);
    const auto pts = testing::LoadPlyVertices(root + ply);
    const auto syms = testing::SymmetryTransformations(info[key]);
    EXPECT_EQ(syms.size(), obj_id == 2 ? 2u : 1u);
    const testing::BopResultRow* est = nullptr;
    for (const auto& r : results.rows)
      if (r.obj_id == obj_id) est = &r;
    ASSERT_TRUE(est);
    // im_id = the frame's index in the scene: No.2 is 0, No.11 is 1.
    const std::string im = std::to_string(est->im_id);
    ASSERT_EQ(gt[im][0]["obj_id"], obj_id);
    const Eigen::Matrix3d Rg = testing::Matrix3FromJson(gt[im][0]["cam_R_m2c"]);
    const Eigen::Vector3d tg = testing::Vector3FromJson(gt[im][0]["cam_t_m2c"]);
    const Eigen::Matrix3d K = testing::Matrix3FromJson(camera[im]["cam_K"]);
    const double diameter = info[key]["diameter"].get<double>();
    // eval_calc_errors gives MSSD only when the spheres overlap: ||t_e - t_g|| < diameter.
    ASSERT_LT((est->t - tg).norm(), diameter);

    const double mssd = testing::ToolkitMssd(est->R, est->t, Rg, tg, pts, syms);
    const double mspd = testing::ToolkitMspd(est->R, est->t, Rg, tg, K, pts, syms);
    EXPECT_NEAR(mssd, want.mssd, 1e-9);
    EXPECT_NEAR(mspd, want.mspd, 1e-9);

    const auto row = ReportRow(report_csv, want.cloth);
    ASSERT_FALSE(row.empty()) << report_csv;
    EXPECT_EQ(row.at("trials"), "1");  // one trial: its median is its value
    EXPECT_NEAR(std::stod(row.at("mssd_median_mm")), mssd, 1e-9);
    EXPECT_NEAR(std::stod(row.at("mspd_median_px")), mspd, 1e-9);
    // The recalls (no error lies on a threshold, where the report's <= and BOP's < differ).
    EXPECT_DOUBLE_EQ(std::stod(row.at("ar_mssd")),
                     ToolkitAverageRecall(mssd / diameter, 0.05, 0.05));
    // eval_calc_scores scales MSPD by 640 / image width before its thresholds 5, 10, ..., 50 px.
    const double width = ReadJsonFile(root + "/camera.json")["width"].get<double>();
    EXPECT_DOUBLE_EQ(std::stod(row.at("ar_mspd")),
                     ToolkitAverageRecall(mspd * 640.0 / width, 5, 5));
  }
  fs::remove_all(tiny.dir);
}

}  // namespace
}  // namespace photomodel
