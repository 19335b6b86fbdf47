// Design studies (contimo/design_study.hpp): the designs a sweep makes, what each design keeps fixed, that a
// design's measure is the workspace of its own robot, the optimum, determinism across threads and cancellation.
#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "contimo/design_study.hpp"

namespace contimo {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

RobotDescription file(const char* name) {
  return load_robot_file(std::string(CONTIMO_SOURCE_ROBOT_DIR) + "/" + name + ".json");
}

DesignStudyRequest cdr_request(double res) {
  DesignStudyRequest r;
  r.sweeps = {{"alpha", 60 * kDeg, 80 * kDeg, 10 * kDeg}, {"L", 0.05, 0.07, 0.01}};
  r.resolution = res;
  return r;
}

TEST(DesignStudy, SweepValuesIncludeBothEndsAndTheGridIsTheirProduct) {
  EXPECT_EQ(DesignSweep({"L", 0.040, 0.080, 0.001}).values().size(), 41u);
  EXPECT_NEAR(DesignSweep({"L", 0.040, 0.080, 0.001}).values().back(), 0.080, 1e-12);
  EXPECT_EQ(DesignSweep({"alpha", 45 * kDeg, 85 * kDeg, 1 * kDeg}).values().size(), 41u);
  EXPECT_TRUE(DesignSweep({"L", 0.08, 0.04, 0.001}).values().empty());
  EXPECT_TRUE(DesignSweep({"L", 0.04, 0.08, 0.0}).values().empty());
  std::string problem;
  const auto grid = design_grid(file("cdr"), cdr_request(0.02), problem);
  ASSERT_EQ(grid.size(), 9u) << problem;
  EXPECT_NEAR(grid[1][0], 60 * kDeg, 1e-12);  // the last sweep runs fastest
  EXPECT_NEAR(grid[1][1], 0.06, 1e-12);
  DesignStudyRequest bad = cdr_request(0.02);
  bad.sweeps[1].name = "r_base";
  EXPECT_TRUE(design_grid(file("cdr"), bad, problem).empty());
  EXPECT_NE(problem.find("r_base"), std::string::npos) << problem;
  bad.sweeps[1].name = "alpha";
  EXPECT_TRUE(design_grid(file("cdr"), bad, problem).empty());
  EXPECT_NE(problem.find("twice"), std::string::npos) << problem;
}

TEST(DesignStudy, CdrVariantKeepsTheSlidersLowestReachTravelAndTubeOrTranslatorLength) {
  const RobotDescription base = file("cdr");
  const CdrParams& b = base.cdr();
  DesignStudyRequest r = cdr_request(0.02);
  const CdrParams v = design_variant(base, r, {80 * kDeg, 0.05}).cdr();
  EXPECT_DOUBLE_EQ(v.inclination, 80 * kDeg);
  EXPECT_DOUBLE_EQ(v.chain_inclination[2], 80 * kDeg);
  EXPECT_NEAR(v.q_min * std::cos(v.inclination), b.q_min * std::cos(b.inclination), 1e-12);  // d_op,min
  EXPECT_NEAR(v.q_max - v.q_min, b.q_max - b.q_min, 1e-12);
  EXPECT_DOUBLE_EQ(v.joint_length, 0.05);
  EXPECT_DOUBLE_EQ(v.tube_length, b.tube_length);
  r.hold = CdrHold::translator_length;
  const CdrParams t = design_variant(base, r, {80 * kDeg, 0.05}).cdr();
  EXPECT_NEAR(2 * t.joint_length + t.tube_length, 2 * b.joint_length + b.tube_length, 1e-12);
  EXPECT_THROW(design_variant(base, r, {95 * kDeg, 0.05}), std::invalid_argument);
  // The base design itself comes back unchanged (Table 1: alpha = 70 deg, L = 60 mm).
  const CdrParams same = design_variant(base, cdr_request(0.02), {b.inclination, b.joint_length}).cdr();
  EXPECT_NEAR(same.q_min, b.q_min, 1e-12);
  EXPECT_NEAR(same.q_max, b.q_max, 1e-12);
}

TEST(DesignStudy, EachMeasureIsItsOwnRobotsWorkspaceAndTheOptimumIsTheLargest) {
  const RobotDescription base = file("cdr");
  DesignStudyRequest r = cdr_request(0.025);
  r.threads = 2;
  const DesignStudyResult s = run_design_study(base, r);
  ASSERT_EQ(s.status, Status::ok) << s.message;
  ASSERT_EQ(s.designs.size(), 9u);
  ASSERT_GE(s.optimum, 0);
  for (const DesignPoint& d : s.designs) {
    ASSERT_EQ(d.status, Status::ok) << d.message;
    EXPECT_LE(d.measure, s.designs[static_cast<std::size_t>(s.optimum)].measure);
  }
  // Design 4 (alpha 70 deg, L 60 mm) analysed directly.
  WorkspaceRequest w;
  w.resolution = r.resolution;
  const WorkspaceResult direct = analyse_workspace(*make_model(design_variant(base, r, s.designs[4].values)), w);
  EXPECT_DOUBLE_EQ(direct.measure, s.designs[4].measure);
  EXPECT_GT(direct.measure, 0.0);
  // Designs differ: the study is not returning one number nine times.
  EXPECT_NE(s.designs.front().measure, s.designs.back().measure);
  r.threads = 1;
  const DesignStudyResult one = run_design_study(base, r);
  for (std::size_t i = 0; i < s.designs.size(); ++i) EXPECT_EQ(one.designs[i].measure, s.designs[i].measure);
}

TEST(DesignStudy, PlanarAreaShrinksOrGrowsWithTheBaseRadiusAndKeepsBoundaries) {
  DesignStudyRequest r;
  r.sweeps = {{"r_base", 0.20, 0.35, 0.05}};
  r.resolution = 0.005;
  const DesignStudyResult s = run_design_study(file("planar"), r);
  ASSERT_EQ(s.status, Status::ok) << s.message;
  ASSERT_EQ(s.designs.size(), 4u);
  for (const DesignPoint& d : s.designs) {
    EXPECT_EQ(d.status, Status::ok);
    if (d.measure > 0.0) {
      EXPECT_FALSE(d.boundary.empty());
    }
  }
  EXPECT_NE(s.designs.front().measure, s.designs.back().measure);
  // The shipped r_Base (285 mm) analysed directly equals its design's area.
  r.sweeps = {{"r_base", 0.285, 0.285, 0.005}};
  const DesignStudyResult one = run_design_study(file("planar"), r);
  WorkspaceRequest w;
  w.resolution = r.resolution;
  ASSERT_EQ(one.designs.size(), 1u);
  EXPECT_DOUBLE_EQ(one.designs[0].measure, analyse_workspace(*make_model(file("planar")), w).measure);
}

TEST(DesignStudy, CancelStopsTheStudy) {
  std::atomic<bool> cancel{false};
  DesignStudyRequest r = cdr_request(0.005);  // minutes of work uncancelled
  std::thread t([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    cancel = true;
  });
  const auto t0 = std::chrono::steady_clock::now();
  const DesignStudyResult s = run_design_study(file("cdr"), r, &cancel);
  t.join();
  EXPECT_EQ(s.status, Status::cancelled);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
}

// A study cut into slices (one per daemon, when spread) and merged is the study: the same designs in the same
// order, bit for bit, and the same optimum; a slice of more slices than designs is empty; a gap or a repeat is
// caught by the merge.
TEST(DesignStudy, SlicesMergeIntoTheWholeStudy) {
  DesignStudyRequest r = cdr_request(0.02);
  const RobotDescription base = file("cdr");
  const DesignStudyResult whole = run_design_study(base, r);
  ASSERT_EQ(whole.status, Status::ok) << whole.message;
  for (std::size_t count : {1u, 2u, 4u, 12u}) {
    std::vector<DesignStudyResult> slices;
    for (std::size_t k = 0; k < count; ++k) {
      r.slice_index = k;
      r.slice_count = count;
      slices.push_back(run_design_study(base, r));
      ASSERT_EQ(slices.back().status, Status::ok) << slices.back().message;
      for (const DesignPoint& d : slices.back().designs) EXPECT_EQ(d.index % count, k);
    }
    const DesignStudyResult merged = merge_design_slices(slices, whole.designs.size());
    ASSERT_EQ(merged.status, Status::ok) << merged.message;
    ASSERT_EQ(merged.designs.size(), whole.designs.size());
    for (std::size_t i = 0; i < whole.designs.size(); ++i) {
      EXPECT_EQ(merged.designs[i].index, i);
      EXPECT_EQ(merged.designs[i].values, whole.designs[i].values);
      EXPECT_EQ(merged.designs[i].measure, whole.designs[i].measure);
      EXPECT_EQ(merged.designs[i].cells, whole.designs[i].cells);
    }
    EXPECT_EQ(merged.optimum, whole.optimum);
    if (count == 12) {
      EXPECT_TRUE(slices.back().designs.empty());  // 9 designs: slices 9..11 have none
    }
    if (count == 2) {
      EXPECT_NE(merge_design_slices({slices[0]}, whole.designs.size()).message.find("missing"), std::string::npos);
      EXPECT_NE(merge_design_slices({slices[0], slices[0], slices[1]}, whole.designs.size()).message.find("repeated"),
                std::string::npos);
    }
  }
  r.slice_index = 2;
  r.slice_count = 2;
  EXPECT_EQ(run_design_study(base, r).status, Status::invalid_request);
}

// A cell limit refuses each design whose grid is larger, with the count.
TEST(DesignStudy, ACellLimitRefusesTheDesignsOverIt) {
  DesignStudyRequest r = cdr_request(0.02);
  const DesignStudyResult free = run_design_study(file("cdr"), r);
  ASSERT_EQ(free.status, Status::ok);
  // A limit of one cell refuses every design, with the count; a limit above every grid changes nothing.
  r.max_cells = 1;
  const DesignStudyResult tight = run_design_study(file("cdr"), r);
  ASSERT_EQ(tight.status, Status::ok);
  for (const DesignPoint& d : tight.designs) {
    EXPECT_EQ(d.status, Status::invalid_request);
    EXPECT_NE(d.message.find("more than the limit of 1 cells"), std::string::npos) << d.message;
  }
  EXPECT_EQ(tight.optimum, -1);
  r.max_cells = 1u << 30;
  const DesignStudyResult loose = run_design_study(file("cdr"), r);
  for (std::size_t i = 0; i < loose.designs.size(); ++i) EXPECT_EQ(loose.designs[i].measure, free.designs[i].measure);
}

// The robot file's structural and Omega_initial switches, overridden per study, reach every design.
TEST(DesignStudy, StructuralAndBoxOverridesReachEveryDesign) {
  DesignStudyRequest r = cdr_request(0.02);
  r.structural = true;
  r.workspace_box = true;
  const RobotDescription d = design_variant(file("cdr"), r, {70 * kDeg, 0.06});
  EXPECT_TRUE(d.cdr().interference.structural);
  EXPECT_TRUE(d.cdr().interference.workspace_box);
  r.structural = false;
  r.workspace_box = false;
  const RobotDescription e = design_variant(file("cdr"), r, {70 * kDeg, 0.06});
  EXPECT_FALSE(e.cdr().interference.structural);
  EXPECT_FALSE(e.cdr().interference.workspace_box);
}

}  // namespace
}  // namespace contimo
