#pragma once
// The shooting problem of the CDR under load (internal). Unknowns X (18): per translator i the base force
// (along e_i, along Z), base moment and plane azimuth delta_i (4i..4i+3), then q (12..14) and P (15..17).
// Residuals R (15): per translator the tip tangent angle and (tip - attachment) / L (4i..4i+3), then the
// platform force balance / (K_b / L^2) (12..14). IK frees q, FK frees P; each is a square 15 x 15 system.

#include <memory>

#include "contimo/kinetostatic.hpp"
#include "contimo/robot_model.hpp"
#include "lm.hpp"
#include "rod.hpp"

namespace contimo::kin {

using Vec15 = Eigen::Matrix<double, 15, 1>;
using Vec18 = Eigen::Matrix<double, 18, 1>;
using Mat15 = Eigen::Matrix<double, 15, 15>;
using Mat15x18 = Eigen::Matrix<double, 15, 18>;

enum class Mode { ik, fk };

//! Loads of one evaluation, already scaled by the load fraction.
struct Loads {
  Vec3 gravity = Vec3::Zero();  // [m/s^2], zero when gravity is off
  Vec3 force = Vec3::Zero();    // external force plus the platform's weight [N]
};

//! The translators' tip states and PJ end angles of an evaluation (values).
struct Tips {
  std::array<RodState<double>, 3> tip{};
  std::array<double, 3> phi_tube{};
};

//! Residual R and Jacobian J (15 x 18) at X under the given loads, as evaluate() gives them, and the tips.
struct Linearisation {
  bool valid = false;
  Vec18 X = Vec18::Zero();
  Vec3 gravity = Vec3::Zero(), force = Vec3::Zero();
  Vec15 R = Vec15::Zero();
  Mat15x18 J = Mat15x18::Zero();
  Tips tips;
};

}  // namespace contimo::kin

namespace contimo {

class KinetostaticSolver {
 public:
  KinetostaticSolver(const RobotDescription& description, const KinetostaticOptions& options);

  KinetostaticResult solve(kin::Mode mode, const Vec3& given, const Load& load,
                           const std::optional<ShootingState>& warm, bool sample_shapes) const;

  double stiffness() const { return stiffness_; }
  //! Residual and (optionally) the 15 x 18 Jacobian at X: exposed for the tests.
  //! `tips`, when given, receives the tip states (with J: the dual numbers' values, the same bits as plain ones).
  bool evaluate(const kin::Vec18& X, const kin::Loads& loads, kin::Vec15& R, kin::Mat15x18* J,
                kin::Tips* tips = nullptr) const;
  kin::Loads loads(const Load& load, double fraction) const;

 private:
  //! NL translators (all three, or one for the cold seed) shot together; delta: their plane azimuths.
  //! PlaneFixed: delta carries no derivative (for a Dual T), so the in-plane gravity is a plain constant.
  template <int NL, bool PlaneFixed = false, class T, class Sample>
  void shoot(const std::array<T, NL>& n0x, const std::array<T, NL>& n0y, const std::array<T, NL>& m0,
             const std::array<T, NL>& delta, const Vec3& g, std::array<kin::RodState<T>, NL>& tip,
             std::array<T, NL>& phi_tube, Sample&& sample) const;
  template <int N>
  void evaluate_with_jacobian(const kin::Vec18& X, const kin::Loads& loads, kin::Vec15& R, kin::Mat15x18& J,
                              kin::Tips* tips) const;
  //! The constant-curvature seed; `refine`: each translator's wrench refined alone against the cc tip.
  bool cold_seed(kin::Mode mode, const Vec3& given, const kin::Loads& loads, bool refine, kin::Vec18& X,
                 std::string& why) const;
  //! LM from X on the mode's 15 unknowns; `last`: the last evaluation with the Jacobian.
  kin::LmOutcome run(kin::Mode mode, kin::Vec18& X, const kin::Loads& loads, double mu, kin::Linearisation& last) const;
  void finish(kin::Mode mode, const kin::Vec18& X, const Load& load, const kin::Linearisation& last, bool sample_shapes,
              KinetostaticResult& out) const;

  const CdrParams p_;
  KinetostaticOptions options_;
  kin::RodParams rod_;
  double stiffness_, force_scale_, gravity_magnitude_;
  Vec3 gravity_direction_;
  std::array<Vec3, 3> u_, attach_;
  std::unique_ptr<RobotModel> cc_;  // the constant-curvature model: cold seeds
};

}  // namespace contimo
