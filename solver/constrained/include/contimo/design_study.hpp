#pragma once
//! Design studies: the workspace measure over a grid of design parameters, as the papers chose their robots'
//! dimensions (CDR paper §2.2: guideway angle alpha and joint length L; planar paper §II-C: base radius r_Base).
//! Each design is a robot description derived from a base file, and its workspace is analyse_workspace's.
//! Pure C++, deterministic, cancellable, with progress; one design at a time is the unit a daemon spreads.

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "contimo/robot_description.hpp"
#include "contimo/workspace.hpp"

namespace contimo {

//! One swept parameter: values from, from + step, ... up to `to` (inclusive within 1e-9 of a step). SI units.
struct DesignSweep {
  std::string name;  //!< cdr: "alpha" [rad], "L" [m]; planar: "r_base" [m]
  double from = 0.0, to = 0.0, step = 0.0;
  std::vector<double> values() const;
};

//! What the CDR keeps fixed while alpha and L change (CDR paper §2.2: "the parameters apart from alpha and L are
//! fixed"). The sliders' lowest horizontal distance from the axis d_op,min = q_min cos(alpha) and the travel
//! q_max - q_min are always the base file's; the tube either keeps its length D (Table 1) or gives way so that
//! the translator's straight length 2L + D stays the base file's.
enum class CdrHold { tube_length, translator_length };

struct DesignPoint;
//! How one design's workspace is measured instead of analyse_workspace's grid: the design's description in,
//! measure, status and (planar) boundary out. The planar paper's alpha-shape method plugs in here
//! (contimo/planar_alpha_workspace.hpp), so this library needs no CGAL.
using DesignMeasureFn = std::function<DesignPoint(const RobotDescription& design, const std::atomic<bool>* cancel)>;

struct DesignStudyRequest {
  std::vector<DesignSweep> sweeps;  //!< one or two; every combination is a design (the last sweep fastest)
  double resolution = 0.01;         //!< workspace grid spacing [m]
  double phi = 0.0;                 //!< planar: platform orientation [rad]
  bool interference = true;         //!< CDR: the interference checks the robot file turns on
  CdrHold hold = CdrHold::tube_length;
  int threads = 1;                  //!< designs evaluated in parallel (results do not depend on it)
  DesignMeasureFn measure;          //!< empty: the workspace grid at `resolution`
  //! CDR: set the robot file's structural-interference and Omega_initial switches for every design; empty:
  //! the file's.
  std::optional<bool> structural, workspace_box;
  //! Evaluate only the designs whose index i (in design_grid's order) has i % slice_count == slice_index: one
  //! slice per daemon when a study is spread over several (merge_design_slices joins them). Interleaved, not
  //! contiguous, so each slice gets its share of the cheap and the costly corners of the sweep.
  std::size_t slice_index = 0, slice_count = 1;
  //! The grid method: a design whose workspace grid has more cells is not evaluated (its status invalid_request,
  //! the message says how many); 0: no limit. A daemon bounds each running design's memory so.
  std::uint64_t max_cells = 0;
};

struct DesignPoint {
  std::size_t index = 0;       //!< position in design_grid's order (a slice's designs keep the whole study's)
  std::vector<double> values;  //!< the swept parameters, in the request's order
  double measure = 0.0;        //!< CDR volume [m^3]; planar area [m^2]
  std::size_t cells = 0, rejected_by_interference = 0;
  Status status = Status::invalid_request;
  std::string message;
  std::vector<Eigen::Vector2d> boundary;  //!< planar: the workspace's boundary cells (x, y) [m], for pictures
};

struct DesignStudyResult {
  Status status = Status::invalid_request;  //!< ok, cancelled or invalid_request
  std::string message;
  RobotType robot = RobotType::cdr;
  std::vector<std::string> names;  //!< swept parameter names
  std::vector<DesignPoint> designs;  //!< in index order (a slice: only its own)
  int optimum = -1;                //!< position in `designs` of the largest measure (the first of equal ones), -1 if none
  double elapsed_s = 0.0;
};

//! The study's designs (swept values per design), or an empty list and a message when the request is bad.
std::vector<std::vector<double>> design_grid(const RobotDescription& base, const DesignStudyRequest& request,
                                             std::string& problem);
//! The description of one design: the base with the swept parameters set. Throws std::invalid_argument when a
//! value is out of its range (e.g. alpha outside (0, pi/2), a non-positive length).
RobotDescription design_variant(const RobotDescription& base, const DesignStudyRequest& request,
                                const std::vector<double>& values);
//! One design's workspace (single-threaded); never throws.
DesignPoint evaluate_design(const RobotDescription& base, const DesignStudyRequest& request,
                            const std::vector<double>& values, const std::atomic<bool>* cancel = nullptr);

using DesignProgressFn = std::function<void(std::size_t done, std::size_t total, double elapsed_s)>;
//! Every design, `threads` at a time. `progress` after each design and at least every 0.25 s.
DesignStudyResult run_design_study(const RobotDescription& base, const DesignStudyRequest& request,
                                   const std::atomic<bool>* cancel = nullptr, const DesignProgressFn& progress = {});

//! The index of the largest measure among completed designs, -1 if none.
int design_optimum(const std::vector<DesignPoint>& designs);

//! The whole study from its completed slices (each with status ok): every design once, in index order, the
//! optimum recomputed, elapsed the longest slice's. `total` is the study's design count. A gap or a repeat, a
//! slice of another robot or other parameters: status internal with the reason.
DesignStudyResult merge_design_slices(const std::vector<DesignStudyResult>& slices, std::size_t total);

}  // namespace contimo
