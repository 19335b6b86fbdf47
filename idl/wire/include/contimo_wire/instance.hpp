#pragma once
//! Addressing one daemon among several on a domain (service/README.md, "Several daemons as one service").
//! Each contimod reads requests in its own DDS partition, "contimo.instance.<instance id>"; a client writes a
//! request through a publisher in the partition of the instance it chose, so exactly one daemon's reader
//! matches it. A daemon started with `--unaddressed yes` (the default) also reads the default partition, where a
//! client that names no instance (every client before addressing existed) writes.

#include <string>

namespace contimo::wire {

inline constexpr const char* instance_partition_prefix = "contimo.instance.";

//! The request partition of one instance. An instance id uses the characters of a client id
//! (wire::valid_client_id), so no partition name is a Fast DDS match pattern ('*', '?', '[').
inline std::string instance_partition(const std::string& instance_id) {
  return instance_partition_prefix + instance_id;
}

}  // namespace contimo::wire
