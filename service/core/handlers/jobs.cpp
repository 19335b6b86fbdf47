// job_start, job_result, job_cancel: answered at once on the intake thread by the JobManager (jobs.cpp); a
// started job computes on a thread of its own and sends its progress as job feedback.
#include "handlers.hpp"

namespace contimo::service {
namespace {

class JobsHandler final : public Handler {
 public:
  explicit JobsHandler(HandlerContext c) : c_(c) {}
  Where where() const override { return Where::intake; }
  std::optional<Refusal> validate(const Work& work) const override {
    if (work.request.op() != contimo_msgs::OP_JOB_START) return std::nullopt;  // result/cancel name a job id
    return unknown_robot(work);
  }
  void handle(std::size_t, const Work& work, contimo_msgs::Reply& reply) override { c_.jobs.submit(work, reply); }

 private:
  HandlerContext c_;
};

}  // namespace

std::unique_ptr<Handler> make_jobs_handler(HandlerContext c) { return std::make_unique<JobsHandler>(c); }

}  // namespace contimo::service
