// The calibration commands' daemon side: jobs for calibrate and backlash (progress, cancel on SIGINT/SIGTERM/
// SIGHUP), a request for evaluate; refusals become the errors the local run would throw.
#include "calibration_dds.hpp"

#include <stdexcept>

#include "contimo_client/calibration.hpp"
#include "contimo_wire/job_wire.hpp"
#include "contimo_cli/dds_errors.hpp"

namespace contimo::cli {
namespace {

using client::Code;
using wire::JobState;

class DdsCalibration final : public CalibrationRemote {
 public:
  explicit DdsCalibration(const DdsOptions& o) : client_(client_options(o)) {
    call_.timeout = client::Millis(static_cast<int64_t>(o.timeout_s * 1000.0));
    if (!client_.wait_for_service(call_.timeout))
      throw std::runtime_error("contimod: no daemon answered within " + std::to_string(o.timeout_s) + " s (--local runs here)");
  }

  nlohmann::json calibrate(const std::string& robot, const std::string& csv, const std::string& source, int function,
                           double orientation_weight, const Progress& progress,
                           const std::atomic<bool>* cancel) override {
    wire::CalibrateGoal goal{csv, source, function, orientation_weight};
    return finish("job_start", client::run_calibrate_job(client_, robot, goal, progress, cancel, call_));
  }

  nlohmann::json backlash(const std::string& robot, const BacklashOptions& o, const Progress& progress,
                          const std::atomic<bool>* cancel) override {
    wire::BacklashGoal goal{o.phi, o.resolution, o.motor};
    return finish("job_start", client::run_backlash_job(client_, robot, goal, progress, cancel, call_));
  }

  nlohmann::json evaluate(const std::string& robot, const std::string& csv, const std::string& source,
                          const std::string& plan_spec) override {
    const client::Result r = client::evaluate(client_, robot, wire::EvaluateInput{csv, source, plan_spec}, call_);
    if (r.code == Code::invalid_request) throw std::runtime_error(strip_op(r.message, "evaluate"));
    if (!r.ok()) throw service_failure(r);
    auto j = client::evaluation_of(r);
    if (!j) throw std::runtime_error("contimod: a malformed evaluate reply");
    return std::move(*j);
  }

 private:
  static nlohmann::json finish(const char* op, client::JsonJobOutcome job) {
    if (job.code != Code::ok) {
      if (job.code == Code::invalid_request) throw std::runtime_error(strip_op(job.message, op));
      client::Result failed;
      failed.code = job.code;
      failed.message = job.message;
      throw service_failure(failed);
    }
    if (job.state == JobState::completed && job.result) return std::move(*job.result);
    if (job.state == JobState::cancelled) return nullptr;
    throw std::runtime_error(std::string("the daemon's job ") + (job.state ? wire::to_string(*job.state) : "never started") +
                             (job.message.empty() ? "" : ": " + job.message));
  }

  client::Client client_;
  client::CallOptions call_;
};

}  // namespace

std::unique_ptr<CalibrationRemote> make_dds_calibration(const DdsOptions& options) {
  return std::make_unique<DdsCalibration>(options);
}

}  // namespace contimo::cli
