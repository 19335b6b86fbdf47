// Plans refuse a motion through a configuration that hits one of the CDR's structural interferences (robot file
// `interference`, solver/constrained/CDR-INTERFERENCE.md), naming it and where; the motion up to it passes.
#include <gtest/gtest.h>

#include "contimo_test/robots.hpp"
#include "contimo/constrained_ik.hpp"
#include "contimo/trajectory.hpp"

namespace contimo {
namespace {

std::unique_ptr<RobotModel> cdr_with_structural(bool on) {
  RobotDescription d = load_robot_file(test::robot_path("cdr"));
  std::get<CdrParams>(d.params).interference.structural = on;
  return make_model(d);
}

// Slider moves from a clear, straight-hanging configuration towards one where translator 1 swings over the
// rail of guideway 3 (the platform raised to z ~ 0, near the edge of the workspace).
MotionSpec towards_guideway(const Vec3& to) {
  MotionSpec spec;
  spec.segments = {actuator_move(Vec3(0.30, 0.30, 0.30), to)};
  spec.v_max = 0.1;
  spec.a_max = 1.0;
  return spec;
}

const Vec3 kIntoGuideway(0.29, 0.37, 0.47);

TEST(PlanInterference, APlanThroughAnInterferenceIsRefusedNamingItAndWhere) {
  const auto robot = cdr_with_structural(true);
  const MotionSpec spec = towards_guideway(kIntoGuideway);
  const Trajectory t = plan_trajectory(*robot, spec);
  ASSERT_EQ(t.failure, CheckKind::interference) << t.message;
  EXPECT_EQ(t.status, Status::limit_violation);
  EXPECT_TRUE(t.samples.empty());
  EXPECT_NE(t.message.find("interference at sample " + std::to_string(t.failed_sample)), std::string::npos) << t.message;
  EXPECT_NE(t.message.find("translator 1 comes"), std::string::npos) << t.message;
  EXPECT_NE(t.message.find("guideway 3 (translator-guideway interference)"), std::string::npos) << t.message;
  ASSERT_GT(t.failed_sample, 0);

  // Both sides of the constraint: the refused sample interferes, the one before does not.
  const Trajectory clear = [&] {
    // The same move, stopped at the last sample before the refused one: that plan passes in full.
    MotionSpec shorter = spec;
    const Trajectory open = plan_trajectory(*cdr_with_structural(false), spec);
    EXPECT_EQ(open.status, Status::ok) << "with the switch off the same move passes: " << open.message;
    const TrajectorySample& last_clear = open.samples.at(static_cast<std::size_t>(t.failed_sample - 1));
    const TrajectorySample& refused = open.samples.at(static_cast<std::size_t>(t.failed_sample));
    EXPECT_EQ(refused.pose, t.failed_pose);
    const Solution fk_refused = robot->fk(FkRequest{refused.actuation, FkInput::actuation, refused.pose});
    const Solution fk_clear = robot->fk(FkRequest{last_clear.actuation, FkInput::actuation, last_clear.pose});
    const StructuralInterference in = structural_interference(*robot, fk_refused);
    const StructuralInterference out = structural_interference(*robot, fk_clear);
    EXPECT_TRUE(in.interferes());
    EXPECT_LT(in.clearance, 0.0);
    EXPECT_FALSE(out.interferes()) << out.message();
    EXPECT_GE(out.clearance, 0.0);
    shorter.segments = {actuator_move(Vec3(0.30, 0.30, 0.30), last_clear.actuation)};
    return plan_trajectory(*robot, shorter);
  }();
  EXPECT_EQ(clear.status, Status::ok) << clear.message;
}

TEST(PlanInterference, TheShippedFileLeavesTheCheckOff) {
  const auto shipped = test::shipped("cdr");
  ASSERT_FALSE(shipped->description().cdr().interference.structural);
  const Trajectory t = plan_trajectory(*shipped, towards_guideway(kIntoGuideway));
  EXPECT_EQ(t.status, Status::ok) << t.message;
}

}  // namespace
}  // namespace contimo
