#pragma once
// The CDR's structural interferences (CDR paper §2.2, read in solver/constrained/CDR-INTERFERENCE.md): each
// translator as a polyline through its joints' ends and middles and its tube's ends, checked against the other
// translators and against the guideways; and the design cuboid Omega_initial for the platform. Pure geometry,
// allocation-free: the workspace analysis calls it per cell and root combination.

#include <array>
#include <cmath>

#include "cdr_geometry.hpp"

namespace contimo::cdr {

//! What a configuration hits first, in the order the checks run.
enum class InterferenceKind { none, tubes, translators, guideway, outside_box };

inline const char* to_string(InterferenceKind k) {
  switch (k) {
    case InterferenceKind::none: return "none";
    case InterferenceKind::tubes: return "tube-tube";
    case InterferenceKind::translators: return "translator-translator";
    case InterferenceKind::guideway: return "translator-guideway";
    case InterferenceKind::outside_box: return "outside-workspace-cuboid";
  }
  return "?";
}

struct InterferenceHit {
  InterferenceKind kind = InterferenceKind::none;
  int a = -1, b = -1;       //!< chains (0-based); for a guideway hit, b is the guideway's chain
  double clearance = 0.0;   //!< distance minus the allowed distance [m] (negative: interferes)
};

//! Points along one translator: slider (p_ipe), PJ middle, PJ end (p_imp), tube end (p_imd), DJ middle,
//! DJ end (p_ide, the attachment point). Consecutive points are the body's five segments.
using Body = std::array<Vec3, 6>;

inline Body body(const CdrParams& p, const Chain& c, double q, const Vec2& w) {
  const double L = p.joint_length, D = p.tube_length, t = w.norm();
  const Vec2 e = t > 1e-9 ? Vec2(w / t) : Vec2(1.0, 0.0);
  const Vec3 S = q * c.u;
  // The part of a joint from its vertical end to arc fraction f, as the step along e and down (closed form,
  // smooth through t = 0). The PJ starts vertical at the slider; the DJ ends vertical at the platform.
  auto step = [&](double f) {
    const double dx = L * f * arc::versinc(f * t), dz = L * f * arc::sinc(f * t);
    return Vec3(dx * e.x(), dx * e.y(), -dz);
  };
  const Vec3 half = step(0.5), whole = step(1.0);  // each used twice (the workspace grid calls this per cell)
  Body b;
  b[0] = S;
  b[1] = S + half;
  b[2] = S + whole;
  const double st = std::sin(t);
  b[3] = b[2] + D * Vec3(st * e.x(), st * e.y(), -std::cos(t));
  b[5] = b[3] + whole;
  b[4] = b[5] - half;
  return b;
}

//! Distance between segments [a0, a1] and [b0, b1].
inline double segment_distance(const Vec3& a0, const Vec3& a1, const Vec3& b0, const Vec3& b1) {
  double s = 0.0, r = 0.0;
  const Vec3 da = a1 - a0, db = b1 - b0;
  if (db.squaredNorm() < 1e-24) {
    s = da.squaredNorm() < 1e-24 ? 0.0 : std::clamp((b0 - a0).dot(da) / da.squaredNorm(), 0.0, 1.0);
    return (a0 + s * da - b0).norm();
  }
  if (da.squaredNorm() < 1e-24) {
    r = std::clamp((a0 - b0).dot(db) / db.squaredNorm(), 0.0, 1.0);
    return (b0 + r * db - a0).norm();
  }
  closest_params(a0, da, b0, db, s, r);
  return (a0 + s * da - (b0 + r * db)).norm();
}

//! The cuboid Omega_initial of CDR paper §2.2: 2 L_trans x 2 L_trans wide, 1.5 L_trans tall, centred on the Z
//! axis, its top 0.5 L_trans above the first slider at q_min (so its bottom is the lowest platform position, a
//! straight translator at q_min); L_trans = 2 L + D.
inline void workspace_box(const CdrParams& p, Vec3& lo, Vec3& hi) {
  const double lt = 2 * p.joint_length + p.tube_length, top = p.q_min * std::sin(p.inclination) + 0.5 * lt;
  lo = Vec3(-lt, -lt, top - 1.5 * lt);
  hi = Vec3(lt, lt, top);
}

//! The structural checks (not the tube clearance, which cdr_geometry.hpp has with gradients) for three
//! translators at (q_i, w_i) holding the platform at P. The first hit, or kind none with the least clearance.
inline InterferenceHit structural_interference(const CdrParams& p, const std::array<Chain, 3>& chains,
                                               const std::array<double, 3>& q, const std::array<Vec2, 3>& w,
                                               const Vec3& P) {
  const CdrInterference& in = p.interference;
  InterferenceHit best;
  best.clearance = 1e9;
  if (in.workspace_box) {
    Vec3 lo, hi;
    workspace_box(p, lo, hi);
    const double c = std::min((P - lo).minCoeff(), (hi - P).minCoeff());
    if (c < 0.0) return {InterferenceKind::outside_box, -1, -1, c};
    best.clearance = c;
  }
  if (!in.structural) return best;
  std::array<Body, 3> bodies;
  for (std::size_t i = 0; i < 3; ++i) bodies[i] = body(p, chains[i], q[i], w[i]);
  // Translator against translator: every segment pair of two bodies at least one envelope diameter apart.
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = i + 1; j < 3; ++j)
      for (std::size_t a = 0; a < 5; ++a)
        for (std::size_t b = 0; b < 5; ++b) {
          const double c =
              segment_distance(bodies[i][a], bodies[i][a + 1], bodies[j][b], bodies[j][b + 1]) - in.body_diameter;
          if (c < 0.0) return {InterferenceKind::translators, static_cast<int>(i), static_cast<int>(j), c};
          if (c < best.clearance) best = {InterferenceKind::none, static_cast<int>(i), static_cast<int>(j), c};
        }
  // Translator against another translator's guideway (the rail over the slider travel q_min..q_max). Its own
  // rail is not checked: a straight translator hangs L cos(alpha) (20 mm at 70 deg) from the rail's axis below
  // its slider, so the real mount must hold it off the rail by an amount the paper does not give.
  for (std::size_t g = 0; g < 3; ++g) {
    const Vec3 g0 = p.q_min * chains[g].u, g1 = p.q_max * chains[g].u;
    for (std::size_t i = 0; i < 3; ++i) {
      if (i == g) continue;
      for (std::size_t a = 0; a < 5; ++a) {
        const double c = segment_distance(bodies[i][a], bodies[i][a + 1], g0, g1) - in.guideway_clearance;
        if (c < 0.0) return {InterferenceKind::guideway, static_cast<int>(i), static_cast<int>(g), c};
        if (c < best.clearance) best = {InterferenceKind::none, static_cast<int>(i), static_cast<int>(g), c};
      }
    }
  }
  return best;
}

