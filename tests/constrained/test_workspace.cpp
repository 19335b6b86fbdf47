// Workspace analysis: the CDR paper's volume, determinism, progress and cancellation.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "contimo/robot_description.hpp"
#include "contimo/workspace.hpp"

namespace contimo {
namespace {

std::unique_ptr<RobotModel> load(const char* name) {
  return make_model(load_robot_file(std::string(CONTIMO_SOURCE_ROBOT_DIR) + "/" + name + ".json"));
}

TEST(Workspace, CdrVolumeIsThePapersWithinThreePercent) {
  auto m = load("cdr");
  WorkspaceRequest r;
  r.resolution = 0.01;  // coarse for a short test; the 5 mm figure is the benchmark's
  r.threads = 2;
  const WorkspaceResult w = analyse_workspace(*m, r);
  ASSERT_EQ(w.status, Status::ok);
  EXPECT_NEAR(w.measure * 1e9, 9.47e7, 0.03 * 9.47e7);
}

TEST(Workspace, ResultsDoNotDependOnTheThreadCount) {
  auto m = load("cdr");
  WorkspaceRequest r;
  r.resolution = 0.02;
  r.threads = 1;
  const WorkspaceResult a = analyse_workspace(*m, r);
  r.threads = 2;
  const WorkspaceResult b = analyse_workspace(*m, r);
  EXPECT_EQ(a.inside, b.inside);
  EXPECT_GT(a.count, 0u);
}

TEST(Workspace, InterferenceNeverAddsVolume) {
  auto m = load("cdr");
  WorkspaceRequest r;
  r.resolution = 0.02;
  r.interference = false;
  const WorkspaceResult off = analyse_workspace(*m, r);
  r.interference = true;
  const WorkspaceResult on = analyse_workspace(*m, r);
  EXPECT_LE(on.count, off.count);
  EXPECT_EQ(on.count + on.rejected_by_interference, off.count);
}

TEST(Workspace, PlanarAreaHasABoundaryAndContainsThePaperCircle) {
  auto m = load("planar");
  WorkspaceRequest r;
  r.resolution = 0.002;
  const WorkspaceResult w = analyse_workspace(*m, r);
  ASSERT_EQ(w.status, Status::ok);
  EXPECT_GT(w.measure, 3.14159 * 0.05 * 0.05);  // the planar paper's 50 mm circle lies inside
  EXPECT_FALSE(w.boundary().empty());
  EXPECT_NE(workspace_svg(w).find("<rect"), std::string::npos);
  EXPECT_EQ(workspace_csv(w).rfind("x,y\n", 0), 0u);
}

TEST(Workspace, ProgressAtLeastOnceASecondAndCancelWithin100ms) {
  auto m = load("cdr");
  WorkspaceRequest r;
  r.resolution = 0.004;  // long enough to cancel mid-way
  std::atomic<bool> cancel{false};
  std::vector<double> stamps;
  std::chrono::steady_clock::time_point cancelled_at;
  std::thread canceller([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(1200));
    cancelled_at = std::chrono::steady_clock::now();
    cancel = true;
  });
  const WorkspaceResult w = analyse_workspace(*m, r, &cancel, [&](const WorkspaceProgress& p) {
    stamps.push_back(p.elapsed_s);
  });
  const auto returned = std::chrono::steady_clock::now();
  canceller.join();
  EXPECT_EQ(w.status, Status::cancelled);
  EXPECT_LT(std::chrono::duration<double>(returned - cancelled_at).count(), 0.1);
  ASSERT_GE(stamps.size(), 2u);
  for (std::size_t k = 1; k < stamps.size(); ++k) EXPECT_LT(stamps[k] - stamps[k - 1], 1.0);
}

TEST(Workspace, BadResolutionIsRejected) {
  auto m = load("planar");
  WorkspaceRequest r;
  r.resolution = 0.0;
  EXPECT_EQ(analyse_workspace(*m, r).status, Status::invalid_request);
}

}  // namespace
}  // namespace contimo
