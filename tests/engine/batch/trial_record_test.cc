#include "engine/batch/trial_record.h"

#include <gtest/gtest.h>

#include "engine/error.h"
#include "tests/engine/batch/batch_test_util.h"

namespace photomodel {
namespace {

// A trial whose search ended at `estimate`, on a frame whose truth is `truth`.
TrialRecord RecordOf(const Pose& estimate, const Pose& truth, const ClothSymmetry& symmetries) {
  const ExperimentSpec spec = ParseExperimentSpec(testing::SmallSpecJson(), "small.json");
  TrialSpec trial;
  trial.trial_id = "No.11/led/100lx/r0/t0/population=30";
  trial.pair_key = "No.11/led/100lx/r0/t0";
  trial.frame = FrameKey{"No.11", Condition{"led", 100}, 0};
  SweepPoint point;
  EstimateResult result;
  result.summary.best_pose = estimate;
  result.best.f = 0.9;
  PhotoModel model;
  model.points.push_back({0.f, 0.f, 10.f, true});
  const OrderedJson json =
      MakeTrialRecord(spec, trial, point, result, truth, 1.25, symmetries, model, TrialTiming{});
  return TrialRecordFromJson(JsonReader(Json::parse(json.dump()), "record"));
}

// A plain towel found upside down is found: the errors are against the nearest symmetric turn of
// the truth, and the record says which.
TEST(TrialRecord, ErrorsAreAgainstTheNearestSymmetricTurnOfTheTruth) {
  const Pose truth = PoseFromEulerDeg(5, 0, 685, 20);
  const Pose flipped = PoseFromEulerDeg(8, 0, 685, 20 + 180 + 3);  // 3 mm and 3 degrees off the turn
  const TrialRecord plain = RecordOf(flipped, truth, {{180}});
  EXPECT_EQ(plain.symmetries_deg, std::vector<double>{180});
  ASSERT_TRUE(plain.symmetry_deg.has_value());
  EXPECT_EQ(*plain.symmetry_deg, 180);
  EXPECT_NEAR(*plain.translation_error_mm, 3, 1e-9);
  EXPECT_NEAR(*plain.rotation_error_deg, 3, 1e-6);
  EXPECT_NEAR(*plain.in_plane_error_deg, 3, 1e-6);
  EXPECT_TRUE(*plain.correct);
  EXPECT_EQ(plain.ground_truth->e3, truth.e3);  // the truth is recorded as given

  const TrialRecord patterned = RecordOf(flipped, truth, {{}});
  EXPECT_TRUE(patterned.symmetries_deg.empty());
  EXPECT_EQ(*patterned.symmetry_deg, 0);
  EXPECT_NEAR(*patterned.rotation_error_deg, 177, 1e-6);
  EXPECT_FALSE(*patterned.correct);

  // An estimate near the truth itself keeps the identity.
  const TrialRecord near = RecordOf(PoseFromEulerDeg(5, 0, 685, 22), truth, {{180}});
  EXPECT_EQ(*near.symmetry_deg, 0);
  EXPECT_NEAR(*near.rotation_error_deg, 2, 1e-6);
}

// The towel turns about its own centre, which lies off the model's origin (S_in's centroid): the
// turned truth is the half turn about that centre, and the record keeps the centre.
TEST(TrialRecord, TheSymmetricTurnIsAboutTheClothsCentre) {
  const Pose truth = PoseFromEulerDeg(5, 0, 685, 20);
  const Eigen::Vector2d centre(4, -2);  // the towel's centre, in the model's frame
  const Pose turned = TurnedTruth(truth, 180, centre);
  const TrialRecord r = RecordOf(turned, truth, {{180}, centre});
  EXPECT_EQ(*r.symmetry_deg, 180);
  EXPECT_NEAR(*r.translation_error_mm, 0, 1e-9);
  EXPECT_NEAR(r.symmetry_centre_mm.x(), 4, 1e-12);
  EXPECT_NEAR(r.symmetry_centre_mm.y(), -2, 1e-12);
  // About the model's origin instead the same estimate is twice the centre's offset away.
  const TrialRecord about_origin = RecordOf(turned, truth, {{180}});
  EXPECT_NEAR(*about_origin.translation_error_mm, 2 * centre.norm(), 1e-9);
  // A record without the field (written before it existed) turns about the origin.
  EXPECT_EQ(RecordOf(truth, truth, {{}}).symmetry_centre_mm, Eigen::Vector2d::Zero());
}

// The pair key is written and read back; a record written before it existed gets the frame and
// trial index as its key.
TEST(TrialRecord, CarriesThePairKey) {
  const Pose truth = PoseFromEulerDeg(5, 0, 685, 20);
  EXPECT_EQ(RecordOf(truth, truth, {{}}).pair_key, "No.11/led/100lx/r0/t0");
  EXPECT_EQ(RecordOf(truth, truth, {{}}).fitness_at_truth, 1.25);  // F at the truth, kept with it
  Json old = Json::parse(R"({"trial_id": "No.2/fluorescent/700lx/r1/t4/population=30",
      "cloth": "No.2", "light_source": "fluorescent", "lux": 700, "repeat": 1, "trial": 4,
      "best_pose": {"x_mm": 0, "y_mm": 0, "z_mm": 600, "e1": 0, "e2": 0, "e3": 0},
      "fitness": 0.5})");
  EXPECT_EQ(TrialRecordFromJson(JsonReader(old, "old")).pair_key, "No.2/fluorescent/700lx/r1/t4");
  EXPECT_FALSE(TrialRecordFromJson(JsonReader(old, "old")).fitness_at_truth);  // older records: absent
}

TEST(TrialRecord, SymmetriesOfTheWrongTypeNameTheField) {
  const OrderedJson json = MakeTrialRecord(
      ParseExperimentSpec(testing::SmallSpecJson(), "small.json"), TrialSpec{}, SweepPoint{},
      EstimateResult{}, Pose{}, std::nullopt, {{180}}, PhotoModel{}, TrialTiming{});
  Json bad = Json::parse(json.dump());
  bad["symmetries_deg"] = Json::array({"half"});
  try {
    TrialRecordFromJson(JsonReader(bad, "RUN/trials.jsonl:3"));
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("symmetries_deg[0]"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace photomodel
