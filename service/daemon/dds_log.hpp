#pragma once
// Fast DDS's own log messages (XML parser, transports, discovery) through spdlog: by default Fast DDS prints them
// itself, coloured, on stdout, which broke `--log-format json` (one JSON object a line) and mixed them with the
// "contimod ready" line on stdout. Installed, they become records of the daemon's logger, with its format and
// level, category in front ("fastdds XMLPARSER: ...").

namespace contimo::service {

// Replaces Fast DDS's log consumers by one forwarding to spdlog's default logger. Call after setting that logger
// up and before the first DDS call (profile loading logs too).
void route_fastdds_log_to_spdlog();

// Before exit: waits until what Fast DDS logged so far (from a thread of its own) reached spdlog, then stops
// forwarding, so that nothing reaches spdlog while static destructors run.
void finish_fastdds_log();

}  // namespace contimo::service
