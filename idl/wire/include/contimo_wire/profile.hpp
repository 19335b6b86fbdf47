#pragma once
//! Finding and loading the Fast DDS XML profile every contimo process uses by default.

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <string>

namespace contimo::wire {

//! The loopback profile: $CONTIMO_PROFILE if set, else share/contimo/profiles/loopback.xml beside the
//! executable's prefix, else the source tree's deploy/profiles/loopback.xml, else the one of the install prefix
//! or of the Debian package (/usr): where a program built on the installed SDK finds it.
std::string default_profile_path();

//! What load_profile applied.
struct AppliedProfile {
  std::string file;                 //!< empty for "none"
  std::string participant_profile;  //!< the participant profile taken from the file (empty for "none")
  bool secure = false;              //!< the profile gives the DDS Security plugins (dds.sec.auth.plugin)
  eprosima::fastdds::dds::DomainParticipantQos qos;  //!< the participant QoS to create with
  std::string describe() const;     //!< "FILE (participant profile NAME, DDS Security on|off)" for logs
};

//! Loads `path` (or the default when empty) into the DomainParticipantFactory and returns the QoS of the file's
//! own participant profile (the one marked is_default_profile, else the first), not the factory's default:
//! a FASTRTPS_DEFAULT_PROFILES_FILE in the environment cannot replace the profile a program was given (it could
//! turn DDS Security off behind a secure profile's name). "none" loads nothing and returns the factory's default
//! QoS (Fast DDS defaults or that environment file; not loopback-only). Throws std::runtime_error.
AppliedProfile load_profile(const std::string& path);

//! Throws std::runtime_error unless `qos` carries the DDS Security authentication, access control and
//! cryptography plugins. Called on the QoS of a created participant whose profile asked for security.
void require_security(const eprosima::fastdds::dds::DomainParticipantQos& qos, const std::string& what);

}  // namespace contimo::wire
