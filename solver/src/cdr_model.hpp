#pragma once
// Constant-curvature kinematics of the Continuum Delta Robot (solver/MODELS.md §2). Internal header.

#include <array>

#include "contimo/robot_model.hpp"

namespace contimo {

class CdrModel final : public RobotModel {
 public:
  explicit CdrModel(RobotDescription description);

  //! Horizontal reach rho(theta) and drop h(theta) of one translator, and their derivatives.
  struct Reach {
    double rho, h, drho, dh;
  };
  Reach reach(double theta) const;

  //! One IK root of a chain: bending angle and slider position.
  struct ChainRoot {
    double theta, q;
  };
  static constexpr int kMaxRoots = 8;
  //! Where to look for roots: next to a seed only, within the bending limit, or on all of [0, pi].
  enum class Search { near_seed, bending_range, everywhere };
  //! Roots of chain i for platform attachment point c; returns their count. near_seed: the nearest root on each
  //! side of `q_seed` (0 when none is near).
  int chain_roots(int i, const Vec3& c, std::array<ChainRoot, kMaxRoots>& roots, int* iterations = nullptr,
                  Search search = Search::everywhere, double q_seed = 0.0) const;

  //! chain_roots(..., Search::bending_range) without refining the roots bracketed outside [theta_lo, theta_hi]:
  //! returns those within (the same values), for callers that drop the others anyway (the workspace grid).
  int chain_roots_between(int i, const Vec3& c, double theta_lo, double theta_hi,
                          std::array<ChainRoot, kMaxRoots>& roots) const;

  //! The bracketing grid chain_roots scans: theta_k = k pi / kGrid, with h(theta_k) and rho(theta_k)^2 as it
  //! uses them (the workspace analysis repeats its grid values bit for bit to rule cells out without roots).
  static constexpr int kGrid = 64;
  const std::array<double, kGrid + 1>& grid_h() const { return grid_h_; }
  const std::array<double, kGrid + 1>& grid_rho2() const { return grid_rho2_; }

 protected:
  void do_ik(const IkRequest& request, Solution& out) const override;
  void do_fk(const FkRequest& request, Solution& out) const override;
  bool supports(FkInput kind) const override { return kind == FkInput::actuation; }

 private:
  struct Chain {
    Vec3 u;       // unit guideway direction: S_i = q_i u_i
    Vec3 attach;  // platform attachment offset: C_i = P + attach
    double beta;  // guideway azimuth, the bending-plane fallback at theta = 0
    double sin_alpha, inv_sin_alpha;  // of this guideway's inclination
    double offset;  // slider offset o_i: the PJ disk is at (q_i + o_i) u_i
  };
  // F(theta) of chain i: zero where the slider line meets the chain's reach curve.
  double chain_residual(const Vec3& c, const Chain& ch, double theta, double* derivative) const;
  // F at the bracketing grid's points 0..cells (chain_roots and chain_roots_between scan the same values).
  void grid_values(const Vec3& c, const Chain& ch, int cells, std::array<double, kGrid + 1>& values) const;
  // Bending vector w = theta e(delta) of a chain whose tip displacement is d, from the precomputed grid.
  Eigen::Vector2d bending_vector_guess(const Vec3& d) const;
  bool newton_fk(const std::array<Vec3, 3>& base, std::array<Eigen::Vector2d, 3>& w, int& iterations,
                 double& residual) const;
  // Fills A, B, J and the singularity measures from pose, actuation, bending angles and planes.
  void finish(Solution& out) const;

  const CdrParams& p_;
  std::array<Chain, 3> chains_;
  int bending_cells_ = kGrid;  // grid cells covering [0, max bending] and one more
  std::array<double, kGrid + 1> grid_rho_{}, grid_h_{}, grid_rho2_{};
};

}  // namespace contimo
