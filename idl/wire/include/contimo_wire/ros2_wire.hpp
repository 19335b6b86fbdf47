#pragma once
//! contimod's ROS 2 naming mode (contimod --ros2; idl/ros2/README.md): the DDS names a ROS 2 program uses for
//! the topic /contimo/status and the service /contimo/ik, and the mapping between the ROS 2 types
//! (idl/ros2/contimo_ros2.idl) and the service's own. The mapping is IDL to IDL only: an Ik_Request_ becomes a
//! contimo_msgs::Request and goes through the same validation and solver calls as every other request (wire.hpp
//! stays the one seam to the solver types).

#include <cstdint>
#include <string>

#include "contimo.h"
#include "contimo_ros2.h"

namespace contimo::wire::ros2 {

//! ROS 2 prefixes a topic's DDS name with "rt", a service's request topic with "rq" and its reply topic with "rr",
//! and appends "Request" / "Reply" to a service's name.
inline constexpr const char* status_topic = "rt/contimo/status";
inline constexpr const char* ik_request_topic = "rq/contimo/ikRequest";
inline constexpr const char* ik_reply_topic = "rr/contimo/ikReply";

//! The client id the daemon gives a ROS 2 caller: its warm start is keyed by its participant and this id
//! (service/core caller.hpp), as for any client; it names no reply topic (ROS 2 has one for every caller).
inline constexpr const char* client_id = "ros2";

//! An Ik_Request_ as the service's own ik request: the constant-curvature model, Newton, target as input,
//! `request_id` (the request's sequence number: a ROS 2 request carries no id of its own).
contimo_msgs::Request to_request(const contimo::srv::dds_::Ik_Request_& in, std::uint64_t request_id);
//! The ik fields of a reply (status, message, solution), for the ROS 2 caller.
contimo::srv::dds_::Ik_Response_ to_response(const contimo_msgs::Reply& in);
//! The status sample without the fields a ROS 2 message does not carry (ServiceStatus.msg).
contimo::msg::dds_::ServiceStatus_ to_status(const contimo_msgs::ServiceStatus& in);

}  // namespace contimo::wire::ros2
