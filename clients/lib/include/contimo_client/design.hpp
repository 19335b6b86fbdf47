#pragma once
//! Design studies over contimod (client_design.cpp): the design job (JOB_DESIGN), and a whole study spread over
//! every daemon instance serving: one slice of the designs per instance, run at once, merged here. The goal is
//! contimo_wire/design_wire.hpp's; the answer the solver's DesignStudyResult, as run_design_study gives it
//! in-process (the same designs, measures and optimum).

#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "contimo/design_study.hpp"
#include "contimo_client/client.hpp"
#include "contimo_wire/design_wire.hpp"

namespace contimo::client {

//! job_start of one design job (the goal's slice as given); job_of(result) gives its id.
Result job_start_design(Client& client, const std::string& robot, const wire::DesignGoal& goal,
                        const CallOptions& o = {});
//! A completed design job's slice (job_result); nullopt when the reply has none or a malformed one.
std::optional<DesignStudyResult> design_of(const Result& r);

struct DesignOutcome {
  Code code = Code::internal;       //!< ok when every slice completed (or the study was cancelled on request)
  std::string message;
  std::optional<JobState> state;    //!< completed, cancelled or failed (any slice's); none when nothing started
  std::vector<std::string> instances;  //!< the instance of each slice ("" for the unaddressed service)
  std::vector<std::size_t> designs;    //!< each slice's design count
  std::optional<DesignStudyResult> study;  //!< when completed: the whole study, merged
};

//! The whole study: on a client spreading over several serving instances, one slice per instance (designs
//! i % n == k to the k-th, sorted by id), else one job (also when `o.instance` names one: it takes the study). Progress is the designs' mean fraction, cancel reaches
//! every slice; a slice that fails fails the study. `goal.study.slice_*` are set here.
DesignOutcome run_design_job(Client& client, const std::string& robot, wire::DesignGoal goal,
                             const std::function<void(double fraction, double elapsed_s)>& progress,
                             const std::atomic<bool>* cancel, const CallOptions& o = {});

}  // namespace contimo::client
