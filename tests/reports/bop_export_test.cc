#include "reports/bop_export.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace photomodel {
namespace {

TrialRecord Trial(const std::string& cloth, const std::string& light, double lux) {
  TrialRecord t;
  t.cloth = cloth;
  t.light_source = light;
  t.lux = lux;
  t.repeat = 2;
  t.fitness = 0.75;
  t.wall_seconds = 0.5;
  t.best_pose = Pose{10, -5, 690, 0, 0, 1};  // half turn about z
  return t;
}

TEST(BopExport, RowsAreCameraFromModelWithTheDocumentedIds) {
  const std::vector<TrialRecord> all = {Trial("No.10", "led", 100),
                                        Trial("No.2", "fluorescent", 700)};
  RigidTransform camera_from_hand = RigidTransform::Identity();
  camera_from_hand.translation() = Eigen::Vector3d(-30, 0, 0);
  const std::string csv = BopResultsCsv({&all[0]}, all, camera_from_hand);
  // scene 2 = (led, 100) after (fluorescent, 700); obj 2 = No.10 after No.2; im_id = repeat.
  EXPECT_EQ(csv,
            "scene_id,im_id,obj_id,score,R,t,time\n"
            "2,2,2,0.75,-1 0 0 0 -1 0 0 0 1,-20 -5 690,0.5\n");
  EXPECT_EQ(BopIdsCsv(all),
            "kind,id,name\nobj_id,1,No.2\nobj_id,2,No.10\n"
            "scene_id,1,fluorescent 700 lx\nscene_id,2,led 100 lx\n");
}

TEST(BopExport, ATrialWithoutAPoseIsNoHypothesis) {
  std::vector<TrialRecord> all = {Trial("No.2", "led", 100), Trial("No.2", "led", 100)};
  all[1].termination = "no_estimate";  // the feature peer found nothing: a placeholder pose
  const std::string csv = BopResultsCsv({&all[0], &all[1]}, all, RigidTransform::Identity());
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 2) << csv;  // header + the one estimate
}

}  // namespace
}  // namespace photomodel
