// Workspace analysis as a job: the grid (packed one bit per cell in the result, 1/8 of the grid kept).
#include <cmath>

#include "contimo/workspace.hpp"
#include "contimo_service/job_kind.hpp"
#include "contimo_service/robot_set.hpp"
#include "contimo_wire/job_wire.hpp"

namespace contimo::service {
namespace {

class WorkspaceJob final : public JobKind {
 public:
  WorkspaceJob(std::unique_ptr<RobotModel> model, WorkspaceRequest request)
      : model_(std::move(model)), request_(request) {}
  int32_t kind() const override { return contimo_msgs::JOB_WORKSPACE; }

  Status run(const std::function<bool(double)>& progress, const std::atomic<bool>& cancel,
             std::string& message) override {
    // analyse_workspace calls this at least every 0.25 s and polls `cancel` itself every 10 ms.
    WorkspaceResult w = analyse_workspace(*model_, request_, &cancel,
                                          [&](const WorkspaceProgress& p) { progress(p.fraction()); });
    message = w.message;
    if (w.status == Status::ok) wire::to_msg(w, result_);
    model_.reset();  // what is kept until the result expires is the packed grid only
    return w.status;
  }

  void fill_result(contimo_msgs::JobReply& job, contimo_msgs::Reply&) const override { job.workspace({result_}); }

 private:
  std::unique_ptr<RobotModel> model_;  // the job's own: solver models are not shared between threads
  WorkspaceRequest request_;
  contimo_msgs::WorkspaceResultMsg result_;
};

}  // namespace

PreparedJob make_workspace_job(const Work& work, const JobConfig& config) {
  const RobotModel* robot = work.robots->find(work.request.robot());
  WorkspaceRequest request = wire::to_workspace(work.request.job()[0], robot->type());
  request.threads = config.threads;
  const std::uint64_t cells = workspace_cells(*robot, request);
  if (cells == 0 || cells > config.max_cells) {
    const double dims = robot->type() == RobotType::cdr ? 3.0 : 2.0;
    // The hint must itself be accepted: the cell count is not exactly a power of the resolution (the grid rounds
    // each axis), so step up from the estimate, rounded up to the micrometre the message prints, until it fits.
    double coarser = request.resolution * std::pow(static_cast<double>(cells) / static_cast<double>(config.max_cells), 1.0 / dims);
    WorkspaceRequest probe = request;
    for (int i = 0; i < 100; ++i) {
      probe.resolution = coarser = std::ceil(coarser * 1e6) / 1e6;
      const std::uint64_t n = workspace_cells(*robot, probe);
      if (n > 0 && n <= config.max_cells) break;
      coarser *= 1.01;
    }
    return {nullptr, "job_start: a grid of " + std::to_string(cells) + " cells at " + std::to_string(request.resolution) +
                         " m is more than this daemon's limit of " + std::to_string(config.max_cells) +
                         " cells; use a resolution of at least " + std::to_string(coarser) + " m"};
  }
  return {std::make_unique<WorkspaceJob>(make_model(robot->description()), request), ""};
}

}  // namespace contimo::service
