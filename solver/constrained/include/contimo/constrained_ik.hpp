#pragma once
//! Constrained inverse kinematics: the pose nearest a target within every limit of the robot
//! (actuation, bending, planar passive joints, CDR tube interference). Plain types; Ipopt stays internal.
//! Ipopt 3.11 with MUMPS is not thread-safe: ConstrainedIk::solve serialises on a process-wide lock, and
//! parallel solves belong in separate processes (service/ipopt_pool).

#include <optional>
#include <string>
#include <vector>

#include "contimo/robot_model.hpp"

namespace contimo {

//! When the constrained solver runs.
enum class ConstrainedPolicy : int {
  fallback = 0,  //!< Newton IK first; Ipopt only when Newton's answer is unreachable or violates a constraint
  always = 1,    //!< Ipopt every time
};

//! Primal and dual point of a previous constrained solve, for Ipopt's warm_start_init_point. Opaque to
//! clients: store the one a result returns and send it back with the next request of the same robot.
struct WarmStart {
  std::vector<double> x, z_lower, z_upper, lambda;
  bool empty() const { return x.empty(); }
};

struct ConstrainedOptions {
  double tolerance = 1e-6;      //!< target met (status ok) when the remaining distance is below this [m]
  double seed_weight = 1e-8;    //!< weight of |actuation - seed|^2 against |pose - target|^2
  bool interference = true;     //!< CDR: keep the tubes' axes at least a tube diameter apart
  double min_singularity = 0.0; //!< keep every chain's normalised |B_ii| (serial measure) above this; 0: off
  int max_iterations = 300;     //!< Ipopt iterations
};

//! Targets as in IkRequest: CDR (x, y, z) [m]; planar (x, y, phi) [m, m, rad]. Seed: actuation [m].
struct ConstrainedIkRequest {
  Vec3 target = Vec3::Zero();
  std::optional<Vec3> seed;
  ConstrainedPolicy policy = ConstrainedPolicy::fallback;
  ConstrainedOptions options;
  WarmStart warm_start;
};

//! A constraint at its bound at the answer, e.g. "actuation q2 upper", "bending 1", "interference 1-3".
struct ActiveConstraint {
  std::string name;
  double value = 0.0;  //!< the constrained quantity [m or rad]; for interference the axis distance [m]
  double bound = 0.0;  //!< the bound it sits at
};

//! What Ipopt reported when it ran: backend details, for logs and diagnostics; decisions read the common result.
struct IpoptDetails {
  int status = 0;            //!< Ipopt's ApplicationReturnStatus
  std::string status_name;   //!< its name ("Solve_Succeeded", ...)
  int iterations = 0;
  bool warm_started = false; //!< the request's warm start was used (ConstrainedIk::solve says when it is not)
};

struct ConstrainedIkResult {
  //! Pose, actuation, bending, Jacobians of the answer. status: ok (target met within tolerance),
  //! nearest_feasible (the nearest pose satisfying every constraint), not_converged or invalid_request.
  Solution solution;
  double distance = 0.0;         //!< remaining distance to the target [m] (planar: phi weighted by r_p)
  double max_violation = 0.0;    //!< largest constraint violation at the answer [m or rad]
  std::vector<ActiveConstraint> active;
  //! Set when Ipopt ran; empty when Newton's answer already satisfied everything (fallback).
  std::optional<IpoptDetails> ipopt;
  bool used_ipopt() const { return ipopt.has_value(); }
  WarmStart warm_start;          //!< send back with the next request (empty when Ipopt did not run)
};

//! Constrained IK for one robot model (which must outlive it).
class ConstrainedIk {
 public:
  explicit ConstrainedIk(const RobotModel& model);
  //! Never throws; validates the request, then solves (one Ipopt at a time per process). The request's warm start
  //! is not used when Newton reaches the target (its configuration is then the start): from another target's
  //! answer it costs Ipopt more iterations than it saves.
  ConstrainedIkResult solve(const ConstrainedIkRequest& request) const;

 private:
  const RobotModel& model_;
};

//! Interference of the CDR's tubes at a solved configuration: the smallest axis distance of each pair
//! (1-2, 1-3, 2-3) minus the tube diameter [m]; negative means the tubes collide. Zero for planar robots.
Vec3 tube_clearance(const RobotModel& model, const Solution& solution);

//! The first structural interference of a solved CDR configuration (robot file `interference`: translators
//! against each other and against the guideways, the platform in the design cuboid;
//! solver/constrained/CDR-INTERFERENCE.md). kind "none" when clear, when the file turns the model off, or for
//! planar robots. Chains are 1-based here, as in messages.
struct StructuralInterference {
  std::string kind = "none";  //!< none, translator-translator, translator-guideway, outside-workspace-cuboid
  int chain = 0, other = 0;   //!< the translator and the other translator (or the guideway's chain); 0 if n/a
  double clearance = 0.0;     //!< distance minus the allowed distance [m]; negative when it interferes
  bool interferes() const { return kind != "none"; }
  std::string message() const;  //!< a sentence naming it, empty when clear
};
StructuralInterference structural_interference(const RobotModel& model, const Solution& solution);

}  // namespace contimo
