// Trapezoidal profiles: closed-form durations, limits never exceeded, the end reached exactly (property tests).
#include <gtest/gtest.h>

#include <random>

#include "contimo_test/robots.hpp"
#include "contimo/trajectory.hpp"

namespace contimo {
namespace {

TEST(Trapezoid, LongMoveCruisesAtVmaxWithClosedFormDuration) {
  const auto p = make_trapezoid(1.0, 0.5, 2.0, 1.0);
  ASSERT_TRUE(p);
  EXPECT_FALSE(p->triangular());
  EXPECT_DOUBLE_EQ(p->v_peak, 0.5);
  // t = d/v + v/(2a) + v/(2d_dec)
  EXPECT_NEAR(p->duration(), 1.0 / 0.5 + 0.5 / (2 * 2.0) + 0.5 / (2 * 1.0), 1e-15);
}

TEST(Trapezoid, ShortMoveIsATriangle) {
  const auto p = make_trapezoid(0.01, 0.5, 2.0);
  ASSERT_TRUE(p);
  EXPECT_TRUE(p->triangular());
  EXPECT_NEAR(p->v_peak, std::sqrt(0.01 * 2.0), 1e-15);  // v = sqrt(d a) for equal ramps
  EXPECT_NEAR(p->duration(), 2.0 * std::sqrt(0.01 / 2.0), 1e-15);
}

TEST(Trapezoid, BadLimitsAreRefused) {
  EXPECT_FALSE(make_trapezoid(1.0, 0.0, 1.0));
  EXPECT_FALSE(make_trapezoid(1.0, 1.0, -1.0));
  EXPECT_FALSE(make_trapezoid(-1.0, 1.0, 1.0));
  EXPECT_FALSE(make_trapezoid(1.0, std::nan(""), 1.0));
  EXPECT_FALSE(make_trapezoid(1.0, 1.0, 1.0, 0.0));
}

TEST(Trapezoid, PropertiesHoldOverRandomMoves) {
  std::mt19937_64 rng(test::property_seed());
  std::uniform_real_distribution<double> logu(-4.0, 1.0);
  for (int n = 0; n < test::property_count(); ++n) {
    const double d = std::pow(10.0, logu(rng)), v = std::pow(10.0, logu(rng)), a = std::pow(10.0, logu(rng)),
                 dd = std::pow(10.0, logu(rng));
    const auto p = make_trapezoid(d, v, a, dd);
    ASSERT_TRUE(p);
    const double T = p->duration();
    // Closed form: distance = area under the velocity profile.
    EXPECT_NEAR(0.5 * p->v_peak * (p->t_accel + p->t_decel) + p->v_peak * p->t_cruise, d, 1e-12 * d);
    EXPECT_LE(p->v_peak, v * (1 + 1e-9));
    double prev_s = 0.0;
    for (int k = 0; k <= 200; ++k) {
      const auto st = p->at(T * k / 200.0);
      ASSERT_LE(st.v, v * (1 + 1e-9));
      ASSERT_GE(st.v, 0.0);
      ASSERT_LE(st.a, a * (1 + 1e-9));
      ASSERT_GE(st.a, -dd * (1 + 1e-9));
      ASSERT_GE(st.s, prev_s - 1e-15 * d);
      prev_s = st.s;
    }
    EXPECT_EQ(p->at(T).s, d);  // exactly
    EXPECT_EQ(p->at(T).v, 0.0);
  }
}

}  // namespace
}  // namespace contimo
