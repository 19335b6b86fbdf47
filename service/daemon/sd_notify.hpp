#pragma once
// systemd's readiness protocol without libsystemd: under Type=notify, systemd passes a Unix datagram socket in
// NOTIFY_SOCKET and waits for "READY=1" on it before it counts the service as started (so units ordered after
// contimod.service start once it serves). Outside systemd NOTIFY_SOCKET is unset and this does nothing.
#include <string>

namespace contimo::service {

// Sends STATE (e.g. "READY=1", "STOPPING=1") to $NOTIFY_SOCKET; false when unset, malformed or not delivered.
bool notify_service_manager(const std::string& state);

}  // namespace contimo::service
