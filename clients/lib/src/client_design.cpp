// The design job and a study spread over the serving instances (contimo_client/design.hpp).
#include "contimo_client/design.hpp"

#include "contimo_client/raw.hpp"
#include "job_driver.hpp"

namespace contimo::client {

Result job_start_design(Client& client, const std::string& robot, const wire::DesignGoal& goal, const CallOptions& o) {
  return detail::start_json_job(client, robot, contimo_msgs::JOB_DESIGN, wire::design_goal_json(goal), o);
}

std::optional<DesignStudyResult> design_of(const Result& r) {
  const contimo_msgs::Reply* reply = raw::reply_of(r);
  if (!r.ok() || !reply || reply->job().empty() || reply->job()[0].kind() != contimo_msgs::JOB_DESIGN ||
      reply->job()[0].state() != contimo_msgs::JOB_COMPLETED)
    return std::nullopt;
  std::string problem;
  return wire::design_result_of(r.description, problem);
}

DesignOutcome run_design_job(Client& client, const std::string& robot, wire::DesignGoal goal,
                             const std::function<void(double, double)>& progress, const std::atomic<bool>* cancel,
                             const CallOptions& o) {
  std::size_t total = 1;
  for (const DesignSweep& s : goal.study.sweeps) total *= s.values().size();
  DesignOutcome out;
  // One slice per serving instance, never more than there are designs; a client that names one instance (or
  // none) sees one in instances() and sends one job.
  // A call that names its instance (CallOptions::instance) keeps the whole study there.
  std::vector<std::string> where = o.instance.empty() ? client.instances() : std::vector<std::string>{o.instance};
  if (where.size() > total) where.resize(std::max<std::size_t>(total, 1));
  if (where.size() > wire::max_slices) where.resize(wire::max_slices);
  if (where.empty()) where.push_back("");
  const bool spread = where.size() > 1;
  std::vector<detail::DrivenJob> jobs;
  std::vector<CallOptions> calls(where.size(), o);
  for (std::size_t k = 0; k < where.size(); ++k) {
    wire::DesignGoal slice = goal;
    slice.study.slice_index = k;
    slice.study.slice_count = where.size();
    if (spread) calls[k].instance = where[k];
    const std::size_t n = total / where.size() + (k < total % where.size() ? 1 : 0);
    out.instances.push_back(where[k]);
    out.designs.push_back(n);
    jobs.push_back({[&client, &robot, slice, &call = calls[k]] { return job_start_design(client, robot, slice, call); },
                    static_cast<double>(n)});
  }
  // Each slice's JSON is decoded once, into the solver's type, as the driver collects it; the driver's own
  // result is then only a marker that it decoded.
  std::vector<DesignStudyResult> slices(where.size());
  const auto outcomes = detail::drive_jobs(
      client, jobs,
      [&slices](std::size_t k, const Result& r) -> std::optional<nlohmann::json> {
        auto s = design_of(r);
        if (!s) return std::nullopt;
        slices[k] = std::move(*s);
        return nlohmann::json::object();
      },
      progress, cancel, o);
  for (std::size_t k = 0; k < outcomes.size(); ++k) {
    const JsonJobOutcome& j = outcomes[k];
    if (!j.state || j.code != Code::ok) {  // a call failed (a refused start, a lost daemon)
      out.code = j.code;
      out.message = j.message + (spread ? " (instance " + where[k] + ")" : "");
      out.state = j.state;
      return out;
    }
  }
  // Every slice ended: the study failed if one failed, else was cancelled if one was, else completed.
  out.state = JobState::completed;
  for (JobState worst : {JobState::failed, JobState::cancelled})
    for (std::size_t k = 0; k < outcomes.size() && out.state == JobState::completed; ++k)
      if (outcomes[k].state == worst) {
        out.state = worst;
        out.message = outcomes[k].message + (spread ? " (instance " + where[k] + ")" : "");
      }
  out.code = Code::ok;
  if (out.state != JobState::completed) return out;
  DesignStudyResult merged = merge_design_slices(slices, total);
  if (merged.status != Status::ok) {
    out.code = Code::internal;
    out.message = "the slices do not make the study: " + merged.message;
    return out;
  }
  out.study = std::move(merged);
  return out;
}

}  // namespace contimo::client
