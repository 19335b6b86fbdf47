#pragma once
//! The representative messages whose CDR bytes tests/wire/golden/ holds: one request of every operation a client
//! sends, the replies a daemon sends, and a status sample. Every field is set directly on the IDL type (never
//! through the wire conversions, which may change without changing the format), to values that are valid for the
//! shipped robots, so test_wire_compat can send the requests to a real daemon.

#include <string>
#include <vector>

#include "contimo.h"

namespace contimo::golden {

//! The client id of every golden request (the daemon answers on contimo_reply/<this>).
inline constexpr const char* client_id = "golden-client";

template <class T>
struct Named {
  std::string name;  //!< the golden file's name without .hex
  T msg;
};

std::vector<Named<contimo_msgs::Request>> requests();
std::vector<Named<contimo_msgs::Reply>> replies();
std::vector<Named<contimo_msgs::ServiceStatus>> statuses();

}  // namespace contimo::golden
