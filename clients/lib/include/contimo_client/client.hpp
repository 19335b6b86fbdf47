#pragma once
//! The C++ client of contimod: typed synchronous and asynchronous (future) calls with timeouts.
//! A Client owns one DDS participant; it is thread-safe (many threads may call one Client).
//! Only contimo types here: the generated IDL types (contimo_msgs) are in raw.hpp, for tests and tools.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "contimo/constrained_ik.hpp"
#include "contimo/robot_description.hpp"
#include "contimo/trajectory.hpp"
#include "contimo/workspace.hpp"
#include "contimo/types.hpp"
#include "contimo_client/service_status.hpp"
#include "contimo_wire/code.hpp"
#include "contimo_wire/job_state.hpp"

namespace contimo {
struct KinetostaticIkRequest;  // contimo/kinetostatic.hpp
struct KinetostaticFkRequest;
struct KinetostaticResult;
}  // namespace contimo

namespace contimo::client {

using wire::Code;
using wire::JobState;
using Millis = std::chrono::milliseconds;

//! Which daemon instance takes a call when several serve one domain (README.md, "Several daemons").
enum class Spread {
  affinity,      //!< one instance per client (rendezvous hash of client and instance ids) while it serves:
                 //!< the daemon's warm-start cache stays warm; another only when it goes or drains
  round_robin,   //!< the serving instances in turn
  least_queued,  //!< the fewest of this client's calls outstanding, then the shortest queue on the status topic
  unaddressed,   //!< name no instance (the default DDS partition), as clients did before addressing: one daemon
                 //!< started with `--unaddressed yes` answers
};

struct ClientOptions {
  ClientOptions() = default;
  ClientOptions(int domain_, std::string profile_ = {}, std::string client_id_ = {})
      : domain(domain_), profile(std::move(profile_)), client_id(std::move(client_id_)) {}
  int domain = 0;
  std::string profile;    //!< XML profile; empty: the loopback profile; "none": Fast DDS defaults
  std::string client_id;  //!< empty: host-pid-counter-random (unique per Client); else [A-Za-z0-9._-]{1,128}
  Spread spread = Spread::affinity;
  std::string instance;   //!< non-empty: every call goes to this instance id only (`spread` is ignored)
};

//! "affinity", "round-robin", "least-queued", "unaddressed"; parse_spread throws std::invalid_argument.
const char* to_string(Spread s);
Spread parse_spread(const std::string& name);

struct CallOptions {
  Millis timeout{2000};                  //!< no reply by then: Code::timeout (counted as lost)
  bool warm_start = true;                //!< let the daemon seed from this client's last solution
  std::chrono::microseconds deadline{0};  //!< daemon-side budget; 0: the daemon's default
  MotionModel model = MotionModel::constant_curvature;  //!< the solver model (kinetostatic_* calls set their own)
  //! Non-empty, on a spreading client: this call goes to that instance (one of instances()) and no other, not
  //! even on failover; it waits for it to serve until the timeout. A study's slices go one to each daemon so.
  std::string instance;
};

//! The whole reply of a call, opaque here: the decoders below read it (raw.hpp defines it, for tests and tools).
struct RawReply;

//! A job's id and where it stands, from a job reply or a feedback reply.
struct JobInfo {
  uint64_t job_id = 0;
  JobState state = JobState::queued;
  double progress = 0.0;   //!< fraction done, 0..1
  double elapsed_s = 0.0;  //!< since the job started running
};

//! The outcome of one call. `solution` is filled for ik/fk replies (status ok or a solver status).
struct Result {
  Code code = Code::internal;
  std::string message;
  Solution solution;
  double solve_time_us = 0.0;  //!< measured in the daemon
  std::string description;     //!< describe: describe_json text (or a JSON array of robot names)
  double round_trip_us = 0.0;  //!< measured here, send to reply
  uint64_t request_id = 0;
  std::string instance;        //!< the instance id that answered ("" unaddressed, or no answer)
  int resent = 0;              //!< times this call was re-sent to another instance (failover)
  //! The whole reply when it carries a feature section (kinetostatic, constrained, plan, job); else null.
  //! Decode it with the *_of functions below.
  std::shared_ptr<const RawReply> reply;
  bool ok() const { return code == Code::ok; }
};

struct Counters {
  uint64_t received = 0;   //!< reply samples this client's reader took (its own, handshakes included)
  uint64_t sent = 0;
  uint64_t probes = 0;     //!< handshake pings sent (not in sent/replies/lost/late)
  uint64_t replies = 0;    //!< matched to a pending call
  uint64_t lost = 0;       //!< calls that timed out
  uint64_t late = 0;       //!< replies that arrived after their call timed out
  uint64_t misrouted = 0;  //!< replies it never asked for: another client's, injected, or a foreign sample identity
  uint64_t resent = 0;     //!< calls re-sent to another instance after theirs went or drained (failover)
};

class Client {
 public:
  //! Creates the participant and endpoints (does not wait). Throws std::runtime_error.
  explicit Client(ClientOptions options = {});
  ~Client();
  Client(const Client&) = delete;
  Client& operator=(const Client&) = delete;

  //! Waits until a daemon is matched and has answered a ping. False on timeout.
  bool wait_for_service(Millis timeout);
  //! Waits until `count` instances serve (matched, a ping answered, not draining). False on timeout.
  bool wait_for_instances(std::size_t count, Millis timeout);
  //! The ids of the instances serving now, sorted ("" for the unaddressed service).
  std::vector<std::string> instances() const;

