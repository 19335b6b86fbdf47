#pragma once
//! The environment every contimo program reads itself (flags win over it):
//!   CONTIMO_DOMAIN, else ROS_DOMAIN_ID (as ROS 2 tools name it): the DDS domain (domain_variable(), given to
//!     CLI11's envname, which reads it only when --domain is absent and checks it as it checks the flag);
//!   CONTIMO_PROFILE: the Fast DDS profile (read by the wire library's load_profile);
//!   CONTIMO_ROBOT_DIR: the robot directory (read by default_robot_dir()).
//! Header only, used by the programs, not by the solver.

#include <cstdlib>

namespace contimo::environment {

//! The variable that names the domain: CONTIMO_DOMAIN when set (or when neither is), else ROS_DOMAIN_ID.
inline const char* domain_variable() {
  return std::getenv("CONTIMO_DOMAIN") || !std::getenv("ROS_DOMAIN_ID") ? "CONTIMO_DOMAIN" : "ROS_DOMAIN_ID";
}

}  // namespace contimo::environment
