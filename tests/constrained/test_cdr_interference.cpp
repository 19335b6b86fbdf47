// The CDR's structural interferences (solver/constrained/CDR-INTERFERENCE.md): the body geometry agrees with the
// kinematics, each check refuses at one side of its limit and passes at the other, and the workspace with them
// is a subset of the workspace without. CONTIMO_PROPERTY_COUNT sets the number of random cases (default 300).
#include <gtest/gtest.h>

#include <cstdlib>
#include <random>

#include "../../solver/constrained/src/cdr_interference.hpp"
#include "contimo/constrained_ik.hpp"
#include "contimo/robot_description.hpp"
#include "contimo/workspace.hpp"

namespace contimo {
namespace {

constexpr double kPi = 3.14159265358979323846;

RobotDescription cdr_file() { return load_robot_file(std::string(CONTIMO_SOURCE_ROBOT_DIR) + "/cdr.json"); }

int property_count() {
  const char* v = std::getenv("CONTIMO_PROPERTY_COUNT");
  return v ? std::max(1, std::atoi(v)) : 300;
}

// Two translators at q_min bent by 90 deg straight at each other: their horizontal tubes overlap.
struct Facing {
  std::array<double, 3> q;
  std::array<cdr::Vec2, 3> w;
};
Facing facing(const CdrParams& p) {
  const auto c = cdr::chains(p);
  const cdr::Vec2 d = (c[1].u - c[0].u).head<2>().normalized();
  Facing f;
  f.q = {p.q_min, p.q_min, p.q_max};
  f.w = {0.5 * kPi * d, -0.5 * kPi * d, cdr::Vec2::Zero()};
  return f;
}

TEST(CdrInterference, BodyEndsAtTheTipAndTheTubeIsTheTubeAxis) {
  const CdrParams p = cdr_file().cdr();
  const auto chains = cdr::chains(p);
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> uq(p.q_min, p.q_max), ut(0.0, p.max_bending), ud(-kPi, kPi);
  for (int k = 0; k < property_count(); ++k) {
    const std::size_t i = static_cast<std::size_t>(k % 3);
    const double q = uq(rng), t = ut(rng), d = ud(rng);
    const cdr::Vec2 w = t * cdr::Vec2(std::cos(d), std::sin(d));
    const cdr::Body b = cdr::body(p, chains[i], q, w);
    const cdr::TubeAxis ax = cdr::tube_axis(p, chains[i], q, w);
    EXPECT_LT((b[5] - cdr::tip(p, chains[i], q, w)).norm(), 1e-12) << "case " << k;
    EXPECT_LT((b[2] - ax.top).norm(), 1e-12) << "case " << k;
    EXPECT_LT((b[3] - (ax.top + p.tube_length * ax.dir)).norm(), 1e-12) << "case " << k;
    // Each joint's middle point lies on its arc: as far from both ends as the half-arc chord.
    const double half_chord = t > 1e-9 ? 2 * (p.joint_length / t) * std::sin(0.25 * t) : 0.5 * p.joint_length;
    EXPECT_NEAR((b[1] - b[0]).norm(), half_chord, 1e-12);
    EXPECT_NEAR((b[2] - b[1]).norm(), half_chord, 1e-12);
    EXPECT_NEAR((b[4] - b[3]).norm(), half_chord, 1e-12);
    EXPECT_NEAR((b[5] - b[4]).norm(), half_chord, 1e-12);
  }
}

TEST(CdrInterference, FacingTranslatorsCollideAndStraightOnesDoNot) {
  CdrParams p = cdr_file().cdr();
  p.interference.structural = true;
  const auto chains = cdr::chains(p);
  const Facing f = facing(p);
  const cdr::InterferenceHit hit = cdr::structural_interference(p, chains, f.q, f.w, Vec3::Zero());
  EXPECT_EQ(hit.kind, cdr::InterferenceKind::translators);
  EXPECT_EQ(hit.a, 0);
  EXPECT_EQ(hit.b, 1);
  EXPECT_LT(hit.clearance, -0.01);
  // All three straight at mid travel: clear, and the least clearance is positive.
  const std::array<double, 3> mid{0.34, 0.34, 0.34};
  const std::array<cdr::Vec2, 3> straight{cdr::Vec2::Zero(), cdr::Vec2::Zero(), cdr::Vec2::Zero()};
  const cdr::InterferenceHit clear = cdr::structural_interference(p, chains, mid, straight, Vec3::Zero());
  EXPECT_EQ(clear.kind, cdr::InterferenceKind::none);
  EXPECT_GT(clear.clearance, 0.0);
}

// Each limit at both sides: a configuration's own least distance, with the allowance just below and just above.
TEST(CdrInterference, EveryCheckRefusesJustInsideItsLimitAndPassesJustOutside) {
  CdrParams p = cdr_file().cdr();
  p.interference.structural = true;
  p.interference.guideway_clearance = 0.0;
  const auto chains = cdr::chains(p);
  const std::array<double, 3> q{0.25, 0.40, 0.30};
  const std::array<cdr::Vec2, 3> w{cdr::Vec2(-0.9, 0.2), cdr::Vec2(0.3, -0.6), cdr::Vec2(0.1, 0.8)};
  std::array<cdr::Body, 3> b;
  for (std::size_t i = 0; i < 3; ++i) b[i] = cdr::body(p, chains[i], q[i], w[i]);
  double translators = 1e9, guideways = 1e9;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j)
      for (std::size_t s = 0; s < 5; ++s) {
        if (j > i)
          for (std::size_t r = 0; r < 5; ++r)
            translators = std::min(translators, cdr::segment_distance(b[i][s], b[i][s + 1], b[j][r], b[j][r + 1]));
        if (j != i)
          guideways = std::min(guideways, cdr::segment_distance(b[i][s], b[i][s + 1], p.q_min * chains[j].u,
                                                                p.q_max * chains[j].u));
      }
  ASSERT_GT(translators, 0.005);
  ASSERT_GT(guideways, 0.005);
  // Translators: the envelope diameter just above the least distance interferes, just below does not.
  p.interference.body_diameter = translators + 1e-4;
  EXPECT_EQ(cdr::structural_interference(p, chains, q, w, Vec3::Zero()).kind, cdr::InterferenceKind::translators);
  p.interference.body_diameter = translators - 1e-4;
  EXPECT_EQ(cdr::structural_interference(p, chains, q, w, Vec3::Zero()).kind, cdr::InterferenceKind::none);
  // Guideways, with the translators' envelope out of the way.
  p.interference.body_diameter = 1e-3;
  p.interference.guideway_clearance = guideways + 1e-4;
  EXPECT_EQ(cdr::structural_interference(p, chains, q, w, Vec3::Zero()).kind, cdr::InterferenceKind::guideway);
  p.interference.guideway_clearance = guideways - 1e-4;
  EXPECT_EQ(cdr::structural_interference(p, chains, q, w, Vec3::Zero()).kind, cdr::InterferenceKind::none);
  // The design cuboid: its top plane from either side, and a side wall.
  p.interference.workspace_box = true;
  Vec3 lo, hi;
  cdr::workspace_box(p, lo, hi);
  const double lt = 2 * p.joint_length + p.tube_length;
  EXPECT_NEAR(hi.z(), p.q_min * std::sin(p.inclination) + 0.5 * lt, 1e-15);
  EXPECT_NEAR(lo.z(), p.q_min * std::sin(p.inclination) - lt, 1e-15);  // a straight translator at q_min
  EXPECT_NEAR(hi.z() - lo.z(), 1.5 * lt, 1e-15);
  EXPECT_NEAR(hi.x(), lt, 1e-15);
  EXPECT_EQ(cdr::structural_interference(p, chains, q, w, Vec3(0, 0, hi.z() + 1e-4)).kind,
            cdr::InterferenceKind::outside_box);
  EXPECT_EQ(cdr::structural_interference(p, chains, q, w, Vec3(0, 0, hi.z() - 1e-4)).kind,
            cdr::InterferenceKind::none);
  EXPECT_EQ(cdr::structural_interference(p, chains, q, w, Vec3(lt + 1e-4, 0, hi.z() - 0.1)).kind,
            cdr::InterferenceKind::outside_box);
}

TEST(CdrInterference, RobotFileSwitchesItOnAndOldFilesStayAsTheyWere) {
  const RobotDescription old = cdr_file();
  EXPECT_FALSE(old.cdr().interference.structural);
  EXPECT_FALSE(old.cdr().interference.workspace_box);
  EXPECT_EQ(describe_json(parse_robot_description(describe_json(old), old.source)), describe_json(old));
  EXPECT_EQ(describe_json(old).find("interference"), std::string::npos);
  std::string text = describe_json(old);
  text.insert(text.rfind('}'), ",\"interference\":{\"structural\":true,\"workspace_box\":true,\"guideway_clearance\":0.015}");
  const RobotDescription on = parse_robot_description(text, "on.json");
  EXPECT_TRUE(on.cdr().interference.structural);
  EXPECT_TRUE(on.cdr().interference.workspace_box);
  EXPECT_DOUBLE_EQ(on.cdr().interference.guideway_clearance, 0.015);
  EXPECT_DOUBLE_EQ(on.cdr().interference.body_diameter, on.cdr().tube_diameter);
  EXPECT_EQ(describe_json(parse_robot_description(describe_json(on), "on.json")), describe_json(on));
  std::string bad = describe_json(old);
  bad.insert(bad.rfind('}'), ",\"interference\":{\"structural\":1}");
  try {
    parse_robot_description(bad, "bad.json");
    ADD_FAILURE() << "a non-boolean switch was accepted";
  } catch (const RobotFileError& e) {
    EXPECT_NE(std::string(e.what()).find("interference.structural"), std::string::npos) << e.what();
  }
}

TEST(CdrInterference, SolutionCheckNamesTheInterference) {
  RobotDescription d = cdr_file();
  std::get<CdrParams>(d.params).interference.structural = true;
  const auto m = make_model(d);
  const CdrParams& p = d.cdr();
  const Facing f = facing(p);
  Solution s;
  s.robot = RobotType::cdr;
  for (int i = 0; i < 3; ++i) {
    const auto ii = static_cast<std::size_t>(i);
    s.actuation(i) = f.q[ii];
    s.bending_angle(i) = f.w[ii].norm();
    s.bending_plane(i) = std::atan2(f.w[ii].y(), f.w[ii].x());
  }
  const StructuralInterference hit = structural_interference(*m, s);
  EXPECT_EQ(hit.kind, "translator-translator");
  EXPECT_EQ(hit.chain, 1);
  EXPECT_EQ(hit.other, 2);
  EXPECT_NE(hit.message().find("translators 1 and 2"), std::string::npos) << hit.message();
  // The shipped file (switch off) reports nothing for the same configuration.
  EXPECT_FALSE(structural_interference(*make_model(cdr_file()), s).interferes());
}

TEST(CdrInterference, WorkspaceWithTheStructuralModelIsASubsetAndSmaller) {
  RobotDescription d = cdr_file();
  WorkspaceRequest r;
  r.resolution = 0.02;
  r.threads = 2;
  const WorkspaceResult tubes = analyse_workspace(*make_model(d), r);
  std::get<CdrParams>(d.params).interference.structural = true;
  const WorkspaceResult all = analyse_workspace(*make_model(d), r);
  ASSERT_EQ(tubes.status, Status::ok);
  ASSERT_EQ(all.status, Status::ok);
  ASSERT_EQ(tubes.inside.size(), all.inside.size());
  for (std::size_t k = 0; k < all.inside.size(); ++k) ASSERT_LE(all.inside[k], tubes.inside[k]) << "cell " << k;
  EXPECT_LT(all.count, tubes.count);
  EXPECT_EQ(all.rejected_by_interference, tubes.count - all.count + tubes.rejected_by_interference);
  // A feasible cell's position is feasible through the single-point check too, and an excluded one is not.
  const auto structural = make_model(d);
  for (std::size_t k = 0; k < all.inside.size(); k += 97) {
    const int nx = all.cells[0], ny = all.cells[1];
    const int ix = static_cast<int>(k % static_cast<std::size_t>(nx));
    const int iy = static_cast<int>((k / static_cast<std::size_t>(nx)) % static_cast<std::size_t>(ny));
    const int iz = static_cast<int>(k / (static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny)));
    EXPECT_EQ(cdr_position_feasible(*structural, all.centre(ix, iy, iz), true), all.inside[k] != 0);
  }
}

}  // namespace
}  // namespace contimo
