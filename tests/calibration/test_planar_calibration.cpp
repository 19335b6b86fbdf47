// The planar two-step calibration on synthetic data of the paper's protocol (fixed seeds): parameters recovered
// within 3 reported standard errors, test residuals at the noise floor, the nominal model and wrong Table I
// families visibly worse.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "contimo/calibration.hpp"
#include "contimo/calibration_sample.hpp"
#include "contimo_test/robots.hpp"

namespace contimo {
namespace {

struct Case {
  RobotDescription nominal, truth;
  Measurements data;
};

Case make_case(std::uint64_t seed, int true_function = 5) {
  Case c;
  c.nominal = load_robot_file(test::robot_path("planar"));
  SampleOptions o;
  o.seed = seed;
  o.true_function = true_function;
  c.truth = sample_truth(c.nominal, o);
  c.data = calibration_sample(c.nominal, o);
  return c;
}

// Position RMS of FK(dl) against the measured poses of the test rows.
double test_rms(const RobotDescription& robot, const Measurements& data) {
  const auto m = make_model(robot);
  double sq = 0.0;
  int n = 0;
  for (const PlanarRow& r : data.planar) {
    if (r.split != Split::test) continue;
    const Solution s = m->fk(FkRequest{r.dl, FkInput::actuation, r.pose});
    sq += (s.pose.head<2>() - r.pose.head<2>()).squaredNorm();
    ++n;
  }
  return std::sqrt(sq / n);
}

double truth_value(const RobotDescription& truth, const std::string& name) {
  const PlanarParams& p = truth.planar();
  const std::size_t comma = name.find(','), under = name.find('_');
  auto chain = [&](std::size_t at) { return static_cast<std::size_t>(std::stoi(name.substr(at + 1)) - 1); };
  if (name.rfind("l_C,", 0) == 0) return p.chains[chain(comma)].segment_length;
  if (name.rfind("psi_", 0) == 0) return p.chains[chain(under)].orientation;
  if (name.rfind("r_p,", 0) == 0) return p.chains[chain(comma)].joint_radius;
  if (name.rfind("theta_p,", 0) == 0) return p.chains[chain(comma)].joint_angle;
  const int j = std::stoi(name.substr(1, comma - 1));
  return p.chains[chain(comma)].actuation.coefficients[static_cast<std::size_t>(j)];
}

TEST(PlanarCalibration, ProtocolHas126TrainAnd63TestRows) {
  const Case c = make_case(11);
  int train = 0, test = 0;
  for (const PlanarRow& r : c.data.planar) (r.split == Split::train ? train : test) += 1;
  EXPECT_EQ(train, 126);
  EXPECT_EQ(test, 63);
}

TEST(PlanarCalibration, TrueFamilyRecoversTheTruthWithinThreeStandardErrors) {
  for (std::uint64_t seed : {11ULL, 12ULL, 13ULL}) {
    const Case c = make_case(seed);
    CalibrationOptions o;
    o.function = 5;
    const CalibrationResult r = calibrate(c.nominal, c.data, o);
    ASSERT_EQ(r.status, Status::ok) << r.message;
    EXPECT_TRUE(r.converged);
    EXPECT_EQ(r.parameters.size(), 3u * (2 + 3) + 6);
    for (const ParameterEstimate& p : r.parameters) {
      const double truth = truth_value(c.truth, p.name);
      ASSERT_GT(p.std_error, 0.0) << p.name;
      EXPECT_LE(std::abs(p.value - truth), 3.0 * p.std_error)
          << "seed " << seed << " " << p.name << " = " << p.value << " +- " << p.std_error << ", truth " << truth;
    }
  }
}

TEST(PlanarCalibration, AutoSelectionReachesTheNoiseFloorAndBeatsTheNominalModel) {
  const Case c = make_case(21);
  const CalibrationResult r = calibrate(c.nominal, c.data, CalibrationOptions{});
  ASSERT_EQ(r.status, Status::ok) << r.message;
  ASSERT_EQ(r.functions.size(), 13u);
  const double floor = test_rms(c.truth, c.data);  // the noise: what the true model scores on the measurements
  const double nominal = test_rms(c.nominal, c.data);
  EXPECT_NEAR(r.after_test.position_rms, test_rms(r.calibrated, c.data), 1e-12);
  EXPECT_LE(r.after_test.position_rms, 1.5 * floor) << "floor " << floor;
  EXPECT_GT(nominal, 10.0 * floor);
  EXPECT_NEAR(r.before_test.position_rms, nominal, 1e-12);
  // The selected family is usable and the best usable one on the test rows.
  const FunctionFit& chosen = r.functions[static_cast<std::size_t>(r.selected_function - 1)];
  EXPECT_TRUE(chosen.usable);
  for (const FunctionFit& f : r.functions) {
    if (f.usable) {
      EXPECT_GE(f.rms_test, chosen.rms_test) << f.index;
    }
  }
}

TEST(PlanarCalibration, WrongFamiliesAreVisiblyWorseThanTheTrueOne) {
  const Case c = make_case(31);
  const CalibrationResult r = calibrate(c.nominal, c.data, CalibrationOptions{});
  ASSERT_EQ(r.status, Status::ok) << r.message;
  const auto rms = [&](int f) { return r.functions[static_cast<std::size_t>(f - 1)].rms_test; };
  EXPECT_GT(rms(1), 3.0 * rms(5));  // k0 dl: no offset, no root term
  EXPECT_GT(rms(2), 3.0 * rms(5));  // k0 + k1 dl: no root term
  EXPECT_GT(rms(3), 1.5 * rms(5));  // a polynomial bends, but not like a square root
  EXPECT_LT(rms(5), 2.0e-4);        // near the 0.1 mm per coordinate noise
}

TEST(PlanarCalibration, LnFamiliesAreExcludedWhenDisplacementsAreNotPositive) {
  const Case c = make_case(41);
  const CalibrationResult r = calibrate(c.nominal, c.data, CalibrationOptions{});
  ASSERT_EQ(r.status, Status::ok) << r.message;
  for (int f : {10, 11, 12, 13}) {
    const FunctionFit& fit = r.functions[static_cast<std::size_t>(f - 1)];
    EXPECT_FALSE(fit.usable);
    EXPECT_THAT(fit.note, ::testing::HasSubstr("ln(dl) is undefined for dl <= 0"));
  }
  EXPECT_LT(r.selected_function, 10);
}

TEST(PlanarCalibration, ProgressIsReportedAndCancelStops) {
  const Case c = make_case(51);
  std::vector<double> seen;
  CalibrationOptions o;
  o.function = 5;
  const CalibrationResult r = calibrate(c.nominal, c.data, o, [&](double f) {
    seen.push_back(f);
    return true;
  });
  ASSERT_EQ(r.status, Status::ok);
  ASSERT_GE(seen.size(), 14u);
  for (std::size_t i = 1; i < seen.size(); ++i) EXPECT_GE(seen[i], seen[i - 1]);
  EXPECT_EQ(seen.back(), 1.0);
  int calls = 0;
  const CalibrationResult cancelled = calibrate(c.nominal, c.data, o, [&](double) { return ++calls < 3; });
  EXPECT_EQ(cancelled.status, Status::cancelled);
  EXPECT_EQ(calls, 3);
}

TEST(PlanarCalibration, CalibratedFileLoadsAndAnswersLikeTheResult) {
  const Case c = make_case(61);
  const CalibrationResult r = calibrate(c.nominal, c.data, CalibrationOptions{});
  ASSERT_EQ(r.status, Status::ok) << r.message;
  const std::string text = calibrated_robot_json(r, "2026-01-01T00:00:00Z");
  const RobotDescription d = parse_robot_description(text, "calibrated.json");
  ASSERT_TRUE(d.calibration);
  EXPECT_EQ(d.calibration->sha256, c.data.sha256);
  EXPECT_EQ(d.calibration->selected_function, r.selected_function);
  EXPECT_NEAR(test_rms(d, c.data), r.after_test.position_rms, 1e-12);
  const auto m = make_model(d);
  const Solution ik = m->ik(IkRequest{Vec3(0.01, -0.02, 0.05), std::nullopt});
  ASSERT_EQ(ik.status, Status::ok) << ik.message;
  const Solution fk = m->fk(FkRequest{ik.actuation, FkInput::actuation, std::nullopt});
  EXPECT_LT((fk.pose - Vec3(0.01, -0.02, 0.05)).norm(), 1e-9);
}

}  // namespace
}  // namespace contimo
