#pragma once
//! Plain value types shared by every part of the solver: statuses, requests, results.
//! All quantities are SI: metres, radians, seconds.

#include <Eigen/Core>

#include <array>
#include <optional>
#include <string>

namespace contimo {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

//! The robot families the solver models.
enum class RobotType { cdr, planar };

//! The one status vocabulary: of a solve, of a feature (workspace, calibration), of a service call. The IDL's
//! STATUS_* constants mirror these values one-to-one (static_asserts in the wire library); 0..7 come from the
//! solver and its features, 100 and up only from the service and the client library.
enum class Status : int {
  ok = 0,
  unreachable = 1,      //!< no solution at all (outside the geometric workspace)
  limit_violation = 2,  //!< solutions exist only outside a limit; the nearest one is reported
  not_converged = 3,    //!< the iteration did not reach tolerance
  invalid_request = 4,  //!< NaN, infinity, wrong size, unknown robot or input kind
  nearest_feasible = 5, //!< constrained IK: the target is not reachable within limits; the nearest feasible pose
  singular = 6,         //!< a trajectory passes through or too near a singularity
  cancelled = 7,        //!< a long analysis (workspace, calibration) stopped on request
  // The service's: never returned by a solver call.
  overloaded = 100,         //!< the queue (or this client's share of it) is full; retry later
  deadline_exceeded = 101,  //!< the request's deadline passed before or during the solve
  shutting_down = 102,      //!< the daemon is stopping
  internal = 103,           //!< a bug or a crashed worker process; the request may be retried
  timeout = 104,            //!< client-side only: no reply within the call's timeout; never on the wire
};
//! A status a solver call may return (0..7), as opposed to the service's (100 and up).
inline bool is_solver_status(Status s) { return static_cast<int>(s) >= 0 && static_cast<int>(s) <= 7; }

//! Which limit a `limit_violation` refers to.
enum class LimitKind : int { none = 0, actuation = 1, bending = 2, passive_joint = 3 };

//! Where the initial guess of a solve came from.
enum class SeedSource : int { default_seed = 0, request = 1, client_cache = 2 };

const char* to_string(Status s);
const char* to_string(LimitKind k);
const char* to_string(SeedSource s);
const char* to_string(RobotType t);

//! Inverse kinematics: a target pose, optionally a seed actuation (warm start).
//! CDR: target = platform position (x, y, z) [m]; seed = slider positions q [m].
//! Planar: target = pose (x, y, phi) [m, m, rad]; seed = tendon displacements [m].
struct IkRequest {
  Vec3 target = Vec3::Zero();
  std::optional<Vec3> seed;
};

//! What the numbers of an FK request mean.
enum class FkInput : int {
  actuation = 0,  //!< CDR: slider positions q [m]; planar: tendon displacements [m]
  curvature = 1,  //!< planar only: segment curvatures kappa [1/m]
};

//! Forward kinematics: actuation (or curvature), optionally a seed pose (assembly mode / warm start).
struct FkRequest {
  Vec3 input = Vec3::Zero();
  FkInput kind = FkInput::actuation;
  std::optional<Vec3> seed;
};

//! Dimensionless singularity measures of the normalised constraint matrices.
struct Singularity {
  double inverse_condition_a = 0.0;  //!< sigma_min / sigma_max of normalised A; 0 at a parallel (type II) singularity
  double min_b = 0.0;                //!< smallest |B_ii| of normalised B; 0 at a serial (type I) singularity
  int det_a_sign = 0;                //!< sign of det A (a change along a path means a type II crossing)
  int det_b_sign = 0;                //!< sign of det B
  bool near_singular = false;        //!< either measure below the robot's threshold
};

//! The limit that made a solution infeasible, when status is limit_violation.
struct LimitInfo {
  LimitKind kind = LimitKind::none;
  int chain = -1;  //!< 0-based chain index
  double value = 0.0, lower = 0.0, upper = 0.0;
};

//! Result of any kinematic solve. Fields that do not apply to a robot family stay zero.
struct Solution {
  RobotType robot = RobotType::cdr;
  Status status = Status::invalid_request;
  std::string message;  //!< empty when ok; a sentence a person can act on otherwise

  Vec3 pose = Vec3::Zero();           //!< CDR: (x, y, z) [m]; planar: (x, y, phi) [m, m, rad]
  Vec3 actuation = Vec3::Zero();      //!< CDR: slider q [m]; planar: tendon displacement [m]
  Vec3 bending_angle = Vec3::Zero();  //!< per chain [rad] (CDR: of each joint, PJ and DJ alike)
  Vec3 bending_plane = Vec3::Zero();  //!< CDR: azimuth delta of each bending plane [rad]
  Vec3 curvature = Vec3::Zero();      //!< planar: kappa [1/m]
  std::array<double, 6> passive_angles{};  //!< planar: joints M_1..M_3 then P_1..P_3 [rad]

  Mat3 jacobian = Mat3::Zero();  //!< d pose / d actuation
  Mat3 inverse_jacobian = Mat3::Zero();  //!< d actuation / d pose; zero at a serial singularity (B singular)
  Mat3 a = Mat3::Zero();         //!< dh/dx (constraint matrix, pose)
  Mat3 b = Mat3::Zero();         //!< dh/d(actuation variable): CDR q, planar kappa (solver/MODELS.md §2.6, §4.6)
  Singularity singularity;

  std::array<int, 3> roots_per_chain{};  //!< IK: roots found per chain (warm: next to the seed; cold: within the bending limit; every root on the
                                         //!< bending interval when none of those is feasible); FK: 1
  int iterations = 0;    //!< Newton steps (IK: root refinements summed over chains)
  double residual = 0.0;  //!< largest constraint error at the solution [m]
  LimitInfo limit;
  SeedSource seed_source = SeedSource::default_seed;
};

}  // namespace contimo
