#include "contimo_wire/job_wire.hpp"

#include <cmath>

#include "contimo_wire/calibration_validate.hpp"
#include <limits>

namespace contimo::wire {

std::optional<std::string> validate_job_goal(const contimo_msgs::Request& r) {
  if (r.job().empty()) return "job_start: the job goal is missing";
  const contimo_msgs::JobGoal& g = r.job()[0];
  if (g.kind() == contimo_msgs::JOB_CALIBRATE || g.kind() == contimo_msgs::JOB_BACKLASH ||
      g.kind() == contimo_msgs::JOB_DESIGN)
    return validate_json_goal(r);  // calibration_wire.cpp: the goal is JSON in motion_spec
  if (g.kind() != contimo_msgs::JOB_WORKSPACE)
    return "job_start: unknown job kind " + std::to_string(g.kind()) +
           " (0: workspace, 1: calibrate, 2: backlash, 3: design)";
  if (!std::isfinite(g.resolution()) || !std::isfinite(g.phi()))
    return "job_start: resolution and phi must be finite";
  if (g.resolution() != 0.0 &&
      (g.resolution() < min_workspace_resolution || g.resolution() > max_workspace_resolution))
    return "job_start: resolution " + std::to_string(g.resolution()) + " m is outside [" +
           std::to_string(min_workspace_resolution) + ", " + std::to_string(max_workspace_resolution) +
           "] (0: the default)";
  if (std::abs(g.phi()) > 8.0) return "job_start: phi must be within [-8, 8] rad";
  return std::nullopt;
}

WorkspaceRequest to_workspace(const contimo_msgs::JobGoal& goal, RobotType robot) {
  WorkspaceRequest w;
  w.resolution = goal.resolution() != 0.0 ? goal.resolution()
                 : robot == RobotType::cdr ? default_cdr_resolution
                                           : default_planar_resolution;
  w.phi = goal.phi();
  w.interference = !goal.interference_off();
  return w;
}

contimo_msgs::JobGoal workspace_goal(const WorkspaceRequest& request) {
  contimo_msgs::JobGoal g;
  g.kind(contimo_msgs::JOB_WORKSPACE);
  g.resolution(request.resolution);
  g.phi(request.phi);
  g.interference_off(!request.interference);
  return g;
}

const char* to_string(JobState s) {
  switch (s) {
    case JobState::queued: return "queued";
    case JobState::running: return "running";
    case JobState::completed: return "completed";
    case JobState::cancelled: return "cancelled";
    case JobState::failed: return "failed";
  }
  return "unknown";
}

const char* job_state_name(int32_t state) { return to_string(static_cast<JobState>(state)); }

void to_msg(const WorkspaceResult& in, contimo_msgs::WorkspaceResultMsg& out) {
  out.robot_type(static_cast<int32_t>(in.robot));
  out.resolution(in.resolution);
  out.phi(in.phi);
  out.interference(in.interference);
  for (std::size_t k = 0; k < 3; ++k) {
    out.origin()[k] = in.origin(static_cast<Eigen::Index>(k));
    out.cells()[k] = in.cells[k];
  }
  std::vector<uint8_t> bits((in.inside.size() + 7) / 8, 0);
  for (std::size_t i = 0; i < in.inside.size(); ++i)
    if (in.inside[i]) bits[i / 8] = static_cast<uint8_t>(bits[i / 8] | (1u << (i % 8)));
  out.inside_bits(std::move(bits));
  out.count(in.count);
  out.measure(in.measure);
  out.rejected_by_interference(in.rejected_by_interference);
  out.elapsed_s(in.elapsed_s);
}

std::optional<WorkspaceResult> from_msg(const contimo_msgs::WorkspaceResultMsg& in) {
  WorkspaceResult w;
  w.status = Status::ok;
  w.robot = in.robot_type() == static_cast<int32_t>(RobotType::planar) ? RobotType::planar : RobotType::cdr;
  w.resolution = in.resolution();
  w.phi = in.phi();
  w.interference = in.interference();
  uint64_t n = 1;
  for (std::size_t k = 0; k < 3; ++k) {
    w.origin(static_cast<Eigen::Index>(k)) = in.origin()[k];
    w.cells[k] = in.cells()[k];
    if (in.cells()[k] < 0) return std::nullopt;
    // 2^30 x 2^30 x 16 cells wrapped to 0 and matched empty bits: the grid's cells then indexed past `inside`.
    const auto c = static_cast<uint64_t>(in.cells()[k]);
    if (c != 0 && n > std::numeric_limits<uint64_t>::max() / c) return std::nullopt;
    n *= c;
  }
  if (in.inside_bits().size() != (n + 7) / 8) return std::nullopt;
  w.inside.resize(n);
  std::size_t count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    w.inside[i] = (in.inside_bits()[i / 8] >> (i % 8)) & 1u;
    count += w.inside[i];
  }
  if (count != in.count()) return std::nullopt;
  w.count = count;
  w.measure = in.measure();
  w.rejected_by_interference = in.rejected_by_interference();
  w.elapsed_s = in.elapsed_s();
  return w;
}

}  // namespace contimo::wire
