#pragma once
//! The design study over the wire (JOB_DESIGN): its goal as JSON text in Request.motion_spec, its result as JSON
//! text in Reply.description, as calibrate and backlash carry theirs (calibration_wire.hpp says why: no IDL
//! struct grows). Parsing checks every bound before the daemon allocates anything for a peer's numbers; the
//! robot-dependent checks (parameter names, the grid's size) are the job's, at job_start.
//!
//!   goal    {"sweeps": [{"name": "alpha"|"L"|"r_base", "from": x, "to": y, "step": s}, ...] (SI: rad, m),
//!            "resolution": m, "phi": rad, "interference": bool, "structural": bool, "box": bool (both optional),
//!            "hold": "tube"|"translator", "method": "grid"|"alpha", "alpha": m, "slice": [index, count]}
//!   result  {"robot": "cdr"|"planar", "names": [...], "elapsed_s": s,
//!            "designs": [{"index": i, "values": [...], "measure": m^3|m^2, "cells": n,
//!                         "rejected_by_interference": n, "status": code, "message": text,
//!                         "boundary": [[x, y], ...] (planar)}]}

#include <optional>
#include <string>

#include "contimo/design_study.hpp"

namespace contimo::wire {

//! A design job's goal: the study (its `measure` and `threads` do not travel: the daemon picks them) and the
//! planar workspace method.
struct DesignGoal {
  DesignStudyRequest study;
  bool alpha_shapes = false;  //!< planar: the planar paper's alpha-shape method instead of grid cells
  double alpha = 0.005;       //!< its alpha-disk radius [m]
};

//! Bounds a peer cannot exceed. A study of at most max_designs designs keeps a result of about 200 bytes per
//! CDR design (a few kB more per planar one, its boundary) within a few MB; max_slices as many daemons.
inline constexpr std::size_t max_designs = 10000;
inline constexpr std::size_t max_slices = 64;
inline constexpr double min_design_resolution = 1e-3;
inline constexpr double max_design_resolution = 0.1;
//! A goal without a resolution: the grid of `contimo design` (coarser than a workspace job's: a study is many).
inline constexpr double default_design_cdr_resolution = 0.01;
inline constexpr double default_design_planar_resolution = 0.002;

//! nullopt when valid (then `out`, if given, holds the goal), else the reason, prefixed "job_start (design): ".
std::optional<std::string> parse_design_goal(const std::string& text, DesignGoal* out = nullptr);
//! Client side: the goal's JSON text (parse_design_goal reads it back to an equal goal).
std::string design_goal_json(const DesignGoal& goal);

//! A finished slice (or study) as JSON text, and back. design_result_of returns nullopt (and why) for text that
//! is not one: a client must not trust a reply's shape.
std::string design_result_json(const DesignStudyResult& r);
std::optional<DesignStudyResult> design_result_of(const std::string& text, std::string& problem);

}  // namespace contimo::wire
