// Properties every robot model must have, run over both shipped robots (one TEST_P family).
// Seeded; the count is CONTIMO_PROPERTY_COUNT (default 2000 cases per property).
#include <gtest/gtest.h>

#include <cstring>

#include "contimo_test/robots.hpp"

namespace contimo {
namespace {

bool all_finite(const Solution& s) {
  bool ok = s.pose.allFinite() && s.actuation.allFinite() && s.bending_angle.allFinite() &&
            s.bending_plane.allFinite() && s.curvature.allFinite() && s.jacobian.allFinite() && s.a.allFinite() &&
            s.b.allFinite() && std::isfinite(s.residual) && std::isfinite(s.singularity.inverse_condition_a) &&
            std::isfinite(s.singularity.min_b);
  for (double p : s.passive_angles) ok = ok && std::isfinite(p);
  return ok;
}

class KinematicsProperty : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override { model = test::shipped(GetParam()); }
  // A consistent (actuation, pose) pair within every limit. CDR: FK of a random actuation in its box.
  // Planar: most actuation triples of its box close no loop at all, so start from a random pose's IK.
  bool sample(std::mt19937_64& rng, Vec3& q, Vec3& pose) {
    if (model->type() == RobotType::cdr) {
      q = test::random_actuation(*model, rng);
    } else {
      std::uniform_real_distribution<double> xy(-0.12, 0.12), phi(-0.6, 0.6);
      const Solution ik = model->ik(IkRequest{Vec3(xy(rng), xy(rng), phi(rng)), std::nullopt});
      if (ik.status != Status::ok) return false;
      q = ik.actuation;
    }
    const Solution s = model->fk(FkRequest{q, FkInput::actuation, std::nullopt});
    pose = s.pose;
    return s.status == Status::ok;
  }
  std::unique_ptr<RobotModel> model;
};

TEST_P(KinematicsProperty, IkOfFkIsTheIdentity) {
  std::mt19937_64 rng(test::property_seed());
  int checked = 0;
  for (int n = 0; n < test::property_count(); ++n) {
    Vec3 q, pose;
    if (!sample(rng, q, pose)) continue;
    const Solution ik = model->ik(IkRequest{pose, q});
    ASSERT_EQ(ik.status, Status::ok) << "case " << n << " seed " << test::property_seed() << ": " << ik.message;
    ASSERT_LT((ik.actuation - q).cwiseAbs().maxCoeff(), 1e-9) << "case " << n << " q " << q.transpose();
    ++checked;
  }
  EXPECT_GT(checked, test::property_count() / 4) << "too few random actuations were inside every limit";
}

TEST_P(KinematicsProperty, FkOfIkIsTheIdentity) {
  std::mt19937_64 rng(test::property_seed() + 1);
  for (int n = 0; n < test::property_count(); ++n) {
    Vec3 q, pose;
    if (!sample(rng, q, pose)) continue;
    const Solution ik = model->ik(IkRequest{pose, std::nullopt});  // default seed: possibly another branch
    ASSERT_EQ(ik.status, Status::ok) << "case " << n << ": " << ik.message;
    const Solution fk = model->fk(FkRequest{ik.actuation, FkInput::actuation, pose});
    ASSERT_EQ(fk.status, Status::ok) << "case " << n << ": " << fk.message;
    ASSERT_LT((fk.pose - pose).cwiseAbs().maxCoeff(), 1e-9) << "case " << n << " pose " << pose.transpose();
    ASSERT_LT((fk.bending_angle - ik.bending_angle).cwiseAbs().maxCoeff(), 1e-9);
  }
}

TEST_P(KinematicsProperty, SeededFkReturnsTheAssemblyNearTheSeed) {
  std::mt19937_64 rng(test::property_seed() + 2);
  int same = 0, total = 0;
  for (int n = 0; n < test::property_count(); ++n) {
    Vec3 q, pose;
    if (!sample(rng, q, pose)) continue;
    const Solution warm = model->fk(FkRequest{q, FkInput::actuation, pose + Vec3(0.002, -0.001, 0.001)});
    ASSERT_EQ(warm.status, Status::ok) << warm.message;
    if (warm.singularity.near_singular) continue;  // assembly modes meet at a parallel singularity
    ++total;
    same += (warm.pose - pose).norm() < 1e-9;
  }
  EXPECT_EQ(same, total);
}

TEST_P(KinematicsProperty, OkSolutionsRespectEveryLimit) {
  std::mt19937_64 rng(test::property_seed() + 3);
  const RobotDescription& d = model->description();
  for (int n = 0; n < test::property_count(); ++n) {
    Vec3 q, pose;
    if (!sample(rng, q, pose)) continue;
    const Solution s = model->ik(IkRequest{pose, std::nullopt});
    ASSERT_EQ(s.status, Status::ok);
    for (int i = 0; i < 3; ++i) {
      if (d.type == RobotType::cdr) {
        EXPECT_GE(s.actuation(i), d.cdr().q_min);
        EXPECT_LE(s.actuation(i), d.cdr().q_max);
        EXPECT_GE(s.bending_angle(i), 0.0);
        EXPECT_LE(s.bending_angle(i), d.cdr().max_bending);
      } else {
        EXPECT_GE(s.actuation(i), d.planar().actuator.min);
        EXPECT_LE(s.actuation(i), d.planar().actuator.max);
        EXPECT_LE(std::abs(s.bending_angle(i)), d.planar().max_bending);
        EXPECT_GE(s.passive_angles[static_cast<std::size_t>(i)], d.planar().passive_min);
        EXPECT_LE(s.passive_angles[static_cast<std::size_t>(i + 3)], d.planar().passive_max);
      }
    }
  }
}

TEST_P(KinematicsProperty, NothingIsEverNaNEvenForWildInputs) {
  std::mt19937_64 rng(test::property_seed() + 4);
  std::uniform_real_distribution<double> wide(-1.0, 1.0);
  for (int n = 0; n < test::property_count(); ++n) {
    const Vec3 target(wide(rng), wide(rng), wide(rng));
    const Solution ik = model->ik(IkRequest{target, std::nullopt});
    ASSERT_TRUE(all_finite(ik)) << "ik of " << target.transpose();
    const Vec3 q = test::random_actuation(*model, rng) * (1.0 + 0.5 * wide(rng));
    const Solution fk = model->fk(FkRequest{q, FkInput::actuation, std::nullopt});
    ASSERT_TRUE(all_finite(fk)) << "fk of " << q.transpose();
    ASSERT_NE(fk.status, Status::invalid_request);
  }
}

TEST_P(KinematicsProperty, SameRequestGivesTheSameAnswerBitForBit) {
  std::mt19937_64 rng(test::property_seed() + 5);
  for (int n = 0; n < 200; ++n) {
    Vec3 q, pose;
    if (!sample(rng, q, pose)) continue;
    const Solution a = model->ik(IkRequest{pose, std::nullopt}), b = model->ik(IkRequest{pose, std::nullopt});
    EXPECT_EQ(std::memcmp(a.actuation.data(), b.actuation.data(), sizeof(double) * 3), 0);
    const Solution c = model->fk(FkRequest{q, FkInput::actuation, std::nullopt}),
                   e = model->fk(FkRequest{q, FkInput::actuation, std::nullopt});
    EXPECT_EQ(std::memcmp(c.pose.data(), e.pose.data(), sizeof(double) * 3), 0);
  }
}

TEST_P(KinematicsProperty, JacobianMatchesFiniteDifferencesOfFk) {
  std::mt19937_64 rng(test::property_seed() + 6);
  int checked = 0;
  for (int n = 0; n < 400 && checked < 100; ++n) {
    Vec3 q, pose;
    if (!sample(rng, q, pose)) continue;
    const Solution s = model->fk(FkRequest{q, FkInput::actuation, pose});
    if (s.singularity.near_singular) continue;
    // Central differences with Richardson extrapolation (error O(h^4)): the planar pose is strongly
    // nonlinear in the actuation, so plain central differences would need a step too small for round-off.
    auto central = [&](int j, double h) {
      Vec3 qp = q, qm = q;
      qp(j) += h;
      qm(j) -= h;
      return Vec3((model->fk(FkRequest{qp, FkInput::actuation, pose}).pose -
                   model->fk(FkRequest{qm, FkInput::actuation, pose}).pose) / (2 * h));
    };
    Mat3 fd;
    for (int j = 0; j < 3; ++j) fd.col(j) = (4.0 * central(j, 5e-7) - central(j, 1e-6)) / 3.0;
    EXPECT_LT((s.jacobian * s.inverse_jacobian - Mat3::Identity()).norm(), 1e-9);
    EXPECT_LT((fd - s.jacobian).norm(), 1e-5 * std::max(1.0, s.jacobian.norm()))
        << "q " << q.transpose() << "\nanalytic\n" << s.jacobian << "\nfinite differences\n" << fd;
    ++checked;
  }
  EXPECT_GT(checked, 50);
}

TEST_P(KinematicsProperty, NonFiniteInputsAreInvalidRequests) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  for (const Vec3& bad : {Vec3(nan, 0, 0), Vec3(0, inf, 0), Vec3(0, 0, -inf)}) {
    const Solution ik = model->ik(IkRequest{bad, std::nullopt});
    EXPECT_EQ(ik.status, Status::invalid_request);
    EXPECT_THAT(ik.message, ::testing::HasSubstr("NaN or infinite"));
    EXPECT_EQ(model->ik(IkRequest{Vec3(0, 0, -0.2), bad}).status, Status::invalid_request);
    EXPECT_EQ(model->fk(FkRequest{bad, FkInput::actuation, std::nullopt}).status, Status::invalid_request);
    EXPECT_EQ(model->fk(FkRequest{Vec3(0.3, 0.3, 0.3), FkInput::actuation, bad}).status, Status::invalid_request);
  }
}

INSTANTIATE_TEST_SUITE_P(ShippedRobots, KinematicsProperty, ::testing::Values("cdr", "planar"),
                         [](const auto& param_info) { return param_info.param; });

}  // namespace
}  // namespace contimo
