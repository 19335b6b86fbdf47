// The CDR workspace's fast cell method against the reference (WorkspaceRequest::reference): the same cells,
// cell by cell, over designs of the design study's range, with and without the structural interferences and the
// design cuboid, and on a robot that is not its own mirror image (no mirrored rows there).
#include <gtest/gtest.h>

#include <cmath>

#include "contimo/design_study.hpp"
#include "contimo/workspace.hpp"

namespace contimo {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

RobotDescription cdr_file() { return load_robot_file(std::string(CONTIMO_SOURCE_ROBOT_DIR) + "/cdr.json"); }

// Both methods on one design; the cells, their count and the interference rejections must agree exactly.
void expect_same_cells(const RobotDescription& d, double resolution, bool interference, const std::string& what) {
  const auto model = make_model(d);
  WorkspaceRequest r;
  r.resolution = resolution;
  r.interference = interference;
  r.threads = 2;
  const WorkspaceResult fast = analyse_workspace(*model, r);
  r.reference = true;
  const WorkspaceResult ref = analyse_workspace(*model, r);
  ASSERT_EQ(fast.status, Status::ok) << what;
  ASSERT_EQ(ref.status, Status::ok) << what;
  ASSERT_EQ(fast.inside.size(), ref.inside.size()) << what;
  std::size_t differ = 0;
  for (std::size_t k = 0; k < ref.inside.size(); ++k) differ += fast.inside[k] != ref.inside[k];
  EXPECT_EQ(differ, 0u) << what << ": cells that differ, of " << ref.count << " inside";
  EXPECT_EQ(fast.count, ref.count) << what;
  EXPECT_EQ(fast.rejected_by_interference, ref.rejected_by_interference) << what;
  EXPECT_GT(ref.count, 100u) << what << ": a workspace to compare";
}

TEST(WorkspaceFast, SameCellsAsTheReferenceAcrossTheStudysDesigns) {
  const RobotDescription base = cdr_file();
  DesignStudyRequest study;
  study.sweeps = {{"alpha", 45 * kDeg, 85 * kDeg, 20 * kDeg}, {"L", 0.04, 0.08, 0.04}};
  for (const bool on : {true, false}) {
    RobotDescription b = base;
    std::get<CdrParams>(b.params).interference.structural = on;
    std::get<CdrParams>(b.params).interference.workspace_box = on;
    std::string problem;
    for (const auto& values : design_grid(b, study, problem)) {
      const std::string what = "alpha " + std::to_string(values[0] / kDeg) + " deg, L " + std::to_string(values[1]) +
                               (on ? ", structural + cuboid" : ", tubes only");
      expect_same_cells(design_variant(b, study, values), 0.025, true, what);
    }
  }
}

TEST(WorkspaceFast, SameCellsWithoutInterferenceAndOnAnAsymmetricRobot) {
  RobotDescription d = cdr_file();
  expect_same_cells(d, 0.02, false, "limits only");
  // Attachments turned by 10 deg: the robot is no longer its own mirror image, so every row is evaluated.
  auto& p = std::get<CdrParams>(d.params);
  for (double& a : p.attach_angle) a += 10 * kDeg;
  p.interference.structural = true;
  expect_same_cells(d, 0.02, true, "attachments turned");
}

TEST(WorkspaceFast, TheBuiltDesignsVolumeAt10mmIsTheReferences) {
  // The figure the README reports for alpha = 70 deg, L = 60 mm (structural interferences and cuboid on).
  RobotDescription d = cdr_file();
  std::get<CdrParams>(d.params).interference.structural = true;
  std::get<CdrParams>(d.params).interference.workspace_box = true;
  expect_same_cells(d, 0.01, true, "built design at 10 mm");
}

}  // namespace
}  // namespace contimo
