// The one place a job_start's goal picks its kind.
#include "contimo_service/job_kind.hpp"

namespace contimo::service {

PreparedJob make_job(const Work& work, const JobConfig& config) {
  switch (work.request.job()[0].kind()) {
    case contimo_msgs::JOB_WORKSPACE: return make_workspace_job(work, config);
    case contimo_msgs::JOB_CALIBRATE: return make_calibrate_job(work, config);
    case contimo_msgs::JOB_BACKLASH: return make_backlash_job(work, config);
    case contimo_msgs::JOB_DESIGN: return make_design_job(work, config);
  }
  return {nullptr, "job_start: unknown job kind"};  // wire::validate refuses it first
}

}  // namespace contimo::service
