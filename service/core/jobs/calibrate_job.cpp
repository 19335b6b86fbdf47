// Calibration as a job: the measurements (CSV text in the goal) parsed at job_start, so a malformed file is
// refused at once with file:line:column; the fit (Ceres) on the job's thread. The result, for job_result's
// Reply.description: {"report": the keys of `contimo calibrate --json`, "robot_file": the calibrated robot
// file's text (when ok), "before_pairs"/"after_pairs": every row's predicted and measured pose, for plots}.
#include <ctime>

#include "contimo/calibration.hpp"
#include "contimo/calibration_report.hpp"
#include "contimo_service/job_kind.hpp"
#include "contimo_service/robot_set.hpp"
#include "contimo_wire/calibration_wire.hpp"

namespace contimo::service {
namespace {

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

class CalibrateJob final : public JobKind {
 public:
  CalibrateJob(RobotDescription nominal, Measurements data, CalibrationOptions options)
      : nominal_(std::move(nominal)), data_(std::move(data)), options_(options) {}
  int32_t kind() const override { return contimo_msgs::JOB_CALIBRATE; }

  Status run(const std::function<bool(double)>& progress, const std::atomic<bool>&, std::string& message) override {
    CalibrationResult r;
    try {
      r = calibrate(nominal_, data_, options_, progress);
    } catch (const std::exception& e) {  // calibrate() does not throw for data; a library's failure is not a crash
      message = std::string("calibrate: ") + e.what();
      return Status::internal;
    }
    message = r.message;
    if (r.status == Status::cancelled) return r.status;
    // Refused and not converged runs complete too: their report (why, which parameters) is the answer.
    nlohmann::json out = {{"report", calibration_report(r, data_)},
                          {"before_pairs", pairs_json(r.before_pairs)},
                          {"after_pairs", pairs_json(r.after_pairs)}};
    if (r.status == Status::ok) out["robot_file"] = calibrated_robot_json(r, utc_now());
    result_ = out.dump();
    data_ = {};  // the measurements are no longer needed: only the result is kept until it expires
    return Status::ok;
  }

  void fill_result(contimo_msgs::JobReply&, contimo_msgs::Reply& reply) const override { reply.description(result_); }

 private:
  RobotDescription nominal_;
  Measurements data_;
  CalibrationOptions options_;
  std::string result_;
};

}  // namespace

PreparedJob make_calibrate_job(const Work& work, const JobConfig&) {
  wire::CalibrateGoal goal;
  if (auto problem = wire::parse_calibrate_goal(work.request.motion_spec(), &goal)) return {nullptr, *problem};
  const RobotDescription& nominal = work.robots->find(work.request.robot())->description();
  Measurements data;
  try {
    data = parse_measurements(goal.measurements, goal.source, nominal.type);
  } catch (const MeasurementError& e) {  // "file:line:column: problem"
    return {nullptr, std::string("job_start (calibrate): ") + e.what()};
  } catch (const std::exception& e) {  // on the intake thread: whatever a peer's text provokes is a refusal
    return {nullptr, std::string("job_start (calibrate): the measurements cannot be read: ") + e.what()};
  }
  CalibrationOptions options;
  options.function = goal.function;
  options.orientation_weight = goal.orientation_weight;
  return {std::make_unique<CalibrateJob>(nominal, std::move(data), options), ""};
}

}  // namespace contimo::service
