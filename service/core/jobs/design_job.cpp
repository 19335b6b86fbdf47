// A design study (or one slice of it, when a client spreads a study over several daemons) as a job: the
// designs evaluated on the job's `threads` (--job-threads), progress after each design, cancel within one
// design's 10 ms poll. The result, for job_result's Reply.description: design_wire.hpp's JSON of the slice, each
// design with its index in the whole study so that the client can merge the slices.
#include <algorithm>

#include "contimo/design_study.hpp"
#include "contimo/planar_alpha_workspace.hpp"
#include "contimo_service/job_kind.hpp"
#include "contimo_service/robot_set.hpp"
#include "contimo_wire/design_wire.hpp"

namespace contimo::service {
namespace {

// The planar boundaries are for pictures (the CLI draws up to 9 designs' as dots): every design keeps at most
// its share of kMaxBoundaryPoints (at least 256), every k-th point, so that a fine study's result stays a few MB.
constexpr std::size_t kMaxBoundaryPoints = 200000;
void thin_boundaries(DesignStudyResult& r) {
  if (r.designs.empty()) return;
  const std::size_t keep = std::max<std::size_t>(256, kMaxBoundaryPoints / r.designs.size());
  for (DesignPoint& d : r.designs) {
    if (d.boundary.size() <= keep) continue;
    const std::size_t every = (d.boundary.size() + keep - 1) / keep;
    std::size_t n = 0;
    for (std::size_t i = 0; i < d.boundary.size(); i += every) d.boundary[n++] = d.boundary[i];
    d.boundary.resize(n);
  }
}

class DesignJob final : public JobKind {
 public:
  DesignJob(RobotDescription base, DesignStudyRequest request) : base_(std::move(base)), request_(std::move(request)) {}
  int32_t kind() const override { return contimo_msgs::JOB_DESIGN; }

  Status run(const std::function<bool(double)>& progress, const std::atomic<bool>& cancel,
             std::string& message) override {
    DesignStudyResult r = run_design_study(base_, request_, &cancel, [&](std::size_t done, std::size_t total, double) {
      progress(total ? static_cast<double>(done) / static_cast<double>(total) : 1.0);
    });
    message = r.message;
    if (r.status != Status::ok) return r.status;  // cancelled; invalid_request was refused at job_start
    thin_boundaries(r);
    result_ = wire::design_result_json(r);
    return Status::ok;
  }

  void fill_result(contimo_msgs::JobReply&, contimo_msgs::Reply& reply) const override { reply.description(result_); }

 private:
  RobotDescription base_;
  DesignStudyRequest request_;
  std::string result_;
};

}  // namespace

PreparedJob make_design_job(const Work& work, const JobConfig& config) {
  wire::DesignGoal goal;
  if (auto problem = wire::parse_design_goal(work.request.motion_spec(), &goal)) return {nullptr, *problem};
  const RobotDescription& base = work.robots->find(work.request.robot())->description();
  const char* what = "job_start (design): ";
  DesignStudyRequest& r = goal.study;
  if (r.resolution == 0.0)
    r.resolution = base.type == RobotType::cdr ? wire::default_design_cdr_resolution : wire::default_design_planar_resolution;
  r.threads = config.threads;
  // Each of the job's threads holds one design's grid (about a byte per cell): together within the daemon's
  // limit for one job, as a workspace job's one grid is.
  r.max_cells = std::max<std::uint64_t>(1, config.max_cells / static_cast<std::uint64_t>(std::max(1, config.threads)));
  if (goal.alpha_shapes) {
    if (base.type != RobotType::planar) return {nullptr, std::string(what) + "the alpha-shape method is for the planar robot"};
    AlphaWorkspaceRequest a;
    a.phi = r.phi;
    a.alpha = goal.alpha;
    r.measure = alpha_shape_measure(a);
  }
  // The robot-dependent checks run_design_study would make on the job's thread, made here so that a bad sweep
  // is refused at once: its parameter names, each value's range (the first and last designs hold every
  // parameter's extremes, and each range is an interval), and those two designs' grids against the cell limit.
  // A design between them whose grid is larger still (the CDR's box is not monotone in alpha) is refused by
  // evaluate_design on its own (r.max_cells): it fails, the job does not grow past the limit.
  std::string problem;
  const auto grid = design_grid(base, r, problem);
  if (grid.empty()) return {nullptr, what + problem};
  if (!r.measure) {
    WorkspaceRequest w;
    w.resolution = r.resolution;
    w.phi = r.phi;
    for (std::size_t corner : {std::size_t{0}, grid.size() - 1}) {
      std::uint64_t cells = 0;
      try {
        cells = workspace_cells(*make_model(design_variant(base, r, grid[corner])), w);
      } catch (const std::exception& e) {  // a value out of its range (alpha outside (0, pi/2), L <= 0)
        return {nullptr, what + std::string(e.what())};
      }
      if (cells > r.max_cells)
        return {nullptr, what + std::string("a design's grid of ") + std::to_string(cells) + " cells at " +
                             std::to_string(r.resolution) + " m is more than this daemon's limit of " +
                             std::to_string(r.max_cells) + " cells per design (--job-max-cells over --job-threads);"
                             " use a coarser resolution"};
    }
  }
  return {std::make_unique<DesignJob>(base, std::move(r)), ""};
}

}  // namespace contimo::service
