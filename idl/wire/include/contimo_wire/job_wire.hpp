#pragma once
//! Jobs on the wire: JobGoal -> WorkspaceRequest, WorkspaceResult <-> WorkspaceResultMsg (one bit per cell),
//! job states. Part of the one IDL/solver seam.

#include <cstdint>
#include <optional>
#include <string>

#include "contimo.h"
#include "contimo/workspace.hpp"
#include "contimo_wire/job_state.hpp"

namespace contimo::wire {

//! Workspace goals: resolution 0 (the default) or within these bounds [m].
inline constexpr double min_workspace_resolution = 5e-4;
inline constexpr double max_workspace_resolution = 0.1;
inline constexpr double default_cdr_resolution = 0.005;
inline constexpr double default_planar_resolution = 0.001;

//! Checks Request.job of a job_start: kind known, numbers finite, resolution 0 or in range.
//! The grid size (which needs the robot) is checked by the daemon with workspace_cells().
std::optional<std::string> validate_job_goal(const contimo_msgs::Request& r);

//! The goal as a workspace request for a robot of this type (resolution 0: the type's default).
WorkspaceRequest to_workspace(const contimo_msgs::JobGoal& goal, RobotType robot);
//! Client side: a workspace goal for job_start.
contimo_msgs::JobGoal workspace_goal(const WorkspaceRequest& request);

//! The name of a JobReply.state number (to_string of its JobState).
const char* job_state_name(int32_t state);

//! Result -> message, the cells packed 8 per byte (bit i of byte i/8, LSB first; x fastest, then y, then z).
void to_msg(const WorkspaceResult& in, contimo_msgs::WorkspaceResultMsg& out);
//! Message -> result (outcome completed). nullopt when the cell counts and the bits disagree (never from a
//! well-behaved daemon; a client must not index past the bits).
std::optional<WorkspaceResult> from_msg(const contimo_msgs::WorkspaceResultMsg& in);

}  // namespace contimo::wire
