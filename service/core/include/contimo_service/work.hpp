#pragma once
//! A request the engine admitted, with what every lane and handler needs to serve it.

#include <chrono>
#include <cstddef>
#include <memory>
#include <string>

#include <fastdds/rtps/common/SampleIdentity.h>

#include "contimo.h"

namespace contimo::service {

class RobotSet;  // robot_set.hpp

using Clock = std::chrono::steady_clock;
//! Where a reply goes: the request's sample identity (the reply's related_sample_identity).
using Route = eprosima::fastrtps::rtps::SampleIdentity;

//! Every handler, by what it serves. The index of the engine's handler table.
enum class HandlerId : std::size_t {
  ping,
  describe,
  kinematics,    //!< ik/fk, constant curvature
  kinetostatic,  //!< ik/fk, the CDR's Cosserat-rod model under a load
  constrained,   //!< ik with a constrained section (Ipopt worker processes)
  plan,
  jobs,          //!< job_start, job_result, job_cancel
  evaluate,      //!< accuracy from measurements (ISO 9283, path)
  count
};
inline constexpr std::size_t handler_count = static_cast<std::size_t>(HandlerId::count);

struct Work {
  contimo_msgs::Request request;
  Route route;
  Clock::time_point received;
  Clock::time_point deadline;
  std::string caller;  //!< caller_key(route, client id): whose warm start, whose queue share
  HandlerId handler = HandlerId::ping;
  std::shared_ptr<const RobotSet> robots;  //!< the set it was admitted under (a reload does not change it)
};

}  // namespace contimo::service
