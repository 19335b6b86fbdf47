#pragma once
//! Trajectories: trapezoidal velocity profiles on linked task-space paths (lines, arcs, circles, rectangles,
//! polylines), actuator-space point-to-point moves and pick-and-place, sampled at a control cycle with IK
//! warm-started from the previous sample and checked against limits and singularities at every sample.
//! SI units. CDR poses are (x, y, z); planar poses are (x, y, phi).

#include <optional>
#include <string>
#include <vector>

#include "contimo/robot_model.hpp"

namespace contimo {

//! Trapezoidal velocity profile over a distance, from the closed form; triangular when the distance is short.
struct Trapezoid {
  double distance = 0.0;  //!< [path units]
  double v_peak = 0.0, accel = 0.0, decel = 0.0;
  double t_accel = 0.0, t_cruise = 0.0, t_decel = 0.0;  //!< [s]

  struct State {
    double s, v, a;  //!< position along the path, velocity, acceleration
  };
  double duration() const { return t_accel + t_cruise + t_decel; }
  bool triangular() const { return t_cruise == 0.0; }
  //! State at time t (clamped to [0, duration]).
  State at(double t) const;
};

//! The profile for `distance` with velocity and acceleration limits (deceleration = a_max unless given).
//! Empty when a limit is not positive and finite, or the distance is negative or not finite.
std::optional<Trapezoid> make_trapezoid(double distance, double v_max, double a_max, std::optional<double> d_max = {});

//! One geometric piece of a task-space path.
struct Segment {
  enum class Kind { line, arc, actuator } kind = Kind::line;
  Vec3 start = Vec3::Zero(), end = Vec3::Zero();  //!< line: poses; actuator: actuations
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  //!< arc: centre in XY [m]
  double radius = 0.0, start_angle = 0.0, sweep = 0.0;  //!< arc [m, rad, rad]; sweep signed
  double dwell_after = 0.0;                              //!< rest at the end of this segment [s] (rest-to-rest only)

