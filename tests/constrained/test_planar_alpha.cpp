// The planar paper's workspace method (alpha shapes of leg point clouds, CGAL) against the grid method, and as the
// design study's measure.
#include <gtest/gtest.h>

#include <cstdio>

#include "contimo/planar_alpha_workspace.hpp"
#include "contimo/robot_registry.hpp"
#include "contimo/workspace.hpp"

namespace contimo {
namespace {

RobotDescription planar_file() { return load_robot_file(std::string(CONTIMO_SOURCE_ROBOT_DIR) + "/planar.json"); }

TEST(PlanarAlpha, AgreesWithTheGridMethodAndEveryShapePointIsReachable) {
  const auto model = make_model(planar_file());
  const AlphaWorkspaceResult a = planar_alpha_workspace(*model, AlphaWorkspaceRequest{});
  ASSERT_EQ(a.status, Status::ok) << a.message;
  WorkspaceRequest g;
  g.resolution = 0.002;
  g.threads = 2;
  const WorkspaceResult grid = analyse_workspace(*model, g);
  ASSERT_EQ(grid.status, Status::ok) << grid.message;
  std::printf("alpha shapes: %.0f mm^2 (legs %.0f, %.0f, %.0f mm^2; %zu of %zu + %zu + %zu points), grid: %.0f mm^2, %.2f s\n",
              a.area * 1e6, a.leg_area[0] * 1e6, a.leg_area[1] * 1e6, a.leg_area[2] * 1e6, a.points, a.leg_points[0],
              a.leg_points[1], a.leg_points[2], grid.measure * 1e6, a.elapsed_s);
  // The intersection lies in every leg's shape.
  for (double leg : a.leg_area) EXPECT_LE(a.area, leg);
  // Both methods measure the same set (the three chains' reach within their limits); they differ by the
  // boundary: grid cells half in, alpha disks bridging the joint grid's gaps.
  EXPECT_NEAR(a.area, grid.measure, 0.05 * grid.measure);
  // The boundary points are sampled configurations of one leg lying in the other legs' shapes; those shapes
  // bridge gaps of up to 2 alpha, so a boundary point may be just beyond another leg's reach (7 % here), but
  // not by more than that: one within 2 alpha inwards solves.
  ASSERT_FALSE(a.boundary.empty());
  int solved = 0, near = 0;
  for (const Eigen::Vector2d& b : a.boundary) {
    const bool ok = model->ik(IkRequest{Vec3(b.x(), b.y(), 0.0), std::nullopt}).status == Status::ok;
    solved += ok;
    const Eigen::Vector2d inwards = b - 2.0 * AlphaWorkspaceRequest{}.alpha * b.normalized();
    near += ok || model->ik(IkRequest{Vec3(inwards.x(), inwards.y(), 0.0), std::nullopt}).status == Status::ok;
  }
  EXPECT_GE(solved, static_cast<int>(0.9 * static_cast<double>(a.boundary.size())));
  EXPECT_EQ(near, static_cast<int>(a.boundary.size()));
}

TEST(PlanarAlpha, RefusesTheCdrAndBadRequestsAndCancels) {
  const auto cdr = make_model(load_robot_file(std::string(CONTIMO_SOURCE_ROBOT_DIR) + "/cdr.json"));
  EXPECT_EQ(planar_alpha_workspace(*cdr, AlphaWorkspaceRequest{}).status, Status::invalid_request);
  const auto planar = make_model(planar_file());
  AlphaWorkspaceRequest bad;
  bad.alpha = -1.0;
  EXPECT_EQ(planar_alpha_workspace(*planar, bad).status, Status::invalid_request);
  std::atomic<bool> stop{true};
  EXPECT_EQ(planar_alpha_workspace(*planar, AlphaWorkspaceRequest{}, &stop).status, Status::cancelled);
}

TEST(PlanarAlpha, IsTheDesignStudysMeasureOnRequest) {
  DesignStudyRequest r;
  r.sweeps = {DesignSweep{"r_base", 0.27, 0.29, 0.02}};
  AlphaWorkspaceRequest coarse;  // 2 deg joint grids (points ~11 mm apart at most) and a 10 mm disk: fast
  coarse.joint_step *= 2.0;
  coarse.alpha = 0.010;
  r.measure = alpha_shape_measure(coarse);
  r.threads = 2;
  const DesignStudyResult s = run_design_study(planar_file(), r);
  ASSERT_EQ(s.status, Status::ok) << s.message;
  ASSERT_EQ(s.designs.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    ASSERT_EQ(s.designs[k].status, Status::ok) << s.designs[k].message;
    // Each design's figure is the method's own for that design's description.
    const auto m = make_model(design_variant(planar_file(), r, s.designs[k].values));
    EXPECT_EQ(s.designs[k].measure, planar_alpha_workspace(*m, coarse).area);
    EXPECT_GT(s.designs[k].measure, 0.0);
  }
}

}  // namespace
}  // namespace contimo
