// Eq. 10: |J| dq with dq_i = 2 pi r_act,i n_S,i / n_spr, checked against a finite-difference Jacobian of FK;
// the map's maximum is its largest cell.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "contimo/backlash.hpp"
#include "contimo_test/robots.hpp"

namespace contimo {
namespace {

RobotDescription with_motors() {
  RobotDescription d = load_robot_file(test::robot_path("planar"));
  std::get<PlanarParams>(d.params).motor = MotorParams{2048, {6, 8, 10}};
  return d;
}

TEST(Backlash, ErrorAtAPoseIsAbsJacobianTimesTheLostTendonTravel) {
  const RobotDescription d = with_motors();
  const auto m = make_model(d);
  const Vec3 pose(0.02, -0.03, 0.05);
  const Solution s = m->ik(IkRequest{pose, std::nullopt});
  ASSERT_EQ(s.status, Status::ok);
  const auto e = backlash_error(d, s);
  ASSERT_TRUE(e);
  // dq by hand: 2 pi 0.010 m n_S / 2048.
  const Vec3 dq = 2 * test::kPi * 0.010 * Vec3(6, 8, 10) / 2048;
  EXPECT_NEAR((backlash_displacement(d.planar(), *d.planar().motor) - dq).norm(), 0.0, 1e-18);
  // J by central differences of FK over dl, independent of the model's analytic Jacobian.
  Mat3 j;
  const double h = 1e-7;
  for (int i = 0; i < 3; ++i) {
    Vec3 a = s.actuation, b = s.actuation;
    a(i) += h;
    b(i) -= h;
    j.col(i) = (m->fk(FkRequest{a, FkInput::actuation, pose}).pose - m->fk(FkRequest{b, FkInput::actuation, pose}).pose) / (2 * h);
  }
  const Vec3 expected = j.cwiseAbs() * dq;
  EXPECT_LT((*e - expected).norm(), 1e-6 * expected.norm());
  // No motors, no estimate.
  EXPECT_FALSE(backlash_error(load_robot_file(test::robot_path("planar")), s));
}

TEST(Backlash, MapMarksItsLargestCellAndRefusesWithoutMotors) {
  const auto m = make_model(with_motors());
  BacklashOptions o;
  o.resolution = 0.005;
  const BacklashMap map = backlash_map(*m, o);
  ASSERT_GT(map.cells.size(), 100u);
  ASSERT_GE(map.worst, 0);
  double largest = 0.0;
  for (const BacklashCell& c : map.cells) largest = std::max(largest, c.position);
  EXPECT_EQ(map.cells[static_cast<std::size_t>(map.worst)].position, largest);
  const std::string csv = backlash_csv(map);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "x,y,phi,dx,dy,dphi,position_error,near_singular");
  EXPECT_EQ(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')), map.cells.size() + 1);
  const auto plain = test::shipped("planar");
  try {
    backlash_map(*plain, o);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("has no motor parameters"));
  }
  o.motor = MotorParams{2048, {1, 1, 1}};
  EXPECT_GT(backlash_map(*plain, o).cells.size(), 100u);
}

}  // namespace
}  // namespace contimo
