// Bit-for-bit regression of the shipped robot files: IK and FK answers equal, to the last bit, those recorded
// by contimo_golden_dump (golden_dump.cpp) before per-chain robot files existed (commit ce4ae14). The same
// inputs are solved again with per-chain files that repeat the scalars, which must answer the same bits too.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <vector>

#include "contimo/robot_model.hpp"
#include "contimo_test/robots.hpp"

namespace contimo {
namespace {

struct GoldenSolution {
  int status, iterations;
  double v[48];  // pose, actuation, bending, plane, curvature (3 each), passive (6), J, J^-1 (9 each), singularity (2), residual
};
#include "golden_kinematics.inc"

std::vector<double> flatten(const Solution& s) {
  std::vector<double> v;
  for (const Vec3* x : {&s.pose, &s.actuation, &s.bending_angle, &s.bending_plane, &s.curvature})
    v.insert(v.end(), x->data(), x->data() + 3);
  v.insert(v.end(), s.passive_angles.begin(), s.passive_angles.end());
  v.insert(v.end(), s.jacobian.data(), s.jacobian.data() + 9);
  v.insert(v.end(), s.inverse_jacobian.data(), s.inverse_jacobian.data() + 9);
  v.push_back(s.singularity.inverse_condition_a);
  v.push_back(s.singularity.min_b);
  v.push_back(s.residual);
  return v;
}

// The inputs golden_dump.cpp used, in its order; `check` sees each solution.
void solve_all(const RobotModel& planar, const RobotModel& cdr, const std::function<void(const Solution&)>& check) {
  for (int k = 0; k < 24; ++k) {
    const double a = 0.2617993877991494 * k, r = 0.004 * (k % 7);
    IkRequest ik{Vec3(r * std::cos(a), r * std::sin(a), 0.02 * ((k % 5) - 2)), std::nullopt};
    const Solution cold = planar.ik(ik);
    check(cold);
    ik.seed = cold.actuation + Vec3(1e-4, -2e-4, 3e-4);
    check(planar.ik(ik));
    FkRequest fk{cold.actuation * (1.0 + 0.05 * ((k % 3) - 1)), FkInput::actuation, std::nullopt};
    check(planar.fk(fk));
    fk.seed = cold.pose + Vec3(0.002, -0.001, 0.01);
    check(planar.fk(fk));
    check(planar.fk(FkRequest{cold.curvature * 1.02, FkInput::curvature, std::nullopt}));
  }
  for (int k = 0; k < 24; ++k) {
    const double a = 0.2617993877991494 * k, r = 0.01 * (k % 11);
    IkRequest ik{Vec3(r * std::cos(a), r * std::sin(a), -0.175 - 0.005 * (k % 9)), std::nullopt};
    const Solution cold = cdr.ik(ik);
    check(cold);
    ik.seed = cold.actuation + Vec3(1e-3, -2e-3, 3e-3);
    check(cdr.ik(ik));
    FkRequest fk{Vec3(0.25 + 0.01 * (k % 9), 0.30 + 0.012 * (k % 7), 0.28 + 0.009 * (k % 11)), FkInput::actuation,
                 std::nullopt};
    check(cdr.fk(fk));
    fk.seed = Vec3(0.0, 0.0, -0.2);
    check(cdr.fk(fk));
  }
}

// Every number equal bit for bit (memcmp, so -0.0 and 0.0 differ too).
void expect_golden(const RobotModel& planar, const RobotModel& cdr) {
  std::size_t n = 0;
  solve_all(planar, cdr, [&](const Solution& s) {
    ASSERT_LT(n, std::size(kGolden));
    const GoldenSolution& g = kGolden[n];
    EXPECT_EQ(static_cast<int>(s.status), g.status) << "case " << n;
    EXPECT_EQ(s.iterations, g.iterations) << "case " << n;
    const std::vector<double> v = flatten(s);
    for (std::size_t i = 0; i < v.size(); ++i)
      EXPECT_EQ(std::memcmp(&v[i], &g.v[i], sizeof(double)), 0)
          << "case " << n << " value " << i << ": " << std::hexfloat << v[i] << " != " << g.v[i];
    ++n;
  });
  EXPECT_EQ(n, std::size(kGolden));
}

nlohmann::json shipped_json(const std::string& name) {
  std::ifstream in(test::robot_path(name));
  return nlohmann::json::parse(in, nullptr, true, /*ignore_comments=*/true);
}

// The shipped planar file with every per-chain key written per chain (bases as points), same values.
nlohmann::json planar_per_chain(nlohmann::json j) {
  auto& b = j["base"];
  const double r = b["radius"];
  nlohmann::json points = nlohmann::json::array();
  for (const double a : b["angles"]) points.push_back({r * std::cos(a), r * std::sin(a)});
  b.erase("radius");
  b.erase("angles");
  b["points"] = points;
  auto three = [](const nlohmann::json& v) { return nlohmann::json{v, v, v}; };
  j["segment"]["length"] = three(j["segment"]["length"]);
  j["segment"]["tip_extension"] = three(j["segment"]["tip_extension"]);
  j["link"]["length"] = three(j["link"]["length"]);
  j["platform"]["joint_radius"] = three(j["platform"]["joint_radius"]);
  const auto& a = j["actuation"];
  nlohmann::json chain = {{"model", a["model"]}, {"tendon_offset", a["tendon_offset"]}, {"drum_radius", a["drum_radius"]}};
  if (a["model"] == "regression") chain["coefficients"] = a["coefficients"];
  j["actuation"]["chains"] = three(chain);
  return j;
}

std::unique_ptr<RobotModel> model_of(const nlohmann::json& j) {
  return make_model(parse_robot_description(j.dump(), "per_chain.json"));
}

TEST(GoldenKinematics, ShippedScalarFilesAnswerAsBeforePerChainFiles) {
  expect_golden(*test::shipped("planar"), *test::shipped("cdr"));
}

// The shipped CDR file with per-chain inclinations and zero slider offsets.
nlohmann::json cdr_per_chain(nlohmann::json j) {
  const nlohmann::json a = j["guideways"]["inclination"];
  j["guideways"]["inclination"] = {a, a, a};
  j["guideways"]["slider_offsets"] = {0.0, 0.0, 0.0};
  return j;
}

TEST(GoldenKinematics, PerChainFilesRepeatingTheScalarsAnswerTheSameBits) {
  const auto planar = model_of(planar_per_chain(shipped_json("planar")));
  ASSERT_FALSE(planar->description().planar().base_radius) << "the edited file should place bases by points";
  const auto cdr = model_of(cdr_per_chain(shipped_json("cdr")));
  expect_golden(*planar, *cdr);
}

// A scalar regression file (Table I function 7) and its per-chain twin answer the same bits.
TEST(GoldenKinematics, PerChainRegressionFileEqualsItsScalarForm) {
  nlohmann::json scalar = shipped_json("planar");
  scalar["actuation"]["model"] = "regression";
  scalar["actuation"]["coefficients"] = {0.5, 520.0, 25.0, 3.0, 2.0};
  const auto a = model_of(scalar), b = model_of(planar_per_chain(scalar));
  ASSERT_EQ(b->description().planar().chains[2].actuation.function, 7);
  std::vector<std::vector<double>> first;
  std::vector<int> statuses;
  solve_all(*a, *test::shipped("cdr"), [&](const Solution& s) {
    first.push_back(flatten(s));
    statuses.push_back(static_cast<int>(s.status) * 1000 + s.iterations);
  });
  std::size_t n = 0, ok = 0;
  solve_all(*b, *test::shipped("cdr"), [&](const Solution& s) {
    ASSERT_LT(n, first.size());
    EXPECT_EQ(static_cast<int>(s.status) * 1000 + s.iterations, statuses[n]) << "case " << n;
    EXPECT_EQ(std::memcmp(flatten(s).data(), first[n].data(), first[n].size() * sizeof(double)), 0) << "case " << n;
    ok += s.status == Status::ok;
    ++n;
  });
  EXPECT_GT(ok, n / 2);  // most inputs are solved, so the comparison covers real answers
}

}  // namespace
}  // namespace contimo
