// Robot files: the shipped ones load; every kind of malformed file is refused with file, key and problem.
#include <gtest/gtest.h>
#include <functional>

#include <fstream>
#include <nlohmann/json.hpp>

#include "contimo/robot_registry.hpp"
#include "contimo_test/robots.hpp"

namespace contimo {
namespace {

using nlohmann::json;

json shipped_json(const std::string& name) {
  std::ifstream in(test::robot_path(name));
  return json::parse(in, nullptr, true, /*ignore_comments=*/true);
}

// Applies an edit to a shipped file and expects the loader's message to match `pattern`.
void expect_rejected(const std::string& robot, const std::function<void(json&)>& edit, const std::string& pattern) {
  json j = shipped_json(robot);
  edit(j);
  try {
    parse_robot_description(j.dump(), "edited.json");
    FAIL() << "accepted a bad file; expected: " << pattern;
  } catch (const RobotFileError& e) {
    EXPECT_THAT(e.what(), ::testing::MatchesRegex(pattern)) << e.what();
  }
}

TEST(RobotFile, ShippedRobotsLoadWithTheirModelsParameters) {
  const RobotDescription cdr = load_robot_file(test::robot_path("cdr"));
  EXPECT_EQ(cdr.name, "cdr");
  EXPECT_EQ(cdr.type, RobotType::cdr);
  EXPECT_NEAR(cdr.cdr().inclination, 70 * test::kDeg, 1e-15);
  EXPECT_DOUBLE_EQ(cdr.cdr().q_min, 0.190);
  EXPECT_DOUBLE_EQ(cdr.cdr().q_max, 0.490);
  EXPECT_DOUBLE_EQ(cdr.cdr().joint_length, 0.060);
  EXPECT_DOUBLE_EQ(cdr.cdr().tube_length, 0.380);
  EXPECT_NEAR(cdr.cdr().max_bending, 95 * test::kDeg, 1e-15);
  EXPECT_EQ(cdr.cdr().material.backbones, 5);

  const RobotDescription pl = load_robot_file(test::robot_path("planar"));
  EXPECT_EQ(pl.type, RobotType::planar);
  EXPECT_DOUBLE_EQ(*pl.planar().base_radius, 0.285);
  for (const PlanarChain& c : pl.planar().chains) {
    EXPECT_DOUBLE_EQ(c.segment_length, 0.125);
    EXPECT_DOUBLE_EQ(c.tip_extension, 0.036);
    EXPECT_DOUBLE_EQ(c.link_length, 0.164);
    EXPECT_DOUBLE_EQ(c.joint_radius, 0.059);
    EXPECT_EQ(c.actuation.function, 0);
  }
  EXPECT_NEAR(pl.planar().passive_max, 132 * test::kDeg, 1e-15);
  EXPECT_NEAR(pl.planar().base_angle[0], 210 * test::kDeg, 1e-15);
  EXPECT_NEAR(pl.planar().chains[0].base[0], 0.285 * std::cos(210 * test::kDeg), 1e-15);
  EXPECT_FALSE(pl.planar().motor);
  EXPECT_FALSE(pl.calibration);
}

TEST(RobotFile, DescribeJsonParsesBackToTheSameDescription) {
  for (const char* name : {"cdr", "planar"}) {
    const RobotDescription a = load_robot_file(test::robot_path(name));
    const RobotDescription b = parse_robot_description(describe_json(a), "described");
    EXPECT_EQ(describe_json(b).substr(0, 200), describe_json(a).substr(0, 200));
    EXPECT_EQ(b.name, a.name);
  }
}

TEST(RobotFile, MissingKey) {
  expect_rejected("cdr", [](json& j) { j["tube"].erase("length"); }, "edited\\.json: tube\\.length: missing key");
  expect_rejected("planar", [](json& j) { j.erase("link"); }, "edited\\.json: link: missing key");
}

TEST(RobotFile, WrongType) {
  expect_rejected("cdr", [](json& j) { j["joints"]["length"] = "60 mm"; },
                  "edited\\.json: joints\\.length: expected a number, got a string");
  expect_rejected("planar", [](json& j) { j["base"]["angles"] = {1.0, 2.0}; },
                  "edited\\.json: base\\.angles: expected 3 numbers, got 2");
  expect_rejected("cdr", [](json& j) { j["guideways"] = 3; }, "edited\\.json: guideways: expected an object.*");
}

TEST(RobotFile, NegativeLength) {
  expect_rejected("cdr", [](json& j) { j["tube"]["length"] = -0.38; },
                  "edited\\.json: tube\\.length: must be positive, got -0\\.38");
  expect_rejected("planar", [](json& j) { j["segment"]["tip_extension"] = -0.01; },
                  "edited\\.json: segment\\.tip_extension: must not be negative.*");
}

TEST(RobotFile, ReversedLimits) {
  expect_rejected("cdr", [](json& j) { j["actuation"] = {{"min", 0.49}, {"max", 0.19}}; },
                  "edited\\.json: actuation\\.min: range reversed or empty.*");
  expect_rejected("planar", [](json& j) { j["passive_joints"] = {{"min", 1.0}, {"max", -1.0}}; },
                  "edited\\.json: passive_joints\\.min: range reversed or empty.*");
}

TEST(RobotFile, UnknownTypeAndModel) {
  expect_rejected("cdr", [](json& j) { j["type"] = "hexapod"; }, "edited\\.json: type: unknown robot type 'hexapod'.*");
  expect_rejected("planar", [](json& j) { j["actuation"]["model"] = "cubic"; },
                  "edited\\.json: actuation\\.model: unknown actuation model 'cubic'.*");
}

TEST(RobotFile, NonMonotonicRegressionMapIsRefused) {
  expect_rejected("planar",
                  [](json& j) {
                    j["actuation"]["model"] = "regression";
                    j["actuation"]["coefficients"] = {0.0, -800.0, 0.0, 0.0, 0.0};
                  },
                  "edited\\.json: actuation\\.coefficients: the curvature must increase strictly.*");
}

TEST(RobotFile, PerChainPlanarValuesAndTableIFunctions) {
  json j = shipped_json("planar");
  j["segment"]["length"] = {0.124, 0.125, 0.126};
  j["link"]["length"] = {0.163, 0.164, 0.165};
  j["platform"]["joint_radius"] = {0.058, 0.059, 0.060};
  j["actuation"]["chains"] = {json::object(),
                              {{"model", "regression"}, {"function", 5}, {"coefficients", {0.1, 790.0, 3.0}}},
                              {{"function", 2}, {"coefficients", {0.0, 800.0}}}};
  j["actuation"]["motor"] = {{"steps_per_revolution", 2048}, {"min_detectable_steps", {6, 8, 10}}};
  const RobotDescription d = parse_robot_description(j.dump(), "per_chain.json");
  const PlanarParams& p = d.planar();
  EXPECT_EQ(p.chains[2].segment_length, 0.126);
  EXPECT_EQ(p.chains[0].link_length, 0.163);
  EXPECT_EQ(p.chains[1].joint_radius, 0.059);
  EXPECT_EQ(p.chains[0].actuation.function, 0);  // an empty entry inherits the file-level (linear) map
  EXPECT_EQ(p.chains[1].actuation.function, 5);
  EXPECT_EQ(p.chains[2].actuation.coefficients, std::vector<double>({0.0, 800.0}));
  ASSERT_TRUE(p.motor);
  EXPECT_EQ(p.motor->min_detectable_steps[2], 10);
  // describe writes the per-chain form, which reads back to the same description.
  const RobotDescription back = parse_robot_description(describe_json(d), "per_chain.json");
  EXPECT_EQ(describe_json(back), describe_json(d));
  EXPECT_EQ(back.planar().chains[1].actuation.coefficients, p.chains[1].actuation.coefficients);
}

TEST(RobotFile, PerChainMistakesAreRefused) {
  expect_rejected("planar", [](json& j) { j["segment"]["length"] = {0.125, -0.1, 0.125}; },
                  "edited\\.json: segment\\.length\\[1\\]: must be positive, got -0\\.1");
  expect_rejected("planar", [](json& j) { j["link"]["length"] = "long"; },
                  "edited\\.json: link\\.length: expected a number or an array of 3 numbers.*");
  expect_rejected("planar",
                  [](json& j) {
                    j["actuation"]["model"] = "regression";
                    j["actuation"]["function"] = 5;
                  },
                  "edited\\.json: actuation\\.coefficients: Table I function 5 \\(k0 \\+ k1 dl \\+ k2 dl\\^\\(1/2\\)\\) has 3 "
                  "coefficients, got 5");
  expect_rejected("planar",
                  [](json& j) {
                    j["actuation"]["model"] = "regression";
                    j["actuation"]["function"] = 14;
                  },
                  "edited\\.json: actuation\\.function: expected an integer from 1 to 13");
  expect_rejected("planar",
                  [](json& j) {
                    j["actuation"]["model"] = "regression";
                    j["actuation"]["function"] = 11;
                    j["actuation"]["coefficients"] = {0.0, 1.0};
                  },
                  "edited\\.json: actuation\\.function: Table I function 11 uses ln\\(dl\\), undefined for dl <= 0.*");
  expect_rejected("planar", [](json& j) { j["actuation"]["chains"] = {json::object(), json::object()}; },
                  "edited\\.json: actuation\\.chains: expected an array of 3 objects.*");
  expect_rejected("planar",
                  [](json& j) {
                    j["actuation"]["chains"] = {json::object(), {{"function", 2}, {"coefficients", {0.0, -5.0}}}, json::object()};
                  },
                  "edited\\.json: actuation\\.chains\\[1\\]\\.coefficients: the curvature must increase strictly.*");
  expect_rejected("planar", [](json& j) { j["base"]["points"] = {{0.0, 0.1}, {0.1, 0.0}, {0.0, 0.0}}; },
                  "edited\\.json: base\\.points: give either points or radius and angles, not both");
  expect_rejected("planar", [](json& j) { j["actuation"]["motor"] = {{"steps_per_revolution", 2048}, {"min_detectable_steps", {1, -2, 3}}}; },
                  "edited\\.json: actuation\\.motor\\.min_detectable_steps\\[1\\]: expected a non-negative integer");
  expect_rejected("cdr", [](json& j) { j["guideways"]["inclination"] = {1.2, 1.2, 2.0}; },
                  "edited\\.json: guideways\\.inclination\\[2\\]: must lie in \\(0, pi/2\\) rad, got 2");
  expect_rejected("planar", [](json& j) { j["calibration"] = {{"measurements", "m.csv"}, {"sha256", "abc"}, {"date", "x"}}; },
                  "edited\\.json: calibration\\.sha256: expected 64 lower-case hexadecimal digits");
}

TEST(RobotFile, NotJsonAndMissingFile) {
  try {
    parse_robot_description("{ \"name\": ", "broken.json");
    FAIL();
  } catch (const RobotFileError& e) {
    EXPECT_THAT(e.what(), ::testing::StartsWith("broken.json: (file): not valid JSON"));
  }
  try {
    load_robot_file("/nonexistent/robot.json");
    FAIL();
  } catch (const RobotFileError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("/nonexistent/robot.json: (file): cannot be opened"));
  }
}

TEST(RobotRegistry, LoadsTheShippedDirectoryAndRefusesDuplicates) {
  RobotRegistry reg = RobotRegistry::load_directory(CONTIMO_SOURCE_ROBOT_DIR);
  ASSERT_NE(reg.find("cdr"), nullptr);
  ASSERT_NE(reg.find("planar"), nullptr);
  EXPECT_EQ(reg.find("delta"), nullptr);
  EXPECT_THROW(reg.add(test::shipped("cdr")), RobotFileError);
  EXPECT_THROW(RobotRegistry::load_directory("/nonexistent-dir"), RobotFileError);
}

}  // namespace
}  // namespace contimo
