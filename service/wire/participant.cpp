#include "contimo_wire/participant.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "contimoPubSubTypes.h"
#include "contimo_idl/type_objects.hpp"
#include "contimo_wire/profile.hpp"
#include "contimo_wire/qos.hpp"

namespace contimo::wire {

namespace fdds = eprosima::fastdds::dds;

ParticipantEntities create_participant(const ParticipantOptions& options) {
  // The profile first: the factory's default participant QoS read below comes from it.
  load_profile(options.profile);
  idl::register_type_objects();
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipantQos pqos = factory->get_default_participant_qos();
  pqos.name(options.name);
  ParticipantEntities e;
  e.participant = check_created(factory->create_participant(static_cast<fdds::DomainId_t>(options.domain), pqos,
                                                            options.listener, options.mask),
                                "participant");
  fdds::TypeSupport request_type(new contimo_msgs::RequestPubSubType());
  fdds::TypeSupport reply_type(new contimo_msgs::ReplyPubSubType());
  fdds::TypeSupport status_type(new contimo_msgs::ServiceStatusPubSubType());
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
