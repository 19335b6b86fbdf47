// The CDR paper's figures, printed beside the model's: bending angles at configs 1 and 2 (CDR paper §4.1, held to
// 0.5 deg of the paper's), the kinetostatic-vs-constant-curvature difference at the 100 evaluation targets (§4.2,
// per circle next to the paper's Table 2) and the platform deflection under the lateral loads of §4.3.
#include <gtest/gtest.h>

#include <cstdio>

#include "kin_support.hpp"

namespace contimo {
namespace {

TEST(KinetostaticReport, BendingAnglesAtPaperConfigurations) {
  const KinetostaticModel m(test::cdr_description());
  const auto cc = make_model(test::cdr_description());
  struct Config {
    const char* name;
    Vec3 q;
    double paper_deg;
  };
  for (const Config& c : {Config{"config 1", Vec3(0.190, 0.490, 0.490), 94.11}, Config{"config 2", Vec3(0.190, 0.490, 0.425), 89.98}}) {
    KinetostaticFkRequest r;
    r.actuation = c.q;
    const KinetostaticResult s = m.fk(r);
    const Solution k = cc->fk(FkRequest{c.q, FkInput::actuation, std::nullopt});
    ASSERT_EQ(s.status, Status::ok) << s.message;
    std::printf("%s q = (%.0f, %.0f, %.0f) mm: largest bending %.2f deg kinetostatic (gravity, no payload), %.2f deg cc;"
                " paper %.2f deg; platform %.2f mm from cc\n",
                c.name, 1e3 * c.q.x(), 1e3 * c.q.y(), 1e3 * c.q.z(), s.bending_angle.maxCoeff() / test::kDeg,
                k.bending_angle.maxCoeff() / test::kDeg, c.paper_deg, 1e3 * (s.pose - k.pose).norm());
    // The paper's forward kinetostatic model of the same robot; 0.5 deg is ~3 % of the difference between the
    // two models here (0.7-0.8 deg to cc), so a change to the rod, tube or platform balance shows.
    EXPECT_NEAR(s.bending_angle.maxCoeff() / test::kDeg, c.paper_deg, 0.5);
  }
}

TEST(KinetostaticReport, ConstantCurvatureErrorAtTheHundredTargets) {
  const KinetostaticModel m(test::cdr_description());
  const auto cc = make_model(test::cdr_description());
  const std::vector<Vec3> targets = test::evaluation_targets();
  const char* circles[] = {"C1 (150 mm, z -175)", "C2 (300 mm, z -175)", "C3 (150 mm, z -225)", "C4 (300 mm, z -225)"};
  // CDR paper Table 2: mean errors measured on the prototype per circle [mm], kinetostatic / cc actuation.
  const double paper_no_load[4][2] = {{0.80, 1.04}, {1.29, 1.62}, {1.70, 3.25}, {2.39, 5.09}};
  const double paper_1kg[4][2] = {{0.75, 1.33}, {1.55, 2.64}, {2.41, 5.28}, {3.08, 8.48}};
  for (const int kind : {0, 1, 2}) {  // weightless, gravity only, gravity and 1 kg
    const bool payload = kind == 2;
    Load load = payload ? test::kilogram() : Load{};
    load.gravity = kind > 0;
    double total = 0.0, worst = 0.0, total_z = 0.0;
    int n = 0, iterations = 0, load_steps = 0;
    std::printf("%s:\n", kind == 2 ? "1 kg payload + gravity" : (kind == 1 ? "gravity only" : "no gravity, no load (internal wrench only)"));
    for (int c = 0; c < 4; ++c) {
      double sum = 0.0;
      std::optional<ShootingState> warm;
      for (int k = 0; k < 25; ++k) {
        const Vec3& t = targets[static_cast<std::size_t>(25 * c + k)];
        // The robot driven by the cc actuation lands where the load-aware model puts it.
        const Solution q = cc->ik(IkRequest{t, std::nullopt});
        ASSERT_EQ(q.status, Status::ok) << q.message;
        KinetostaticFkRequest r;
        r.actuation = q.actuation;
        r.load = load;
        r.warm_start = warm;
        const KinetostaticResult s = m.fk(r);
        ASSERT_EQ(s.status, Status::ok) << t.transpose() << ": " << s.message;
        warm = s.state;
        const double e = (s.pose - t).norm();
        sum += e;
        total_z += s.pose.z() - t.z();
        worst = std::max(worst, e);
        // And the kinetostatic IK of the same target (cold), for its cost.
        KinetostaticIkRequest ir;
        ir.target = t;
        ir.load = load;
        const KinetostaticResult inv = m.ik(ir);
        EXPECT_EQ(inv.status, Status::ok) << t.transpose() << ": " << inv.message;
        iterations += inv.iterations;
        load_steps += inv.load_steps;
        ++n;
      }
      std::printf("  %s: mean |FK_kin(IK_cc(t)) - t| = %.2f mm", circles[c], 1e3 * sum / 25);
      if (kind > 0) {
        const double* p = payload ? paper_1kg[c] : paper_no_load[c];
        std::printf("; paper (measured): kinetostatic %.2f, cc %.2f, difference %.2f mm", p[0], p[1], p[1] - p[0]);
      }
      std::printf("\n");
      total += sum;
    }
    std::printf("  all 100: mean %.2f mm, max %.2f mm, mean z error %.2f mm; cold kinetostatic IK: %.1f iterations and"
                " %.2f load steps per target\n",
                1e3 * total / n, 1e3 * worst, 1e3 * total_z / n, static_cast<double>(iterations) / n,
                static_cast<double>(load_steps) / n);
    if (payload) std::printf("  paper (measured on the prototype, 1 kg): cc 4.43 mm, kinetostatic 1.93 mm\n");
    if (kind == 1) std::printf("  paper (measured on the prototype, no load): cc 2.75 mm, kinetostatic 1.53 mm\n");
  }
}

// CDR paper §4.3: eight targets evenly on C2, a lateral force along the platform's x or y axis from a weight of
// 0-1000 g over a pulley, gravity on the robot. The cc model ignores loads: its prediction for the platform is the
// target whatever the load. The kinetostatic model, driven by the same cc actuation, says where the platform goes.
TEST(KinetostaticReport, LateralLoadsOnCircleC2) {
  const KinetostaticModel m(test::cdr_description());
  const auto cc = make_model(test::cdr_description());
  const double grams[] = {0.0, 100.0, 200.0, 500.0, 1000.0};
  // The paper's measured mean errors (kinetostatic actuation) per load, along x_P and along y_P [mm].
  const double paper[2][5] = {{1.58, 1.92, 1.93, 2.71, 5.41}, {1.58, 1.41, 1.52, 2.21, 5.50}};
  for (int axis = 0; axis < 2; ++axis) {
    std::printf("lateral force along %s_P (gravity on the robot), 8 targets on C2:\n", axis == 0 ? "x" : "y");
    double previous = -1.0;
    for (int w = 0; w < 5; ++w) {
      Load load;
      load.force[axis] = 9.81 * grams[w] * 1e-3;
      double from_target = 0.0, deflection = 0.0, linear_gap = 0.0;
      for (int k = 0; k < 8; ++k) {
        const double a = 45.0 * k * test::kDeg;
        const Vec3 t(0.150 * std::cos(a), 0.150 * std::sin(a), -0.175);
        const Solution q = cc->ik(IkRequest{t, std::nullopt});
        ASSERT_EQ(q.status, Status::ok) << q.message;
        KinetostaticFkRequest r;
        r.actuation = q.actuation;
        const KinetostaticResult unloaded = m.fk(r);
        ASSERT_EQ(unloaded.status, Status::ok) << t.transpose() << ": " << unloaded.message;
        r.load = load;
        r.warm_start = unloaded.state;
        const KinetostaticResult s = m.fk(r);
        ASSERT_EQ(s.status, Status::ok) << t.transpose() << ", " << grams[w] << " g: " << s.message;
        from_target += (s.pose - t).norm() / 8;
        deflection += (s.pose - unloaded.pose).norm() / 8;
        // Small loads: the deflection is the unloaded compliance times the force (first order).
        linear_gap += (s.pose - unloaded.pose - unloaded.compliance * load.force).norm() / 8;
      }
      std::printf("  %4.0f g: platform deflection by the load %.2f mm (cc predicts 0; compliance x force: %.2f mm off),"
                  " |FK_kin(IK_cc(t)) - t| %.2f mm; paper (measured, kinetostatic actuation) %.2f mm\n",
                  grams[w], 1e3 * deflection, 1e3 * linear_gap, 1e3 * from_target, paper[axis][w]);
      EXPECT_GT(deflection, previous) << "a heavier weight must deflect the platform further";
      previous = deflection;
      if (grams[w] > 0.0 && grams[w] <= 200.0) {
        EXPECT_LT(linear_gap, 0.1 * deflection) << grams[w] << " g";
      }
    }
  }
}

}  // namespace
}  // namespace contimo
