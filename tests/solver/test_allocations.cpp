// A solve must not touch the heap (fixed-size Eigen only): counted with a replaced global operator new.
#include <gtest/gtest.h>

#include "contimo/robot_model.hpp"
#include "contimo_test/allocations.hpp"

namespace contimo {
namespace {

std::unique_ptr<RobotModel> load(const char* name) {
  return make_model(load_robot_file(std::string(CONTIMO_SOURCE_ROBOT_DIR) + "/" + name + ".json"));
}

using test::allocations_of;

TEST(Allocations, SuccessfulSolvesAllocateNothing) {
  const auto cdr = load("cdr"), planar = load("planar");
  const Vec3 cdr_target(0.075, 0.0, -0.175), planar_pose(0.05, 0.0, 0.17);
  const Solution a = cdr->ik(IkRequest{cdr_target, std::nullopt});
  const Solution b = planar->ik(IkRequest{planar_pose, std::nullopt});
  ASSERT_EQ(a.status, Status::ok);
  ASSERT_EQ(b.status, Status::ok);
  EXPECT_EQ(allocations_of([&] { (void)cdr->ik(IkRequest{cdr_target, a.actuation}); }), 0);
  EXPECT_EQ(allocations_of([&] { (void)cdr->fk(FkRequest{a.actuation, FkInput::actuation, std::nullopt}); }), 0);
  EXPECT_EQ(allocations_of([&] { (void)cdr->fk(FkRequest{a.actuation, FkInput::actuation, cdr_target}); }), 0);
  EXPECT_EQ(allocations_of([&] { (void)planar->ik(IkRequest{planar_pose, std::nullopt}); }), 0);
  EXPECT_EQ(allocations_of([&] { (void)planar->fk(FkRequest{b.actuation, FkInput::actuation, planar_pose}); }), 0);
  EXPECT_EQ(allocations_of([&] { (void)planar->fk(FkRequest{b.curvature, FkInput::curvature, std::nullopt}); }), 0);
}

TEST(Allocations, TheCounterSeesAnAllocation) {
  EXPECT_GE(allocations_of([] {
    int* volatile p = new int(3);
    delete p;
  }), 1);  // the hook works, so zero above means zero
}

}  // namespace
}  // namespace contimo