//! Whether the segments of a and b could come closer than `gap`: false only when their bounding boxes are more
//! than gap (plus 1 nm, above any rounding of segment_distance) apart on some axis combination. A segment lies in
//! the box of its ends, so boxes that far apart keep every pair of their segments that far apart.
template <std::size_t N, std::size_t M>
inline bool boxes_within(const std::array<Vec3, N>& a, const std::array<Vec3, M>& b, double gap) {
  Vec3 alo = a[0], ahi = a[0], blo = b[0], bhi = b[0];
  for (const Vec3& v : a) alo = alo.cwiseMin(v), ahi = ahi.cwiseMax(v);
  for (const Vec3& v : b) blo = blo.cwiseMin(v), bhi = bhi.cwiseMax(v);
  const Vec3 apart = (blo - ahi).cwiseMax(alo - bhi).cwiseMax(Vec3::Zero());
  const double limit = gap + 1e-9;
  return apart.squaredNorm() <= limit * limit;
}

//! structural_interference(...).kind == none, for a platform already inside the design cuboid, answered
//! faster: a pair of bodies (or a body and a guideway) whose bounding boxes are farther apart than the allowed
//! distance cannot interfere, so their segment pairs are not measured. The workspace grid asks this per cell.
inline bool structurally_clear(const CdrParams& p, const std::array<Chain, 3>& chains, const std::array<double, 3>& q,
                               const std::array<Vec2, 3>& w) {
  const CdrInterference& in = p.interference;
  std::array<Body, 3> bodies;
  for (std::size_t i = 0; i < 3; ++i) bodies[i] = body(p, chains[i], q[i], w[i]);
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = i + 1; j < 3; ++j) {
      if (!boxes_within(bodies[i], bodies[j], in.body_diameter)) continue;
      for (std::size_t a = 0; a < 5; ++a)
        for (std::size_t b = 0; b < 5; ++b)
          if (segment_distance(bodies[i][a], bodies[i][a + 1], bodies[j][b], bodies[j][b + 1]) - in.body_diameter < 0.0)
            return false;
    }
  for (std::size_t g = 0; g < 3; ++g) {
    const std::array<Vec3, 2> rail{p.q_min * chains[g].u, p.q_max * chains[g].u};
    for (std::size_t i = 0; i < 3; ++i) {
      if (i == g || !boxes_within(bodies[i], rail, in.guideway_clearance)) continue;
      for (std::size_t a = 0; a < 5; ++a)
        if (segment_distance(bodies[i][a], bodies[i][a + 1], rail[0], rail[1]) - in.guideway_clearance < 0.0)
          return false;
    }
  }
  return true;
}

}  // namespace contimo::cdr
