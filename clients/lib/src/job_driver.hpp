#pragma once
// Drives jobs whose results are JSON (calibrate, backlash, design) from start to result: progress from their
// feedback, cancel when asked, a poll every 2 s. Internal to the client library (client_calibration.cpp,
// client_design.cpp).

#include <atomic>
#include <functional>
#include <vector>

#include "contimo_client/calibration.hpp"

namespace contimo::client::detail {

//! A refusal made here, as the daemon would make it (invalid_request).
Result refused(std::string message);
//! The refusal of a goal or input over wire::max_goal_length, without a round trip; nullopt when it fits.
std::optional<Result> too_big(const std::string& text, const char* what);
//! job_start of a kind whose goal is JSON text in motion_spec (calibrate, backlash, design).
Result start_json_job(Client& client, const std::string& robot, int32_t kind, const std::string& goal,
                      const CallOptions& o);

struct DrivenJob {
  std::function<Result()> start;  //!< the job_start call
  double weight = 1.0;            //!< its share of the progress reported (e.g. its designs)
};

//! Starts the jobs in order and drives them to their ends together: `progress` gets the weighted mean of their
//! fractions and the longest elapsed time; when `*cancel` turns true each active job is cancelled once. If a
//! start, a cancel or a poll fails, every job still active is cancelled and the outcomes so far returned (the failed one with
//! its code; later ones never started). A completed job's result is `decode`d (with the job's position); a result it cannot decode makes
//! that outcome internal.
std::vector<JsonJobOutcome> drive_jobs(Client& client, const std::vector<DrivenJob>& jobs,
                                       const std::function<std::optional<nlohmann::json>(std::size_t job, const Result&)>& decode,
                                       const std::function<void(double, double)>& progress,
                                       const std::atomic<bool>* cancel, const CallOptions& o);

}  // namespace contimo::client::detail
