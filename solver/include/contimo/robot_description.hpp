#pragma once
//! Robot descriptions: every dimension and limit of a robot, loaded from a JSON file.

#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "contimo/types.hpp"

namespace contimo {

//! Kinetostatic (load-aware) parameters of the CDR; defaults are estimates to be calibrated.
struct CdrMaterial {
  double youngs_modulus = 62e9;       //!< [Pa]
  double backbone_diameter = 1.2e-3;  //!< [m]
  int backbones = 5;                  //!< backbones per continuum joint
  double rod_linear_density = 0.05;   //!< [kg/m] per joint
  double tube_mass = 0.06;            //!< [kg], lumped at the tube midpoint
  double platform_mass = 0.10;        //!< [kg]
  Vec3 gravity = Vec3(0.0, 0.0, -9.81);  //!< [m/s^2]
};

//! The CDR's structural interferences beyond the tube clearance (CDR paper §2.2 as read in
//! solver/constrained/CDR-INTERFERENCE.md). Off unless the robot file's `interference` block turns them on.
struct CdrInterference {
  bool structural = false;        //!< check translator bodies against each other and against the guideways
  double body_diameter = 0.0;     //!< envelope diameter of a joint or tube [m] (file default: the tube diameter)
  double guideway_clearance = 0.0;  //!< least distance of a translator's axis from a guideway's axis [m]
  bool workspace_box = false;     //!< the platform must lie in the cuboid Omega_initial
};

//! Continuum Delta Robot (CDR paper; solver/MODELS.md §2).
struct CdrParams {
  double inclination = 0.0;              //!< alpha: guideway angle above the XY plane [rad] (the chains' mean)
  std::array<double, 3> chain_inclination{};  //!< alpha_i of each guideway [rad] (what the model uses)
  std::array<double, 3> slider_offset{};      //!< o_i: the PJ disk sits at S_i = (q_i + o_i) u_i [m]
  std::array<double, 3> azimuth{};       //!< beta_i: guideway azimuths [rad]
  double q_min = 0.0, q_max = 0.0;       //!< slider travel along each guideway [m]
  double joint_length = 0.0;             //!< L: length of the PJ and of the DJ [m]
  double tube_length = 0.0;              //!< D: rigid tube between PJ and DJ [m]
  double tube_diameter = 0.0;            //!< d_t, for the interference constraint [m]
  double max_bending = 0.0;              //!< largest bending angle of a joint [rad]
  std::array<double, 3> attach_radius{}; //!< |r_i|: platform attachment radius [m]
  std::array<double, 3> attach_angle{};  //!< phi_i: platform attachment azimuth [rad]
  CdrMaterial material;
  CdrInterference interference;

