// The CDR's geometric calibration on synthetic positions (fixed seed): the truth within 3 standard errors, the
// test residuals at the noise floor, far below the nominal model's.
#include <gtest/gtest.h>

#include <cmath>

#include "contimo/calibration.hpp"
#include "contimo/calibration_sample.hpp"
#include "contimo_test/robots.hpp"

namespace contimo {
namespace {

double test_rms(const RobotDescription& robot, const Measurements& data) {
  const auto m = make_model(robot);
  double sq = 0.0;
  int n = 0;
  for (const CdrRow& r : data.cdr) {
    if (r.split != Split::test) continue;
    sq += (m->fk(FkRequest{r.q, FkInput::actuation, r.position}).pose - r.position).squaredNorm();
    ++n;
  }
  return std::sqrt(sq / n);
}

TEST(CdrCalibration, RecoversTheTruthAndReachesTheNoiseFloor) {
  const RobotDescription nominal = load_robot_file(test::robot_path("cdr"));
  SampleOptions o;
  o.seed = 81;
  const RobotDescription truth = sample_truth(nominal, o);
  const Measurements data = calibration_sample(nominal, o);
  ASSERT_GT(data.cdr.size(), 150u);
  const CalibrationResult r = calibrate(nominal, data, CalibrationOptions{});
  ASSERT_EQ(r.status, Status::ok) << r.message;
  const CdrParams& t = truth.cdr();
  const double truth_values[12] = {t.chain_inclination[0], t.azimuth[0], t.slider_offset[0], t.chain_inclination[1],
                                   t.azimuth[1],           t.slider_offset[1], t.chain_inclination[2], t.azimuth[2],
                                   t.slider_offset[2],     t.joint_length, t.tube_length, t.attach_radius[0]};
  ASSERT_EQ(r.parameters.size(), 12u);
  for (std::size_t k = 0; k < 12; ++k) {
    const ParameterEstimate& p = r.parameters[k];
    EXPECT_LE(std::abs(p.value - truth_values[k]), 3.0 * p.std_error)
        << p.name << " = " << p.value << " +- " << p.std_error << ", truth " << truth_values[k];
  }
  const double floor = test_rms(truth, data);
  EXPECT_LE(r.after_test.position_rms, 1.5 * floor);
  EXPECT_GT(r.before_test.position_rms, 10.0 * floor);
  // The written file loads and answers.
  const RobotDescription back = parse_robot_description(calibrated_robot_json(r, "2026-01-01T00:00:00Z"), "cdr_cal.json");
  EXPECT_NEAR(test_rms(back, data), r.after_test.position_rms, 1e-12);
  EXPECT_FALSE(back.cdr().uniform_guideways());
}

}  // namespace
}  // namespace contimo
