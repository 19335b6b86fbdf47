// The IDL's integer constants and enums mirror contimo enums number for number: both sides convert by a cast, so
// a renumbering on either side would silently change the meaning of every reply. Checked here, at compile time.
#include "contimo.h"
#include "contimo/constrained_ik.hpp"
#include "contimo/trajectory.hpp"
#include "contimo/types.hpp"
#include "contimo_wire/code.hpp"
#include "contimo_wire/job_state.hpp"

namespace contimo::wire {
namespace {

constexpr bool same(int32_t idl, Code c) { return idl == static_cast<int32_t>(c); }
constexpr bool same(int32_t idl, SeedSource s) { return idl == static_cast<int32_t>(s); }
constexpr bool same(int32_t idl, JobState s) { return idl == static_cast<int32_t>(s); }
constexpr bool same(contimo_msgs::Model idl, MotionModel m) {
  return static_cast<int32_t>(idl) == static_cast<int32_t>(m);
}

static_assert(same(contimo_msgs::STATUS_OK, Code::ok));
static_assert(same(contimo_msgs::STATUS_UNREACHABLE, Code::unreachable));
static_assert(same(contimo_msgs::STATUS_LIMIT_VIOLATION, Code::limit_violation));
static_assert(same(contimo_msgs::STATUS_NOT_CONVERGED, Code::not_converged));
static_assert(same(contimo_msgs::STATUS_INVALID_REQUEST, Code::invalid_request));
static_assert(same(contimo_msgs::STATUS_NEAREST_FEASIBLE, Code::nearest_feasible));
static_assert(same(contimo_msgs::STATUS_SINGULAR, Code::singular));
static_assert(same(contimo_msgs::STATUS_CANCELLED, Code::cancelled));
static_assert(same(contimo_msgs::STATUS_OVERLOADED, Code::overloaded));
static_assert(same(contimo_msgs::STATUS_DEADLINE_EXCEEDED, Code::deadline_exceeded));
static_assert(same(contimo_msgs::STATUS_SHUTTING_DOWN, Code::shutting_down));
static_assert(same(contimo_msgs::STATUS_INTERNAL, Code::internal));

static_assert(same(contimo_msgs::SEED_DEFAULT, SeedSource::default_seed));
static_assert(same(contimo_msgs::SEED_REQUEST, SeedSource::request));
static_assert(same(contimo_msgs::SEED_CLIENT_CACHE, SeedSource::client_cache));

static_assert(same(contimo_msgs::MODEL_CONSTANT_CURVATURE, MotionModel::constant_curvature));
static_assert(same(contimo_msgs::MODEL_KINETOSTATIC, MotionModel::kinetostatic));

static_assert(same(contimo_msgs::JOB_QUEUED, JobState::queued));
static_assert(same(contimo_msgs::JOB_RUNNING, JobState::running));
static_assert(same(contimo_msgs::JOB_COMPLETED, JobState::completed));
static_assert(same(contimo_msgs::JOB_CANCELLED, JobState::cancelled));
static_assert(same(contimo_msgs::JOB_FAILED, JobState::failed));

// IK_* is not a cast of ConstrainedPolicy: the wire has one more policy, IK_NEWTON (0, no constrained solve),
// ahead of the two the constrained solver knows. constrained_wire.cpp maps them by name; this pins the offset.
constexpr bool same(int32_t idl, ConstrainedPolicy p) { return idl == static_cast<int32_t>(p) + 1; }
static_assert(contimo_msgs::IK_NEWTON == 0);
static_assert(same(contimo_msgs::IK_CONSTRAINED_FALLBACK, ConstrainedPolicy::fallback));
static_assert(same(contimo_msgs::IK_CONSTRAINED_ALWAYS, ConstrainedPolicy::always));

}  // namespace
}  // namespace contimo::wire
