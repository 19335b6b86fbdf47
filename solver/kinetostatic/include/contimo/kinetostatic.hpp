#pragma once
//! Load-aware kinetostatic model of the Continuum Delta Robot (solver/MODELS.md §3): planar Kirchhoff rods per
//! continuum joint, solved by shooting. Plain value types in, a status plus a result out. SI units.

#include <Eigen/Core>

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "contimo/robot_description.hpp"
#include "contimo/types.hpp"

namespace contimo {

//! What loads the robot: gravity on its rods, tubes and platform, and a wrench on the platform centre.
struct Load {
  bool gravity = true;                      //!< weights of rods, tubes and platform
  std::optional<Vec3> gravity_direction;    //!< unit vector; default: the robot file's gravity direction
  Vec3 force = Vec3::Zero();                //!< external force on the platform centre [N]
  Vec3 moment = Vec3::Zero();               //!< external moment on the platform [N m] (a reaction, see README)
};

//! The shooting unknowns of a solution: give them back as the warm start of the next request.
struct ShootingState {
  //! Per translator i, rows 4i..4i+3: base force along e_i and along +Z [N], base moment [N m], plane azimuth [rad].
  Eigen::Matrix<double, 12, 1> rods = Eigen::Matrix<double, 12, 1>::Zero();
  Vec3 actuation = Vec3::Zero();  //!< slider positions q [m]
  Vec3 position = Vec3::Zero();   //!< platform centre P [m]
};

//! Inverse problem: platform position and load -> actuation.
struct KinetostaticIkRequest {
  Vec3 target = Vec3::Zero();                //!< platform centre [m]
  Load load;
  std::optional<ShootingState> warm_start;   //!< a previous solution's state; else the constant-curvature seed
  bool sample_shapes = false;                //!< fill TranslatorResult::shape (the only allocation of a solve)
};

//! Forward problem: actuation and load -> platform position.
struct KinetostaticFkRequest {
  Vec3 actuation = Vec3::Zero();             //!< slider positions q [m]
  Load load;
  std::optional<ShootingState> warm_start;
  bool sample_shapes = false;
};

//! One translator at equilibrium.
struct TranslatorResult {
  Vec3 tip_force = Vec3::Zero();    //!< force of the translator on the platform, at its attachment [N]
  Vec3 tip_moment = Vec3::Zero();   //!< bending moment of the translator on the platform [N m]
  Vec3 base_force = Vec3::Zero();   //!< force of the translator on its slider [N]
  Vec3 base_moment = Vec3::Zero();  //!< reaction moment the slider holds [N m]
  double pj_bending = 0.0;          //!< tangent angle at the PJ end (= tube inclination) [rad]
  double dj_bending = 0.0;          //!< tangent turn across the DJ [rad]
  std::vector<Vec3> shape;          //!< centreline from slider to platform, one point per integration node [m]
};

//! How well the solution satisfies the model's equations (all zero at an exact equilibrium).
struct EquilibriumResidual {
  double position = 0.0;  //!< largest tip-to-attachment distance [m]
  double tangent = 0.0;   //!< largest tip tangent deviation from vertical [rad]
  double force = 0.0;     //!< norm of the platform's force imbalance [N]
};

//! Result of a kinetostatic solve. Fields as for constant curvature where they apply.
struct KinetostaticResult {
  Status status = Status::invalid_request;
  std::string message;  //!< empty when ok
  Vec3 pose = Vec3::Zero();           //!< platform centre [m]
  Vec3 actuation = Vec3::Zero();      //!< slider positions q [m]
  Vec3 bending_angle = Vec3::Zero();  //!< per translator: PJ bending (tube inclination) [rad]
  Vec3 bending_plane = Vec3::Zero();  //!< azimuth of each bending plane [rad]
  Mat3 jacobian = Mat3::Zero();       //!< dP/dq at constant load [-]
  Mat3 inverse_jacobian = Mat3::Zero();  //!< dq/dP at constant load [-]
  Mat3 compliance = Mat3::Zero();     //!< dP/dF of the platform force at constant q [m/N]
  std::array<TranslatorResult, 3> translators;
  Vec3 constraint_moment = Vec3::Zero();  //!< moment the parallel-disk constraints apply to hold the platform's orientation [N m]
  EquilibriumResidual residual;
  LimitInfo limit;
  int iterations = 0;   //!< Levenberg-Marquardt iterations, all stages and load steps
  int load_steps = 0;   //!< 0: solved at the full load directly; else the number of load increments used
  SeedSource seed_source = SeedSource::default_seed;  //!< request: the warm start converged; else the cc seed
  ShootingState state;  //!< the warm start for the next request
};

//! How the rods are integrated along each continuum joint.
enum class Integrator {
  rk4,  //!< classical Runge-Kutta, order 4, 4 stages per step
  rk6,  //!< Butcher's Runge-Kutta, order 6, 7 stages per step
};

//! Numerical settings.
struct KinetostaticOptions {
  int steps_per_joint = 6;      //!< integration steps over each continuum joint (6 RK6 steps: more accurate than RK4 with 20)
  int max_iterations = 60;      //!< per Levenberg-Marquardt stage
  double tolerance = 1e-11;     //!< on the scaled residual (positions / L, tangents, forces / (K_b / L^2))
  int max_load_steps = 32;      //!< load increments allowed when a cold solve fails
  Integrator integrator = Integrator::rk6;  //!< last, so existing aggregate initialisations keep their meaning
};

class KinetostaticSolver;

//! The kinetostatic model of one CDR. Immutable after construction: one instance may serve many threads.
class KinetostaticModel {
 public:
  //! Never throws for a planar robot: its requests are answered with invalid_request.
  explicit KinetostaticModel(RobotDescription description, KinetostaticOptions options = {});
  ~KinetostaticModel();
  KinetostaticModel(const KinetostaticModel&) = delete;
  KinetostaticModel& operator=(const KinetostaticModel&) = delete;

  //! Position and load -> actuation. Never throws.
  KinetostaticResult ik(const KinetostaticIkRequest& request) const;
  //! Actuation and load -> position. Never throws.
  KinetostaticResult fk(const KinetostaticFkRequest& request) const;

  const RobotDescription& description() const { return description_; }
  const KinetostaticOptions& options() const { return options_; }
  //! Bending stiffness of one continuum joint, K_b = n_b E pi d^4 / 64 [N m^2].
  double bending_stiffness() const;

 private:
  RobotDescription description_;
  KinetostaticOptions options_;
  std::unique_ptr<const KinetostaticSolver> solver_;  // null for a robot that is not a CDR
};

}  // namespace contimo
