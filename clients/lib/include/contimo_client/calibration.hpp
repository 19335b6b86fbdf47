#pragma once
//! Calibration over contimod (client_calibration.cpp): the calibrate and backlash jobs, and the evaluate request.
//! Goals and inputs are the plain structs of contimo_wire/calibration_wire.hpp (they travel as JSON text); the
//! answers are JSON, with the keys `contimo calibrate/backlash/evaluate --json` print
//! (contimo/calibration_report.hpp, which reads a backlash map back).

#include <atomic>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "contimo_client/client.hpp"
#include "contimo_wire/calibration_wire.hpp"

namespace contimo::client {

//! job_start for a calibrate or backlash job; job_of(result) gives its id. Measurements travel inline: a goal
//! over 64 KiB is refused here, as the daemon would, without sending it.
Result job_start_calibrate(Client& client, const std::string& robot, const wire::CalibrateGoal& goal,
                           const CallOptions& o = {});
Result job_start_backlash(Client& client, const std::string& robot, const wire::BacklashGoal& goal,
                          const CallOptions& o = {});
//! evaluate (a request, answered when computed; give a timeout for the plan of path rows).
Result evaluate(Client& client, const std::string& robot, const wire::EvaluateInput& input, const CallOptions& o = {});

//! A completed calibrate job's result (job_result): {"report", "robot_file" (when the fit is ok),
//! "before_pairs", "after_pairs"}; nullopt when the reply has none (not completed, or malformed).
std::optional<nlohmann::json> calibration_of(const Result& r);
//! A completed backlash job's map (calibration_report.hpp's backlash_map_of reads it); nullopt when none.
std::optional<nlohmann::json> backlash_of(const Result& r);
//! An evaluate reply's {"report", "pairs"}; nullopt when not ok.
std::optional<nlohmann::json> evaluation_of(const Result& r);

//! A whole job as run_workspace_job drives one (progress from the feedback, cancel when `*cancel` becomes true,
//! a poll every 2 s), its result as JSON (`decode`: calibration_of or backlash_of).
struct JsonJobOutcome {
  Code code = Code::internal;  //!< of the last call (start, cancel or result)
  std::string message;
  uint64_t job_id = 0;
  std::optional<JobState> state;  //!< none when the job never started
  std::optional<nlohmann::json> result;  //!< when completed
};
JsonJobOutcome run_calibrate_job(Client& client, const std::string& robot, const wire::CalibrateGoal& goal,
                                 const std::function<void(double fraction, double elapsed_s)>& progress,
                                 const std::atomic<bool>* cancel, const CallOptions& o = {});
JsonJobOutcome run_backlash_job(Client& client, const std::string& robot, const wire::BacklashGoal& goal,
                                const std::function<void(double fraction, double elapsed_s)>& progress,
                                const std::atomic<bool>* cancel, const CallOptions& o = {});

}  // namespace contimo::client
