// The BOP export against the BOP toolkit's rules (tests/reports/bop_toolkit_rules.h): every
// results file it writes parses as METHOD_DATASET-SPLIT, passes check_bop_results and has one
// estimate per image and object; the dataset files hold what the toolkit's pose evaluation reads.
#include "reports/bop_export.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/error.h"
#include "reports/bop_layout.h"
#include "reports/bop_models.h"
#include "reports/bop_names.h"
#include "reports/bop_results.h"
#include "tests/reports/bop_toolkit_rules.h"
#include "tests/reports/synthetic_run.h"
#include "tests/util/file_text.h"

namespace photomodel {
namespace {
namespace fs = std::filesystem;
using testing::CheckBopResults;
using testing::ParseResultFilename;

using testing::ReadFileText;

// --- The rules themselves: each can fail, on the cases the issue reports. ---

TEST(BopToolkitRules, ParseResultFilenameNeedsMethodDatasetAndSplit) {
  EXPECT_NE(ParseResultFilename("results_default.csv").error, "");  // the old export's name
  EXPECT_NE(ParseResultFilename("photomodel.csv").error, "");
  EXPECT_NE(ParseResultFilename("a.b_ds-test.csv").error, "");  // '.' ends the result name
  const auto p = ParseResultFilename("/x/y/photomodel-default_synthetic-test.csv");
  EXPECT_EQ(p.error, "");
  EXPECT_EQ(p.method, "photomodel-default");
  EXPECT_EQ(p.dataset, "synthetic");
  EXPECT_EQ(p.split, "test");
  EXPECT_FALSE(p.split_type);
  EXPECT_EQ(p.ext, "csv");
  // A '-' or '_' too many shifts the parts: a split type, or a dataset that is not the one meant.
  EXPECT_EQ(ParseResultFilename("m_my-data-test.csv").split, "data");
  EXPECT_EQ(ParseResultFilename("my_method_ds-test.csv").dataset, "method");
}

TEST(BopToolkitRules, CheckBopResultsRefusesWhatTheToolkitRefuses) {
  const std::string header = "scene_id,im_id,obj_id,score,R,t,time\n";
  const std::string r = "1 0 0 0 1 0 0 0 1";
  EXPECT_TRUE(CheckBopResults(header + "1,0,1,0.5," + r + ",0 0 600,0.25\n").passed);
  EXPECT_TRUE(CheckBopResults("1,0,1,0.5," + r + ",0 0 600,0.25").passed);  // no header, no '\n'
  EXPECT_EQ(CheckBopResults(header).message, "Empty results");
  EXPECT_FALSE(CheckBopResults(header + "1,0,1,0.5," + r + ",0 0 600\n").passed);   // 6 fields
  EXPECT_FALSE(CheckBopResults(header + "1,0,1,0.5,1 0 0,0 0 600,0.25\n").passed);  // R of 3
  EXPECT_FALSE(CheckBopResults(header + "1.0,0,1,0.5," + r + ",0 0 600,0.25\n").passed);
  EXPECT_FALSE(CheckBopResults(header + "1,0,1,," + r + ",0 0 600,0.25\n").passed);  // no score
  EXPECT_FALSE(CheckBopResults(header + "1,0,1,0.5," + r + ",0 0 600,0.25\n\n").passed);
  // The failure: estimates of one image with their own times.
  const auto mixed = CheckBopResults(header + "1,0,1,0.5," + r + ",0 0 600,0.25\n" +
                                     "1,0,2,0.5," + r + ",0 0 600,0.5\n");
  EXPECT_FALSE(mixed.passed);
  EXPECT_EQ(mixed.message,
            "The running time for scene 1 and image 0 is not the same for all estimates.");
  EXPECT_TRUE(CheckBopResults(header + "1,0,1,0.5," + r + ",0 0 600,0.25\n" + "1,0,2,0.5," + r +
                              ",0 0 600,0.2505\n")
                  .passed);  // within the toolkit's 0.001 s
  const auto two = CheckBopResults(header + "1,0,1,0.5," + r + ",0 0 600,0.25\n" + "1,0,1,0.7," +
                                   r + ",0 0 600,0.25\n");
  EXPECT_EQ(testing::MaxEstimatesPerTarget(two.rows), 2);
}

// --- Names. ---

TEST(BopNames, MethodsKeepToTheParseRuleAndStayDistinct) {
  const std::vector<std::string> settings = {
      "default", "population=30,mutation_rate=0.01", "population=30,mutation.rate=0.01",
      "optimizer=ga_fast", "___", "x.y", "a-b"};
  const auto methods = BopMethodNames(settings);
  ASSERT_EQ(methods.size(), settings.size());
  EXPECT_EQ(methods[0], "photomodel-default");
  EXPECT_EQ(methods[3], "photomodel-optimizer-ga-fast");
  EXPECT_EQ(methods[4], "photomodel-s5");  // nothing left of the name
  EXPECT_NE(methods[1], methods[2]);       // the same text after mapping: indices appended
  for (size_t i = 0; i < methods.size(); ++i) {
    for (size_t j = 0; j < i; ++j) EXPECT_NE(methods[i], methods[j]);
    for (const std::string& m : {methods[i], BopTrialMethodName(methods[i], 7)}) {
      const std::string file = BopResultFileName(m, "synthetic");
      EXPECT_EQ(file.find(','), std::string::npos) << file;  // the toolkit's lists are comma-separated
      const auto p = ParseResultFilename(file);
      EXPECT_EQ(p.error, "") << file;
      EXPECT_EQ(p.method, m);
      EXPECT_EQ(p.dataset, "synthetic");
      EXPECT_EQ(p.split, "test");
      EXPECT_FALSE(p.split_type) << file;
      EXPECT_EQ(p.ext, "csv");
    }
  }
}

TEST(BopNames, DatasetNames) {
  EXPECT_EQ(DefaultBopDatasetName("paper-table_1 repro"), "papertable1repro");
  EXPECT_EQ(DefaultBopDatasetName("___"), "photomodel");
  EXPECT_TRUE(IsBopDatasetName("synthetic2"));
  for (const char* bad : {"", "my-data", "my_data", "my.data", "a,b"})
    EXPECT_THROW(ValidateBopDatasetName(bad, "--dataset"), InputError) << bad;
}

// --- The export of a synthetic run. ---

class BopExportOfSyntheticRun : public ::testing::Test {
 protected:
  void SetUp() override {
    run_dir_ = testing::MakeTempDir("bop_run");
    testing::SyntheticRunOptions options;
    options.torn_last_line = false;
    testing::WriteSyntheticRun(run_dir_, options);
    out_ = run_dir_ + "/bop";
  }
  void TearDown() override { fs::remove_all(run_dir_); }
  std::string run_dir_, out_;
};

TEST_F(BopExportOfSyntheticRun, EveryResultsFilePassesTheToolkitRules) {
  const RunData run = ReadRun(run_dir_);
  const auto summary = ExportBop(run, out_, BopDatasetNameOf(run));
  EXPECT_EQ(summary.dataset, "synthetic");
  // 2 light sources x 3 lux = 6 scenes, 2 cloths x 1 repeat each: 12 images, all with a truth.
  EXPECT_EQ(summary.images, 12);
  EXPECT_EQ(summary.images_with_truth, 12);
  // One setting: the best-trial file and one file per trial index 0, 1, 2.
  ASSERT_EQ(summary.result_files,
            (std::vector<std::string>{"photomodel-default_synthetic-test.csv",
                                      "photomodel-default-trial0_synthetic-test.csv",
                                      "photomodel-default-trial1_synthetic-test.csv",
                                      "photomodel-default-trial2_synthetic-test.csv"}));
  const Json targets = ReadJsonFile(out_ + "/synthetic/test_targets_bop19.json");
  EXPECT_EQ(targets.size(), 12u);
  int files = 0;
  for (const auto& entry : fs::directory_iterator(out_ + "/results")) {
    ++files;
    const std::string name = entry.path().filename().string();
    const auto parsed = ParseResultFilename(name);
    EXPECT_EQ(parsed.error, "") << name;
    EXPECT_EQ(parsed.dataset, "synthetic") << name;
    EXPECT_EQ(parsed.split, "test") << name;
    EXPECT_FALSE(parsed.split_type) << name;
    const auto check = CheckBopResults(ReadFileText(entry.path()));
    EXPECT_TRUE(check.passed) << name << ": " << check.message;
    EXPECT_EQ(check.rows.size(), 12u) << name;
    EXPECT_EQ(testing::MaxEstimatesPerTarget(check.rows), 1) << name;
    for (const auto& row : check.rows) {  // every estimate is for a target of the dataset
      bool found = false;
      for (const auto& t : targets)
        found |= t["scene_id"] == row.scene_id && t["im_id"] == row.im_id &&
                 t["obj_id"] == row.obj_id;
      EXPECT_TRUE(found) << name << ": scene " << row.scene_id << " im " << row.im_id;
      EXPECT_LT((row.R * row.R.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-12);
    }
  }
  EXPECT_EQ(files, 4);
}

TEST_F(BopExportOfSyntheticRun, BestTrialFileTakesTheHighestFitnessAndTheFramesTotalTime) {
  const RunData run = ReadRun(run_dir_);
  ExportBop(run, out_, "synthetic");
  const auto best = CheckBopResults(ReadFileText(out_ + "/results/photomodel-default_synthetic-test.csv"));
  ASSERT_TRUE(best.passed) << best.message;
  // Scene 1 = (fluorescent, 100 lx); im 0 = No.2, im 1 = No.11 (natural order). The synthetic
  // fitness grows with the trial index, so trial 2 is the best; its x is 2 + 3 * 2 mm.
  const auto& row = best.rows[0];
  EXPECT_EQ(row.scene_id, 1);
  EXPECT_EQ(row.im_id, 0);
  EXPECT_EQ(row.obj_id, 1);
  EXPECT_DOUBLE_EQ(row.score, testing::SyntheticFitness("fluorescent", 0, 100, 2, 0));
  EXPECT_DOUBLE_EQ(row.t.x(), 8.0);  // the left camera is at the hand: t = the pose's position
  EXPECT_DOUBLE_EQ(row.t.z(), 685.0);
  EXPECT_NEAR(row.time, 0.5 + 0.51 + 0.52, 1e-12);  // all three trials ran to pick the best
  const auto trial1 =
      CheckBopResults(ReadFileText(out_ + "/results/photomodel-default-trial1_synthetic-test.csv"));
  EXPECT_DOUBLE_EQ(trial1.rows[0].t.x(), 5.0);
  EXPECT_DOUBLE_EQ(trial1.rows[0].time, 0.51);
  EXPECT_EQ(ReadFileText(out_ + "/result_files.csv"),
            "file,setting,trial,estimates\n"
            "photomodel-default_synthetic-test.csv,default,best,12\n"
            "photomodel-default-trial0_synthetic-test.csv,default,0,12\n"
            "photomodel-default-trial1_synthetic-test.csv,default,1,12\n"
            "photomodel-default-trial2_synthetic-test.csv,default,2,12\n");
}

TEST_F(BopExportOfSyntheticRun, DatasetHoldsWhatThePoseEvaluationReads) {
  const RunData run = ReadRun(run_dir_);
  ExportBop(run, out_, "synthetic");
  const std::string root = out_ + "/synthetic";
  // scene_camera: K of the left camera, the world frame is the hand.
  const Json camera = ReadJsonFile(root + "/test/000001/scene_camera.json");
  ASSERT_TRUE(camera.contains("0") && camera.contains("1"));
  EXPECT_EQ(camera["0"]["cam_K"], Json({1000.0, 0.0, 320.0, 0.0, 1000.0, 240.0, 0.0, 0.0, 1.0}));
  EXPECT_EQ(camera["0"]["cam_R_w2c"], Json({1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0}));
  EXPECT_EQ(camera["0"]["cam_t_w2c"], Json({0.0, 0.0, 0.0}));
  // scene_gt: one object per image, camera_from_model of the truth; visible entirely.
  const Json gt = ReadJsonFile(root + "/test/000001/scene_gt.json");
  EXPECT_EQ(gt["1"][0]["obj_id"], 2);
  EXPECT_EQ(gt["1"][0]["cam_t_m2c"], Json({0.0, 0.0, 685.0}));
  EXPECT_EQ(ReadJsonFile(root + "/test/000001/scene_gt_info.json")["1"][0]["visib_fract"], 1.0);
  EXPECT_TRUE(fs::exists(root + "/test/000006/scene_gt.json"));
  EXPECT_FALSE(fs::exists(root + "/test/000007"));
  // Models: the four S_in corners, BOP's box and diameter; no symmetry declared.
  for (const char* folder : {"models", "models_eval"}) {
    const Json info = ReadJsonFile(root + "/" + folder + "/models_info.json");
    EXPECT_NEAR(info["1"]["diameter"].get<double>(), std::sqrt(100.0 * 100 + 60 * 60), 1e-12);
    EXPECT_EQ(info["1"]["min_x"], -50.0);
    EXPECT_EQ(info["1"]["min_y"], -30.0);
    EXPECT_EQ(info["1"]["size_x"], 100.0);
    EXPECT_EQ(info["1"]["size_y"], 60.0);
    EXPECT_EQ(info["1"]["size_z"], 0.0);
    EXPECT_FALSE(info["1"].contains("symmetries_discrete"));
    const auto pts = testing::LoadPlyVertices(root + "/" + folder + "/obj_000002.ply");
    ASSERT_EQ(pts.size(), 4u);
    EXPECT_EQ(pts[0], Eigen::Vector3d(-50, -30, 0));
  }
  const Json params = ReadJsonFile(root + "/dataset_params.json");
  EXPECT_EQ(params["obj_ids"], Json({1, 2}));
  EXPECT_EQ(params["scene_ids"], Json({1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(params["im_size"], Json({640, 480}));
  const std::string frames = ReadFileText(root + "/frames.csv");
  EXPECT_EQ(frames.substr(0, frames.find('\n', frames.find('\n') + 1) + 1),
            "scene_id,im_id,obj_id,cloth,light_source,lux,repeat,ground_truth\n"
            "1,0,1,No.2,fluorescent,100,0,yes\n");
}

TEST_F(BopExportOfSyntheticRun, StaleResultsOfAnEarlierExportAreRemoved) {
  const RunData run = ReadRun(run_dir_);
  fs::create_directories(out_ + "/results");
  std::ofstream(out_ + "/results/photomodel-default-trial9_synthetic-test.csv") << "old\n";
  std::ofstream(out_ + "/results/notes.txt") << "mine\n";
  ExportBop(run, out_, "synthetic");
  EXPECT_FALSE(fs::exists(out_ + "/results/photomodel-default-trial9_synthetic-test.csv"));
  EXPECT_TRUE(fs::exists(out_ + "/results/notes.txt"));
}

TEST_F(BopExportOfSyntheticRun, RefusesWithoutTheRigOrAModel) {
  RunData run = ReadRun(run_dir_);
  RunData no_rig = run;
  no_rig.rig.reset();
  try {
    ExportBop(no_rig, out_, "synthetic");
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("rig.json"), std::string::npos) << e.what();
  }
  run.models.erase("No.11");
  try {
    ExportBop(run, out_, "synthetic");
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("models/No.11.json"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ExportBop(ReadRun(run_dir_), out_, "my_data"), InputError);
}

// --- Records the synthetic run does not have. ---

TrialRecord Trial(const std::string& cloth, int trial, double fitness) {
  TrialRecord t;
  t.cloth = cloth;
  t.light_source = "led";
  t.lux = 700;
  t.trial = trial;
  t.trial_id = cloth + "/t" + std::to_string(trial);
  t.fitness = fitness;
  t.wall_seconds = 1.0;
  t.best_pose = Pose{1, 2, 690, 0, 0, 0};
  return t;
}

TEST(BopExport, TrialsWithoutAnEstimateGiveNoRowAndAnEmptyFileIsNotMade) {
  std::vector<TrialRecord> trials = {Trial("No.2", 0, 0.9), Trial("No.2", 1, 0.95)};
  trials[1].termination = "no_estimate";  // the feature peer found nothing: a placeholder pose
  const auto files =
      MakeBopResults(MakeBopLayout(trials), trials, RigidTransform::Identity(), "ds");
  ASSERT_EQ(files.size(), 3u);
  EXPECT_EQ(files[0].estimates.size(), 1u);          // best: trial 0 despite trial 1's score
  EXPECT_DOUBLE_EQ(files[0].estimates[0].score, 0.9);
  EXPECT_DOUBLE_EQ(files[0].estimates[0].seconds, 2.0);  // both trials ran
  EXPECT_EQ(files[1].estimates.size(), 1u);
  EXPECT_TRUE(files[2].estimates.empty());  // trial 1's file: nothing, so not written
}

TEST(BopExport, ResultsRowsAreCameraFromModel) {
  std::vector<TrialRecord> trials = {Trial("No.2", 0, 0.75)};
  trials[0].best_pose = Pose{10, -5, 690, 0, 0, 1};  // half turn about z
  RigidTransform camera_from_hand = RigidTransform::Identity();
  camera_from_hand.translation() = Eigen::Vector3d(-30, 0, 0);
  const auto files = MakeBopResults(MakeBopLayout(trials), trials, camera_from_hand, "ds");
  EXPECT_EQ(BopResultsCsv(files[0].estimates),
            "scene_id,im_id,obj_id,score,R,t,time\n"
            "1,0,1,0.75,-1 0 0 0 -1 0 0 0 1,-20 -5 690,1\n");
}

TEST(BopExport, DeclaredSymmetriesBecomeRowMajorTurnsAboutTheModelOrigin) {
  std::vector<TrialRecord> trials = {Trial("No.11", 0, 0.9), Trial("No.11", 1, 0.9)};
  trials[0].symmetries_deg = {180, 360};
  trials[1].symmetries_deg = {-180};
  EXPECT_EQ(DeclaredSymmetries(trials, "No.11").turns_deg, std::vector<double>{180});
  const auto m = BopSymmetryMatrix(90, Eigen::Vector2d::Zero());
  const std::vector<double> expected = {0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  ASSERT_EQ(m.size(), 16u);
  for (size_t i = 0; i < 16; ++i) EXPECT_NEAR(m[i], expected[i], 1e-15) << i;
  const auto syms = testing::SymmetryTransformations(
      Json{{"symmetries_discrete", Json::array({m})}});
  ASSERT_EQ(syms.size(), 2u);  // the identity first
  EXPECT_NEAR((syms[1].R * Eigen::Vector3d(1, 0, 0) - Eigen::Vector3d(0, 1, 0)).norm(), 0, 1e-15);
  trials[1].symmetries_deg = {};
  EXPECT_THROW(DeclaredSymmetries(trials, "No.11"), InputError);
}

// A towel whose centre lies off the model's origin turns about the centre: the centre stays where it
// is, and the matrix is the one TurnedTruth applies.
TEST(BopExport, SymmetriesTurnAboutTheRecordedCentre) {
  std::vector<TrialRecord> trials = {Trial("No.11", 0, 0.9), Trial("No.11", 1, 0.9)};
  for (auto& t : trials) {
    t.symmetries_deg = {180};
    t.symmetry_centre_mm = Eigen::Vector2d(3, -1.5);
  }
  const ClothSymmetry symmetry = DeclaredSymmetries(trials, "No.11");
  EXPECT_EQ(symmetry.centre_mm, Eigen::Vector2d(3, -1.5));
  const auto m = BopSymmetryMatrix(180, symmetry.centre_mm);
  const auto syms = testing::SymmetryTransformations(Json{{"symmetries_discrete", Json::array({m})}});
  ASSERT_EQ(syms.size(), 2u);
  const Eigen::Vector3d centre(3, -1.5, 0);
  EXPECT_NEAR((syms[1].R * centre + syms[1].t - centre).norm(), 0, 1e-12);
  const Pose pose = PoseFromEulerDeg(10, 5, 690, 30, 2);
  const RigidTransform turned = PoseToTransform(TurnedTruth(pose, 180, symmetry.centre_mm));
  const Eigen::Vector3d p(40, 25, 0);
  EXPECT_NEAR((turned * p - PoseToTransform(pose) * (syms[1].R * p + syms[1].t)).norm(), 0, 1e-9);
  trials[1].symmetry_centre_mm = Eigen::Vector2d(0, 0);  // a model from other images
  EXPECT_THROW(DeclaredSymmetries(trials, "No.11"), InputError);
}

}  // namespace
}  // namespace photomodel