  //! True when every guideway has the same inclination and no slider offset: the form that the kinetostatic
  //! and constrained solvers model.
  bool uniform_guideways() const {
    return chain_inclination[1] == chain_inclination[0] && chain_inclination[2] == chain_inclination[0] &&
           slider_offset == std::array<double, 3>{};
  }
};

//! One chain's map from tendon displacement dl [m] to segment curvature kappa [1/m]: the linear model of eq. (1)
//! or one of the 13 regression families of Table I (contimo/actuation_function.hpp; solver/calibration/README.md).
struct ActuationFunction {
  int function = 0;                  //!< 0: linear, kappa = dl / (a l_C); 1..13: the Table I family
  double tendon_offset = 0.010;      //!< a: tendon distance from the backbone [m] (linear model)
  double drum_radius = 0.010;        //!< r_act: tendon displacement per motor radian [m/rad]
  std::vector<double> coefficients;  //!< k_0.. of the family (SI: kappa in 1/m, dl in m); unused by the linear model
};

//! How tendon displacement maps to curvature on the planar robot: the file's `actuation` block. Every chain uses
//! `map` unless the file gives the chain its own (PlanarChain::actuation holds what each chain uses).
struct PlanarActuator {
  enum class Model { linear, regression } model = Model::linear;  //!< regression: a Table I family (`map.function`)
  ActuationFunction map;             //!< the default map of every chain
  double min = 0.0, max = 0.0;       //!< tendon displacement range of every chain [m]
};

//! One kinematic chain of the planar robot (planar paper §II-B; solver/MODELS.md §4), all in (CF)_0.
struct PlanarChain {
  std::array<double, 2> base{};  //!< B_i (x, y) [m]
  double orientation = 0.0;      //!< psi_i: segment i leaves B_i along R(psi_i) y [rad]
  double segment_length = 0.0;   //!< l_C,i [m]
  double tip_extension = 0.0;    //!< l_CE,i [m]
  double link_length = 0.0;      //!< l_st,i [m]
  double joint_radius = 0.0;     //!< r_p,i: platform joint P_i in polar form in the platform frame [m]
  double joint_angle = 0.0;      //!< theta_p,i [rad]
  ActuationFunction actuation;   //!< dl -> kappa of this chain
};

//! Stepper motors of the planar robot, for the backlash estimate of eq. (10).
struct MotorParams {
  int steps_per_revolution = 0;                //!< n_spr
  std::array<int, 3> min_detectable_steps{};  //!< n_S,i: steps after a reversal before the tip moves
};

//! Planar tendon-actuated 3-FbRR robot (planar paper; solver/MODELS.md §4).
struct PlanarParams {
  std::array<PlanarChain, 3> chains;  //!< what the model uses, per chain
  double max_bending = 0.0;           //!< |theta_i| limit [rad]
  double passive_min = 0.0, passive_max = 0.0;  //!< passive joint range at M_i and P_i [rad]
  PlanarActuator actuator;
  std::optional<MotorParams> motor;
  //! How the file placed the bases: by radius and polar angles (the shipped form), else by points.
  std::optional<double> base_radius;
  std::array<double, 3> base_angle{};  //!< polar angles of B_i when base_radius is set [rad]

  //! The mean of a chain value, exactly the value when the three are equal.
  double mean(double PlanarChain::*field) const {
    const double a = chains[0].*field;
    return a + ((chains[1].*field - a) + (chains[2].*field - a)) / 3.0;
  }
};

//! Numerical settings of a robot's solvers.
struct SolverOptions {
  double singularity_threshold = 0.02;  //!< flag near_singular below this (dimensionless)
  int max_iterations = 50;
  double tolerance = 1e-13;             //!< on the constraint residual [m]
};

//! Where a calibrated robot file came from (the file's `calibration` block; written by `contimo calibrate`).
struct CalibrationRecord {
  std::string measurements;     //!< the measurement file's name
  std::string sha256;           //!< its SHA-256 digest (hex)
  std::string date;             //!< UTC, ISO 8601
  std::string method;           //!< how the fit was made, e.g. the two steps and Ceres
  int selected_function = 0;    //!< planar: the Table I family chosen; 0 for the CDR
  std::vector<std::pair<std::string, double>> residuals;  //!< named figures, e.g. "test_position_rms" [m]
};

struct RobotDescription {
  std::string name;         //!< what requests call it, e.g. "cdr"
  std::string title;        //!< one line for people
  std::string source;       //!< the file it came from
  RobotType type = RobotType::cdr;
  std::variant<CdrParams, PlanarParams> params;
  SolverOptions solver;
  std::optional<CalibrationRecord> calibration;

  const CdrParams& cdr() const { return std::get<CdrParams>(params); }
  const PlanarParams& planar() const { return std::get<PlanarParams>(params); }
};

//! A robot file that cannot be used; what() names the file, the key and the problem.
class RobotFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

//! Reads and checks a robot file. Throws RobotFileError.
RobotDescription load_robot_file(const std::string& path);
//! Parses robot JSON text (comments allowed); `source` names it in error messages. Throws RobotFileError.
RobotDescription parse_robot_description(const std::string& json_text, const std::string& source);
//! The description as a JSON object (the `describe` command), SI units.
std::string describe_json(const RobotDescription& robot, int indent = 2);

}  // namespace contimo
