// Specs that arrive over the wire may be finite yet absurd: the planner refuses them before sampling, without
// overflowing a length or a sample count.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "contimo_test/robots.hpp"
#include "contimo/trajectory.hpp"

namespace contimo {
namespace {

TEST(PlannerBounds, AnOverflowingPathLengthIsRefused) {
  const auto cdr = test::shipped("cdr");
  MotionSpec spec;
  spec.v_max = 0.4;
  spec.a_max = 4;
  spec.segments = {arc({0, 0}, 0.05, 0.0, 6.283185307179586e300, -0.2, -0.2)};  // 1e300 turns
  const Trajectory t = plan_trajectory(*cdr, spec);
  EXPECT_EQ(t.status, Status::invalid_request);
  EXPECT_EQ(t.failure, CheckKind::invalid_spec);
  EXPECT_THAT(t.message, ::testing::HasSubstr("path length overflows"));
  EXPECT_TRUE(t.samples.empty());
}

TEST(PlannerBounds, ASampleCountBeyondAnySizeIsRefusedNotConverted) {
  const auto cdr = test::shipped("cdr");
  MotionSpec spec;
  spec.v_max = 1e-300;  // 5e298 s for 5 cm
  spec.a_max = 4;
  spec.segments = {line(Vec3(0, 0, -0.2), Vec3(0.05, 0, -0.2))};
  const Trajectory t = plan_trajectory(*cdr, spec);
  EXPECT_EQ(t.status, Status::invalid_request);
  EXPECT_THAT(t.message, ::testing::HasSubstr("samples, more than the limit of 200000"));
  spec.v_max = 0.4;
  spec.max_samples = 10;  // the limit itself: 10 samples pass, the 11th does not
  spec.cycle_time = 0.2;
  const Trajectory ok = plan_trajectory(*cdr, spec);
  ASSERT_EQ(ok.status, Status::ok) << ok.message;
  EXPECT_LE(ok.samples.size(), 10u);
  spec.cycle_time = 0.01;
  EXPECT_THAT(plan_trajectory(*cdr, spec).message, ::testing::HasSubstr("more than the limit of 10"));
}

}  // namespace
}  // namespace contimo
