#pragma once
//! One kind of job (workspace, calibrate, backlash, design): its goal checked and prepared at job_start, its work on the
//! job's thread with progress and cancel, its result for job_result. The JobManager (jobs.hpp) keeps what every
//! kind shares: ids, the owner-only cancel, orphan cancel, TTL, feedback, the running limit, the time limit.
//! Adding a kind: a JOB_* constant in the IDL, its goal's check in idl/wire, one file in service/core/jobs/, one
//! line in make_job().

#include <atomic>
#include <functional>
#include <memory>
#include <string>

#include "contimo/types.hpp"
#include "contimo_service/jobs.hpp"
#include "contimo_service/work.hpp"

namespace contimo::service {

class JobKind {
 public:
  virtual ~JobKind() = default;
  virtual int32_t kind() const = 0;  //!< JOB_*
  //! On the job's own thread. `progress(fraction in [0, 1])` returns false once the job is cancelled (by its
  //! owner, its owner's leaving, the time limit or shutdown); call it at least every 100 ms. Returns ok,
  //! cancelled, or a failure with its message. Must not throw.
  virtual Status run(const std::function<bool(double)>& progress, const std::atomic<bool>& cancel,
                     std::string& message) = 0;
  //! A completed job's result, into job_result's reply (its job section and/or Reply.description).
  virtual void fill_result(contimo_msgs::JobReply& job, contimo_msgs::Reply& reply) const = 0;
};

//! A started job's work, or why the daemon refuses the goal (invalid_request; the message says why).
struct PreparedJob {
  std::unique_ptr<JobKind> job;
  std::string refusal;
};

//! The kind named by the start request's goal (wire::validate has checked it; the robot is served).
PreparedJob make_job(const Work& work, const JobConfig& config);

// The kinds, one file each in service/core/jobs/.
PreparedJob make_workspace_job(const Work& work, const JobConfig& config);
PreparedJob make_calibrate_job(const Work& work, const JobConfig& config);
PreparedJob make_backlash_job(const Work& work, const JobConfig& config);
PreparedJob make_design_job(const Work& work, const JobConfig& config);

}  // namespace contimo::service
