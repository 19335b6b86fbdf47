#include "contimo_wire/participant.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <mutex>
#include <set>

#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include "contimo_idl/guarded_types.hpp"
#include "contimo_wire/profile.hpp"
#include "contimo_wire/qos.hpp"

namespace contimo::wire {

namespace fdds = eprosima::fastdds::dds;

namespace {

//! Whether a UDP port can be bound on every interface (taken on any address: no).
bool udp_port_free(uint32_t port) {
  if (port == 0 || port > 65535) return false;
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) return false;
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_ANY);
  a.sin_port = htons(static_cast<uint16_t>(port));
  const bool free = bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  close(fd);
  return free;
}

//! The lowest participant id whose two unicast ports (discovery and user data) are free on this host, or -1.
//! Fast DDS 2.9.1 numbers participants per process (every process's first is 0) and, when that id's port is
//! taken, moves to the next free one but still announces the taken port too (service/FAST-DDS-NOTES.md,
//! "Participant ids"); a Cyclone DDS peer that sends to that stale locator reaches whoever owns the port now.
//! Choosing the id up front makes Fast DDS bind what it announces.
//! Ids this process has handed out are never chosen again: Fast DDS refuses an id that a participant of this
//! process holds, and a participant it numbered itself (a fallback below) binds other ports than its id's, so free
//! ports do not mean a free id. Refused creations took Fast DDS 2.9.1 down a path that crashed contimo-load at exit
//! (139) beside short-lived clients (Churn.ShortLivedClientsBesideALoadedDaemonKeepBeingAccepted, 1 run in 3).
std::mutex ids_mutex;
std::set<int> ids_handed_out;  // under ids_mutex

int first_free_participant_id(const eprosima::fastrtps::rtps::PortParameters& p, uint32_t domain) {
  constexpr int max_id = 120;  // Fast DDS's own limit of participants per domain and host
  const uint32_t base = p.portBase + p.domainIDGain * domain;
  std::lock_guard<std::mutex> lock(ids_mutex);
  for (int id = 0; id < max_id; ++id) {
    if (ids_handed_out.count(id)) continue;
    const uint32_t step = p.participantIDGain * static_cast<uint32_t>(id);
    if (udp_port_free(base + p.offsetd1 + step) && udp_port_free(base + p.offsetd3 + step)) {
      ids_handed_out.insert(id);
      return id;
    }
  }
  return -1;  // Fast DDS numbers it
}

}  // namespace

ParticipantEntities create_participant(const ParticipantOptions& options) {
  AppliedProfile profile = load_profile(options.profile);
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipantQos pqos = profile.qos;
  pqos.name(options.name);
  if (pqos.wire_protocol().participant_id < 0)  // a profile's explicit id stands
    pqos.wire_protocol().participant_id =
        first_free_participant_id(pqos.wire_protocol().port, static_cast<uint32_t>(options.domain));
  ParticipantEntities e;
  e.participant = factory->create_participant(static_cast<fdds::DomainId_t>(options.domain), pqos, options.listener,
                                              options.mask);
  if (!e.participant && pqos.wire_protocol().participant_id >= 0 && profile.qos.wire_protocol().participant_id < 0) {
    // The id is reserved by another participant of this process made without this function (free ports, but
    // Fast DDS keeps ids per process): let Fast DDS choose, as before.
    pqos.wire_protocol().participant_id = -1;
    e.participant = factory->create_participant(static_cast<fdds::DomainId_t>(options.domain), pqos,
                                                options.listener, options.mask);
  }
  check_created(e.participant, "participant");
  e.profile = profile.describe();
  e.secure = profile.secure;
  if (profile.secure || options.require_security) {
    try {
      require_security(e.participant->get_qos(), "profile " + profile.describe());
    } catch (...) {
      factory->delete_participant(e.participant);
      throw;
    }
  }
  fdds::TypeSupport request_type = idl::request_type();
  fdds::TypeSupport reply_type = idl::reply_type();
  fdds::TypeSupport status_type = idl::status_type();
  request_type.register_type(e.participant);
  reply_type.register_type(e.participant);
  status_type.register_type(e.participant);
  e.reply_type = reply_type.get_type_name();
  e.request_topic = check_created(e.participant->create_topic(request_topic, request_type.get_type_name(),
                                                              fdds::TOPIC_QOS_DEFAULT),
                                  "request topic");
  e.status_topic = check_created(e.participant->create_topic(status_topic, status_type.get_type_name(),
                                                             fdds::TOPIC_QOS_DEFAULT),
                                 "status topic");
  e.publisher = check_created(e.participant->create_publisher(fdds::PUBLISHER_QOS_DEFAULT), "publisher");
  e.subscriber = check_created(e.participant->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT), "subscriber");
  return e;
}

}  // namespace contimo::wire