  std::future<Result> ik_async(const std::string& robot, const IkRequest& request, const CallOptions& o = {});
  std::future<Result> fk_async(const std::string& robot, const FkRequest& request, const CallOptions& o = {});
  std::future<Result> ping_async(const CallOptions& o = {});
  //! Empty robot: the description field holds a JSON array of the robots served.
  std::future<Result> describe_async(const std::string& robot, const CallOptions& o = {});

  //! The kinetostatic model (client_kinetostatic.cpp): CallOptions::model is overridden; `request.warm_start` does
  //! not travel (with CallOptions::warm_start the daemon seeds from this client's last kinetostatic solution).
  //! Decode the answer with kinetostatic_of().
  std::future<Result> kinetostatic_ik_async(const std::string& robot, const KinetostaticIkRequest& request,
                                            const CallOptions& o = {});
  std::future<Result> kinetostatic_fk_async(const std::string& robot, const KinetostaticFkRequest& request,
                                            const CallOptions& o = {});
  Result kinetostatic_ik(const std::string& robot, const KinetostaticIkRequest& request, const CallOptions& o = {});
  Result kinetostatic_fk(const std::string& robot, const KinetostaticFkRequest& request, const CallOptions& o = {});

  Result ik(const std::string& robot, const IkRequest& request, const CallOptions& o = {});
  Result fk(const std::string& robot, const FkRequest& request, const CallOptions& o = {});
  Result ping(const CallOptions& o = {});
  Result describe(const std::string& robot, const CallOptions& o = {});
  //! plan: a checked trajectory for the motion spec (JSON text, README "Trajectories"); decode with
  //! trajectory_of(). client_plan.cpp.
  std::future<Result> plan_async(const std::string& robot, const std::string& motion_spec_json, const CallOptions& o = {});
  Result plan(const std::string& robot, const std::string& motion_spec_json, const CallOptions& o = {});

  //! Constrained IK (client_constrained.cpp): the daemon's Ipopt worker pool. Result.solution as for ik;
  //! constrained_of(result) gives distance, active constraints, ... With CallOptions::warm_start the daemon
  //! warm-starts Ipopt from this client's previous constrained answer for the robot.
  std::future<Result> constrained_ik_async(const std::string& robot, const ConstrainedIkRequest& request,
                                           const CallOptions& o = {});
  Result constrained_ik(const std::string& robot, const ConstrainedIkRequest& request, const CallOptions& o = {});

  //! Jobs (client_jobs.cpp). job_of(result) gives the id and state; job_result's carries the workspace
  //! (workspace_of) once completed. Progress arrives through on_feedback.
  Result job_start_workspace(const std::string& robot, const WorkspaceRequest& request, const CallOptions& o = {});
  Result job_result(uint64_t job_id, const CallOptions& o = {});
  Result job_cancel(uint64_t job_id, const CallOptions& o = {});

  //! Called (on the DDS reader thread, keep it short) for every job feedback reply (op OP_JOB_FEEDBACK) of
  //! this client that carries a job section; replaces the previous handler; an empty function removes it. The
  //! handler must not call this Client (it runs under the client's lock).
  void on_feedback(std::function<void(const JobInfo&)> handler);

  //! The latest status sample of every daemon instance seen within `timeout` (waits for the first one).
  std::vector<ServiceStatus> status(Millis timeout);

  const std::string& client_id() const;
  Counters counters() const;

 private:
  friend struct RawAccess;  // raw::send_async (raw.hpp), defined in client.cpp
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// --- Decoders: what a call's Result carries, as the feature's own type; one per feature, named <what>_of. ---

//! The kinetostatic answer of a kinetostatic_ik/fk call (status, common fields and the kinetostatic section;
//! the shooting state is not on the wire). A call answered without a section (rejected, timed out) gives its
//! code's message with invalid_request, or the solver status when the reply carried one.
KinetostaticResult kinetostatic_of(const Result& r);
//! The constrained section of a constrained_ik result (only the solution when the reply has none).
ConstrainedIkResult constrained_of(const Result& r);
//! The job section of a job reply, if any.
std::optional<JobInfo> job_of(const Result& r);
//! The workspace a completed job's result carries, if any.
std::optional<WorkspaceResult> workspace_of(const Result& r);
//! The description a describe reply carries, as the solver's type. Throws std::runtime_error if not ok.
RobotDescription description_of(const Result& r);
//! The trajectory a plan reply carries (status, message, failure, samples). A call that got no plan section
//! (a service status such as timeout, or a request refused before planning) gives an empty trajectory with
//! the message; its status is the call's code when that is a solver status, else invalid_request.
Trajectory trajectory_of(const Result& r);

//! A whole workspace job: start, progress (fraction, elapsed s) from the feedback, cancel when `*cancel`
//! becomes true, then the result. Installs its own on_feedback handler for the call (and removes it).
struct JobOutcome {
  Code code = Code::internal;          //!< of the last call (start, cancel or result)
  std::string message;
  uint64_t job_id = 0;
  std::optional<JobState> state;       //!< none when the job never started
  std::optional<WorkspaceResult> workspace;  //!< when completed
};
JobOutcome run_workspace_job(Client& client, const std::string& robot, const WorkspaceRequest& request,
                             const std::function<void(double fraction, double elapsed_s)>& progress,
                             const std::atomic<bool>* cancel, const CallOptions& o = {});

}  // namespace contimo::client
