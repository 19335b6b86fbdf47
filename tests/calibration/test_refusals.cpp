// Data that cannot determine the parameters is refused with a clear message naming what is unidentifiable;
// one ill-conditioned Table I family is only flagged.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "contimo/actuation_function.hpp"
#include "contimo/calibration.hpp"
#include "contimo/calibration_sample.hpp"
#include "planar_fit.hpp"
#include "contimo_test/robots.hpp"

namespace contimo {
namespace {

using ::testing::HasSubstr;

struct Data {
  RobotDescription nominal = load_robot_file(test::robot_path("planar"));
  Measurements m;
  Data() {
    SampleOptions o;
    o.seed = 71;
    m = calibration_sample(nominal, o);
  }
};

TEST(CalibrationRefusals, FewerRowsThanUnknowns) {
  Data d;
  // Four train rows survive, and every test row.
  std::vector<PlanarRow> rows;
  int train = 0;
  for (const PlanarRow& r : d.m.planar)
    if (r.split == Split::test || train++ < 4) rows.push_back(r);
  d.m.planar = rows;
  CalibrationOptions o;
  o.function = 5;  // 5 unknowns per chain: l_C, psi, k0, k1, k2
  const CalibrationResult r = calibrate(d.nominal, d.m, o);
  EXPECT_EQ(r.status, Status::invalid_request);
  EXPECT_THAT(r.message, HasSubstr("too few rows: chain 1 has 4 train rows"));
}

TEST(CalibrationRefusals, NoJointColumnsForStepOne) {
  Data d;
  for (PlanarRow& r : d.m.planar) r.m = {};
  const CalibrationResult r = calibrate(d.nominal, d.m, CalibrationOptions{});
  EXPECT_EQ(r.status, Status::invalid_request);
  EXPECT_THAT(r.message, HasSubstr("step 1 needs the tracked joint positions M_i"));
}

TEST(CalibrationRefusals, RankDeficientDataNamesTheUnidentifiableParameters) {
  Data d;
  // Every train row repeats one pose: a single point per chain cannot separate l_C, psi and k.
  const PlanarRow first = d.m.planar.front();
  for (PlanarRow& r : d.m.planar)
    if (r.split == Split::train) r = first;
  CalibrationOptions o;
  o.function = 2;
  const CalibrationResult r = calibrate(d.nominal, d.m, o);
  EXPECT_EQ(r.status, Status::invalid_request);
  EXPECT_THAT(r.message, HasSubstr("rank-deficient Jacobian"));
  EXPECT_FALSE(r.unidentifiable.empty());
  const CalibrationResult a = calibrate(d.nominal, d.m, CalibrationOptions{});  // auto: every family fails
  EXPECT_EQ(a.status, Status::invalid_request);
  EXPECT_THAT(a.message, HasSubstr("no Table I function can be determined"));
  EXPECT_FALSE(a.unidentifiable.empty());
}

TEST(CalibrationRefusals, AnIllConditionedFamilyIsFlaggedNotFatal) {
  Data d;
  CalibrationOptions o;
  o.ill_conditioned = 1e-5;  // families 8 and 9 (six and seven root terms) fall below it on these data
  const CalibrationResult r = calibrate(d.nominal, d.m, o);
  ASSERT_EQ(r.status, Status::ok) << r.message;
  const FunctionFit& f9 = r.functions[8];
  EXPECT_FALSE(f9.usable);
  EXPECT_THAT(f9.note, HasSubstr("ill-conditioned"));
  EXPECT_NE(r.selected_function, 9);
  EXPECT_NE(r.selected_function, 8);
}

TEST(CalibrationRefusals, WrongRobotTypeAndAutoWithoutTestRows) {
  Data d;
  const RobotDescription cdr = load_robot_file(test::robot_path("cdr"));
  EXPECT_EQ(calibrate(cdr, d.m, CalibrationOptions{}).status, Status::invalid_request);
  for (PlanarRow& r : d.m.planar) r.split = Split::train;
  const CalibrationResult r = calibrate(d.nominal, d.m, CalibrationOptions{});
  EXPECT_EQ(r.status, Status::invalid_request);
  EXPECT_THAT(r.message, HasSubstr("needs test rows"));
}

// The ln families are fitted when every displacement of the chain is positive.
TEST(CalibrationRefusals, LnFamiliesAreFittedOnPositiveDisplacements) {
  Data d;
  std::vector<PlanarRow> positive;
  for (const PlanarRow& r : d.m.planar)
    if (r.dl(0) > 0.0) positive.push_back(r);
  ASSERT_GT(positive.size(), 30u);
  for (int f : {10, 11, 12, 13}) {
    const planar_fit::ChainFit c = planar_fit::fit_chain(d.nominal.planar(), positive, 0, f, CalibrationOptions{});
    EXPECT_TRUE(c.fitted) << f << ": " << c.note;
    EXPECT_EQ(c.note.find("excluded"), std::string::npos) << c.note;
    EXPECT_EQ(c.k.size(), static_cast<std::size_t>(actuation::term_count(f)));
  }
  // With an offset and a slope, function 12 follows the chain well (RMS of M_1 within a few noise levels).
  const planar_fit::ChainFit c12 = planar_fit::fit_chain(d.nominal.planar(), positive, 0, 12, CalibrationOptions{});
  EXPECT_LT(std::sqrt(c12.sq_train / c12.n_train), 1e-3);
}

}  // namespace
}  // namespace contimo