  //! Pose (or actuation) at fraction u in [0, 1]; the third coordinate moves linearly in u.
  Vec3 at(double u) const;
  //! d pose / d u at fraction u (its length in the path metric is constant along a segment).
  Vec3 derivative(double u) const;
};

Segment line(const Vec3& from, const Vec3& to);
//! Arc about `centre` (XY) of `radius`, from `start_angle` through `sweep` (signed) at third coordinate
//! going from `third_from` to `third_to` (CDR: z [m]; planar: phi [rad]).
Segment arc(const Eigen::Vector2d& centre, double radius, double start_angle, double sweep, double third_from,
            double third_to);
//! Actuator-space point-to-point move, every actuator synchronised to finish together.
Segment actuator_move(const Vec3& from, const Vec3& to);
//! A rectangle of `width` x `height` with lower-left corner `corner` (third coordinate held), as 4 lines.
std::vector<Segment> rectangle(const Vec3& corner, double width, double height);
//! Lines through the given poses.
std::vector<Segment> polyline(const std::vector<Vec3>& points);
//! Pick-and-place (CDR: z is up): pick -> lift by h -> traverse -> lower by h -> place, dwelling at both ends.
std::vector<Segment> pick_and_place(const Vec3& pick, const Vec3& place, double lift, double dwell_pick,
                                    double dwell_place);

enum class Linking {
  rest_to_rest,  //!< every segment its own trapezoid, at rest between segments (the planar paper's square)
  continuous     //!< one profile over the whole linked path at constant cruise speed (the planar paper's circle)
};

//! Which model the plan's IK must use (motion spec key "model").
enum class MotionModel {
  constant_curvature,  //!< the RobotModel given to plan_trajectory
  kinetostatic         //!< the CDR under MotionSpec::load: plan with plan_loaded_trajectory
                       //!< (contimo/loaded_robot_model.hpp, kinetostatic library); plan_trajectory refuses it,
                       //!< so a caller without that library cannot plan a loaded motion as an unloaded one
};

//! The constant payload of a kinetostatic plan (motion spec key "load"). It mirrors contimo::Load, which this
//! library cannot see (the kinetostatic library depends on the solver, not the other way round).
struct MotionLoad {
  bool gravity = true;                     //!< weights of rods, tubes and platform
  std::optional<Vec3> gravity_direction;   //!< unit vector; default: the robot file's
  Vec3 force = Vec3::Zero();               //!< external force on the platform centre [N] (the payload's weight)
  Vec3 moment = Vec3::Zero();              //!< external moment on the platform [N m]
};

//! What to plan. Velocity and acceleration limits are along the path: m/s and m/s^2 in task space (for the
//! planar robot phi counts with `rotation_radius` metres per radian); per actuator units for actuator moves.
struct MotionSpec {
  std::vector<Segment> segments;
  Linking linking = Linking::rest_to_rest;
  double v_max = 0.05, a_max = 0.2;
  std::optional<double> d_max;
  double cycle_time = 0.020;                      //!< sampling period [s] (planar paper §III-A: 20 ms control cycle)
  std::optional<Vec3> actuator_velocity_limit;    //!< |dq_i/dt| bound per actuator, checked when given
  std::optional<double> rotation_radius;          //!< planar: metres of path per radian of phi (default r_p)
  std::optional<Vec3> seed;                       //!< IK seed for the first sample (default: the IK default)
  std::size_t max_samples = 200000;               //!< refuse longer plans (bounded work per request)
  MotionModel model = MotionModel::constant_curvature;
  MotionLoad load;                                //!< kinetostatic only
};

//! Why a trajectory was refused.
enum class CheckKind : int {
  none = 0,
  invalid_spec,          //!< limits, segments or cycle time unusable
  unreachable,           //!< a sample lies outside the workspace
  actuation_limit,
  bending_limit,
  passive_joint_limit,
  actuator_velocity,     //!< an actuator would move faster than its limit
  singular,              //!< a sample's singularity measure is below the robot's threshold
  singularity_crossing,  //!< a determinant changes sign between two samples (a crossing sampling would miss)
  not_converged,
  interference,          //!< CDR: a sample's configuration hits a structural interference or leaves the design
                         //!< cuboid (robot file `interference`; solver/constrained/CDR-INTERFERENCE.md)
};
const char* to_string(CheckKind k);

struct TrajectorySample {
  double t = 0.0;             //!< [s]
  int segment = 0;            //!< index into MotionSpec::segments
  double s = 0.0, v = 0.0, a = 0.0;  //!< path position [m], speed [m/s], acceleration [m/s^2] along the path
  Vec3 pose = Vec3::Zero();
  Vec3 actuation = Vec3::Zero();
  Vec3 actuation_velocity = Vec3::Zero();  //!< analytic, from the inverse Jacobian and the path velocity
  Vec3 bending_angle = Vec3::Zero();
  double singularity = 0.0;   //!< min(inverse_condition_a, min_b): the smaller dimensionless measure
  int det_a_sign = 0, det_b_sign = 0;
};

struct Trajectory {
  Status status = Status::invalid_request;
  std::string message;
  CheckKind failure = CheckKind::none;
  int failed_sample = -1;         //!< index of the first violating sample
  double failed_time = 0.0;       //!< [s]
  Vec3 failed_pose = Vec3::Zero();
  double duration = 0.0;          //!< [s]
  double length = 0.0;            //!< total path length [m] (actuator moves: largest actuator travel)
  std::vector<TrajectorySample> samples;  //!< empty unless status is ok: no partial trajectory is passed off
};

//! Plans and checks a motion for one robot. Never throws.
Trajectory plan_trajectory(const RobotModel& robot, const MotionSpec& spec);

//! Parses a motion spec (JSON, documented in the README). Throws std::invalid_argument naming the key.
MotionSpec parse_motion_spec(const std::string& json_text);
//! The spec as JSON that parse_motion_spec reads back to an equal spec (segments as line, arc or actuator;
//! doubles exactly). Sends a spec built in code over the wire. Throws std::invalid_argument on NaN or infinities,
//! which JSON cannot hold.
std::string motion_spec_to_json(const MotionSpec& spec);

}  // namespace contimo
