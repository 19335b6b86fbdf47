// The eq. 10 backlash map as a job. The result, for job_result's Reply.description: the whole map
// (calibration_report.hpp's backlash_map_json), from which the client writes the same CSV and SVG as --local.
#include "contimo/backlash.hpp"
#include "contimo/calibration_report.hpp"
#include "contimo_service/job_kind.hpp"
#include "contimo_service/robot_set.hpp"
#include "contimo_wire/calibration_wire.hpp"

namespace contimo::service {
namespace {

class BacklashJob final : public JobKind {
 public:
  BacklashJob(std::unique_ptr<RobotModel> model, BacklashOptions options)
      : model_(std::move(model)), options_(options) {}
  int32_t kind() const override { return contimo_msgs::JOB_BACKLASH; }

  Status run(const std::function<bool(double)>& progress, const std::atomic<bool>& cancel,
             std::string& message) override {
    BacklashMap map;
    try {
      map = backlash_map(*model_, options_, progress);  // progress after each grid row; false stops it
    } catch (const std::invalid_argument& e) {  // checked at job_start; kept as a failure, never a crash
      message = std::string("backlash: ") + e.what();
      return Status::invalid_request;
    }
    model_.reset();
    if (cancel.load()) return Status::cancelled;  // the map holds only the rows done
    result_ = backlash_map_json(map).dump();
    return Status::ok;
  }

  void fill_result(contimo_msgs::JobReply&, contimo_msgs::Reply& reply) const override { reply.description(result_); }

 private:
  std::unique_ptr<RobotModel> model_;  // the job's own
  BacklashOptions options_;
  std::string result_;
};

}  // namespace

PreparedJob make_backlash_job(const Work& work, const JobConfig&) {
  wire::BacklashGoal goal;
  if (auto problem = wire::parse_backlash_goal(work.request.motion_spec(), &goal)) return {nullptr, *problem};
  const RobotModel* robot = work.robots->find(work.request.robot());
  // backlash_map's own refusals, before a thread is spent on them.
  if (robot->type() != RobotType::planar)
    return {nullptr, "job_start (backlash): the backlash map (eq. 10) is defined for the planar robot; '" +
                         robot->name() + "' is a CDR"};
  if (!goal.motor && !robot->description().planar().motor)
    return {nullptr, "job_start (backlash): robot '" + robot->name() +
                         "' has no motor parameters (actuation.motor: steps_per_revolution, min_detectable_steps); "
                         "give them in the robot file or as options"};
  BacklashOptions options;
  options.phi = goal.phi;
  options.resolution = goal.resolution;
  options.motor = goal.motor;
  return {std::make_unique<BacklashJob>(make_model(robot->description()), options), ""};
}

}  // namespace contimo::service
