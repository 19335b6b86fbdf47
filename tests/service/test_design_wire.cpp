// The design job's goal and result on the wire (design_wire.hpp) through wire::validate: what a peer may send in
// motion_spec, the round trip of the client's goal, and a result read back only when it has the shape it must.
#include <gtest/gtest.h>

#include "contimo_wire/design_wire.hpp"
#include "contimo_wire/wire.hpp"

namespace {

using namespace contimo;

contimo_msgs::Request design_start(const std::string& goal) {
  contimo_msgs::Request r;
  r.client_id("test-1");
  r.op(contimo_msgs::OP_JOB_START);
  r.robot("cdr");
  contimo_msgs::JobGoal g;
  g.kind(contimo_msgs::JOB_DESIGN);
  r.job({g});
  r.motion_spec(goal);
  return r;
}

std::string refusal(const std::string& goal) { return wire::validate(design_start(goal)).value_or("(accepted)"); }

TEST(DesignWire, GoalRoundTrips) {
  wire::DesignGoal g;
  g.study.sweeps = {{"alpha", 0.8, 1.4, 0.1}, {"L", 0.04, 0.08, 0.01}};
  g.study.resolution = 0.02;
  g.study.phi = 0.1;
  g.study.interference = false;
  g.study.structural = true;
  g.study.hold = CdrHold::translator_length;
  g.study.slice_index = 1;
  g.study.slice_count = 3;
  g.alpha_shapes = true;
  g.alpha = 0.004;
  wire::DesignGoal back;
  ASSERT_FALSE(wire::parse_design_goal(wire::design_goal_json(g), &back));
  ASSERT_EQ(back.study.sweeps.size(), 2u);
  EXPECT_EQ(back.study.sweeps[1].name, "L");
  EXPECT_EQ(back.study.sweeps[0].step, 0.1);
  EXPECT_EQ(back.study.resolution, 0.02);
  EXPECT_EQ(back.study.phi, 0.1);
  EXPECT_FALSE(back.study.interference);
  EXPECT_EQ(back.study.structural, std::optional<bool>(true));
  EXPECT_FALSE(back.study.workspace_box);  // not given: the robot file's
  EXPECT_EQ(back.study.hold, CdrHold::translator_length);
  EXPECT_EQ(back.study.slice_index, 1u);
  EXPECT_EQ(back.study.slice_count, 3u);
  EXPECT_TRUE(back.alpha_shapes);
  EXPECT_EQ(back.alpha, 0.004);
  EXPECT_EQ(refusal(wire::design_goal_json(g)), "(accepted)");
  // The least goal: one sweep, every other key the default (resolution 0: the robot's default, set by the job).
  wire::DesignGoal least;
  ASSERT_FALSE(wire::parse_design_goal(R"({"sweeps": [{"name": "r_base", "from": 0.2, "to": 0.3, "step": 0.05}]})", &least));
  EXPECT_EQ(least.study.resolution, 0.0);
  EXPECT_TRUE(least.study.interference);
  EXPECT_EQ(least.study.slice_count, 1u);
}

TEST(DesignWire, ValidateRefusesWhatAPeerMustNotSend) {
  const std::string sweep = R"({"name": "L", "from": 0.04, "to": 0.08, "step": 0.01})";
  const std::string cases[] = {
      "",
      "not json",
      "[1]",
      "{}",                                                                   // no sweeps
      R"({"sweeps": []})",
      R"({"sweeps": [)" + sweep + "," + sweep + "," + sweep + "]}",            // three
      R"({"sweeps": [7]})",
      R"({"sweeps": [{"name": "L", "from": 0.04, "to": 0.08}]})",             // no step
      R"({"sweeps": [{"name": "L", "from": 0.04, "to": 0.08, "step": 0}]})",
      R"({"sweeps": [{"name": "L", "from": 0.08, "to": 0.04, "step": 0.01}]})",
      R"({"sweeps": [{"name": "L", "from": 0.04, "to": 1e400, "step": 0.01}]})",
      R"({"sweeps": [{"name": "L", "from": 0, "to": 100, "step": 1e-9}]})",     // 10^11 designs
      R"({"sweeps": [{"name": "L", "from": 0, "to": 1, "step": 0.001}, {"name": "alpha", "from": 0, "to": 1, "step": 0.01}]})",  // 100 100
      R"({"sweeps": [{"name": 5, "from": 0, "to": 1, "step": 0.5}]})",
      R"({"sweeps": [{"name": "L", "from": 0, "to": 1, "step": 0.5, "extra": 1}]})",
      R"({"sweeps": [)" + sweep + R"(], "resolution": 1e-5})",
      R"({"sweeps": [)" + sweep + R"(], "resolution": "fine"})",
      R"({"sweeps": [)" + sweep + R"(], "phi": 1e9})",
      R"({"sweeps": [)" + sweep + R"(], "interference": 1})",
      R"({"sweeps": [)" + sweep + R"(], "hold": "both"})",
      R"({"sweeps": [)" + sweep + R"(], "method": "magic"})",
      R"({"sweeps": [)" + sweep + R"(], "alpha": 0})",
      R"({"sweeps": [)" + sweep + R"(], "slice": [2, 2]})",
      R"({"sweeps": [)" + sweep + R"(], "slice": [0, 0]})",
      R"({"sweeps": [)" + sweep + R"(], "slice": [0, 1000]})",
      R"({"sweeps": [)" + sweep + R"(], "slice": [-1, 2]})",
      R"({"sweeps": [)" + sweep + R"(], "slice": [0.5, 2]})",
      R"({"sweeps": [)" + sweep + R"(], "unknown": 1})",
  };
  for (const std::string& goal : cases) {
    const std::string why = refusal(goal);
    EXPECT_NE(why, "(accepted)") << goal;
    EXPECT_EQ(why.rfind("job_start", 0), 0u) << why;
  }
}

TEST(DesignWire, ResultRoundTripsAndAMalformedOneIsRefused) {
  DesignStudyResult r;
  r.status = Status::ok;
  r.robot = RobotType::planar;
  r.names = {"r_base"};
  r.elapsed_s = 1.5;
  DesignPoint a;
  a.index = 4;
  a.values = {0.25};
  a.measure = 0.017084;
  a.cells = 4271;
  a.status = Status::ok;
  a.boundary = {{0.1, -0.2}, {0.3, 0.4}};
  DesignPoint b = a;
  b.index = 6;
  b.values = {0.3};
  b.measure = 0.03;
  b.boundary.clear();
  r.designs = {a, b};
  std::string problem;
  const auto back = wire::design_result_of(wire::design_result_json(r), problem);
  ASSERT_TRUE(back) << problem;
  EXPECT_EQ(back->robot, RobotType::planar);
  EXPECT_EQ(back->names, r.names);
  ASSERT_EQ(back->designs.size(), 2u);
  EXPECT_EQ(back->designs[0].index, 4u);
  EXPECT_EQ(back->designs[0].measure, a.measure);
  EXPECT_EQ(back->designs[0].cells, a.cells);
  ASSERT_EQ(back->designs[0].boundary.size(), 2u);
  EXPECT_EQ(back->designs[0].boundary[1].y(), 0.4);
  EXPECT_TRUE(back->designs[1].boundary.empty());
  EXPECT_EQ(back->optimum, 1);
  for (const char* bad : {"", "[]", R"({"robot": "delta", "names": [], "elapsed_s": 0, "designs": []})",
                          R"({"robot": "cdr", "names": ["L"], "elapsed_s": 0, "designs": [{"index": 0}]})",
                          R"({"robot": "cdr", "names": ["L"], "elapsed_s": 0, "designs": [{"index": 0, "values": [1, 2],
                              "measure": 0, "cells": 0, "rejected_by_interference": 0, "status": 0, "message": ""}]})",
                          R"({"robot": "cdr", "names": ["L"], "elapsed_s": 0, "designs": [{"index": 0, "values": [1],
                              "measure": 0, "cells": 0, "rejected_by_interference": 0, "status": 999, "message": ""}]})"}) {
    problem.clear();
    EXPECT_FALSE(wire::design_result_of(bad, problem)) << bad;
    EXPECT_FALSE(problem.empty());
  }
}

}  // namespace
