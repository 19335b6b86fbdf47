// The calibrate/backlash goals and the evaluate input on the wire (calibration_wire.hpp) through wire::validate:
// what a peer may send in motion_spec, and the round trip of the client's JSON.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "contimo_wire/calibration_wire.hpp"
#include "contimo_wire/wire.hpp"

namespace {

using namespace contimo;

contimo_msgs::Request job_start(int32_t kind, const std::string& goal) {
  contimo_msgs::Request r;
  r.client_id("test-1");
  r.op(contimo_msgs::OP_JOB_START);
  r.robot("planar");
  contimo_msgs::JobGoal g;
  g.kind(kind);
  r.job({g});
  r.motion_spec(goal);
  return r;
}

std::string refusal(const contimo_msgs::Request& r) { return wire::validate(r).value_or("(accepted)"); }

const std::string kCsv = "split,dl1,dl2,dl3,m1x,m1y,m2x,m2y,m3x,m3y,x,y,phi\ntrain,0.001,0.002,0,,,,,,,0.01,0,0\n";

TEST(CalibrationWire, GoalsRoundTrip) {
  wire::CalibrateGoal c{kCsv, "m.csv", 5, 0.02}, c2;
  ASSERT_FALSE(wire::parse_calibrate_goal(wire::calibrate_goal_json(c), &c2));
  EXPECT_EQ(c2.measurements, kCsv);
  EXPECT_EQ(c2.source, "m.csv");
  EXPECT_EQ(c2.function, 5);
  EXPECT_EQ(c2.orientation_weight, 0.02);
  wire::BacklashGoal b{0.1, 0.004, MotorParams{2048, {6, 8, 10}}}, b2;
  ASSERT_FALSE(wire::parse_backlash_goal(wire::backlash_goal_json(b), &b2));
  EXPECT_EQ(b2.phi, 0.1);
  EXPECT_EQ(b2.resolution, 0.004);
  ASSERT_TRUE(b2.motor);
  EXPECT_EQ(b2.motor->steps_per_revolution, 2048);
  EXPECT_EQ(b2.motor->min_detectable_steps[2], 10);
  wire::EvaluateInput e{kCsv, "p.csv", "{\"segments\": []}"}, e2;
  ASSERT_FALSE(wire::parse_evaluate_input(wire::evaluate_input_json(e), &e2));
  EXPECT_EQ(e2.plan, e.plan);
  EXPECT_EQ(refusal(job_start(contimo_msgs::JOB_CALIBRATE, wire::calibrate_goal_json(c))), "(accepted)");
  EXPECT_EQ(refusal(job_start(contimo_msgs::JOB_BACKLASH, wire::backlash_goal_json(b))), "(accepted)");
}

TEST(CalibrationWire, ValidateRefusesWhatAPeerMustNotSend) {
  const std::pair<int32_t, std::string> cases[] = {
      {contimo_msgs::JOB_CALIBRATE, ""},
      {contimo_msgs::JOB_CALIBRATE, "not json"},
      {contimo_msgs::JOB_CALIBRATE, "[1, 2]"},
      {contimo_msgs::JOB_CALIBRATE, "{\"source\": \"m.csv\"}"},                        // no measurements
      {contimo_msgs::JOB_CALIBRATE, "{\"measurements\": 7}"},
      {contimo_msgs::JOB_CALIBRATE, "{\"measurements\": \"x\", \"function\": 14}"},
      {contimo_msgs::JOB_CALIBRATE, "{\"measurements\": \"x\", \"function\": 2.5}"},
      {contimo_msgs::JOB_CALIBRATE, "{\"measurements\": \"x\", \"orientation_weight\": -1}"},
      {contimo_msgs::JOB_CALIBRATE, "{\"measurements\": \"x\", \"typo\": 1}"},
      {contimo_msgs::JOB_BACKLASH, "{\"resolution\": 1e-5}"},                          // 10^9 cells
      {contimo_msgs::JOB_BACKLASH, "{\"resolution\": 1e400}"},
      {contimo_msgs::JOB_BACKLASH, "{\"phi\": \"0\"}"},
      {contimo_msgs::JOB_BACKLASH, "{\"motor\": {\"steps_per_revolution\": 2048}}"},
      {contimo_msgs::JOB_BACKLASH, "{\"motor\": {\"steps_per_revolution\": 1e12, \"min_detectable_steps\": [1, 2, 3]}}"},
      {contimo_msgs::JOB_BACKLASH, "{\"motor\": {\"steps_per_revolution\": 2048, \"min_detectable_steps\": [1, 2]}}"},
      {contimo_msgs::JOB_BACKLASH, "{\"motor\": {\"steps_per_revolution\": 2048, \"min_detectable_steps\": [1, -2, 3]}}"},
      {3, "{}"},                                                                      // unknown kind
  };
  for (const auto& [kind, goal] : cases)
    EXPECT_NE(refusal(job_start(kind, goal)), "(accepted)") << kind << " " << goal;
  // Over 64 KiB: refused before parsing, with what to do instead.
  const std::string big = wire::calibrate_goal_json({std::string(70000, 'x'), "big.csv", 0, 0.0});
  const std::string why = refusal(job_start(contimo_msgs::JOB_CALIBRATE, big));
  EXPECT_NE(why.find("more than 65536"), std::string::npos) << why;
}

TEST(CalibrationWire, EvaluateIsAnAppendedRequestAndJobFeedbackStaysAReply) {
  contimo_msgs::Request r;
  r.client_id("test-1");
  r.op(contimo_msgs::OP_EVALUATE);
  r.robot("planar");
  EXPECT_NE(refusal(r).find("evaluate: the goal (JSON in motion_spec) is missing"), std::string::npos);
  r.motion_spec(wire::evaluate_input_json({kCsv, "p.csv", ""}));
  EXPECT_EQ(refusal(r), "(accepted)");
  EXPECT_STREQ(wire::to_string(contimo_msgs::OP_EVALUATE), "evaluate");
  EXPECT_EQ(wire::parse_operation("evaluate"), contimo_msgs::OP_EVALUATE);
  r.op(contimo_msgs::OP_JOB_FEEDBACK);
  EXPECT_NE(refusal(r).find("never a request"), std::string::npos);
  r.op(static_cast<contimo_msgs::Operation>(wire::operation_count));
  EXPECT_NE(refusal(r).find("unknown operation"), std::string::npos);
}

}  // namespace
