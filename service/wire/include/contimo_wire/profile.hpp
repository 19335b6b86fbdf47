#pragma once
//! Finding and loading the Fast DDS XML profile every contimo process uses by default.

#include <string>

namespace contimo::wire {

//! The loopback profile: $CONTIMO_PROFILE if set, else share/contimo/profiles/loopback.xml beside the
//! executable's prefix, else the source tree's deploy/profiles/loopback.xml.
std::string default_profile_path();

//! Loads `path` (or the default when empty) into the DomainParticipantFactory, so its default
//! participant profile applies to every participant created afterwards. Throws std::runtime_error.
//! "none" loads nothing (Fast DDS defaults; not loopback-only).
void load_profile(const std::string& path);

}  // namespace contimo::wire
