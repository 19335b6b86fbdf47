#include "ros2_bridge.hpp"

#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/rtps/common/WriteParams.h>
#include <spdlog/spdlog.h>

#include "contimo_idl/guarded_types.hpp"
#include "contimo_ros2PubSubTypes.h"
#include "contimo_wire/participant.hpp"
#include "contimo_wire/qos.hpp"
#include "contimo_wire/ros2_wire.hpp"

namespace contimo::service {
namespace {

namespace fdds = eprosima::fastdds::dds;
namespace ros2 = wire::ros2;
using wire::check_created;

fdds::Topic* make_topic(fdds::DomainParticipant& p, const char* name, fdds::TypeSupport type) {
  if (type.register_type(&p) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
    throw std::runtime_error(std::string("cannot register the DDS type ") + type.get_type_name());
  return check_created(p.create_topic(name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT), name);
}

}  // namespace

Ros2Bridge::Ros2Bridge(fdds::DomainParticipant& participant, fdds::Publisher& publisher, fdds::Subscriber& subscriber,
                       Engine& engine)
    : participant_(participant), publisher_(publisher), subscriber_(subscriber), engine_(engine) {
  // The daemon writes the response and status types and never reads them, so the generated type supports serve
  // (no peer's bytes are decoded with them); the request type, which it reads, is guarded as every other.
  request_topic_ = make_topic(participant_, ros2::ik_request_topic, idl::ros2_ik_request_type());
  reply_topic_ = make_topic(participant_, ros2::ik_reply_topic,
                            fdds::TypeSupport(new contimo::srv::dds_::Ik_Response_PubSubType()));
  status_topic_ = make_topic(participant_, ros2::status_topic,
                             fdds::TypeSupport(new contimo::msg::dds_::ServiceStatus_PubSubType()));
  // One reply writer for every ROS 2 caller: the deep history of a request writer (wire/qos.cpp), not the
  // 64 replies of one client's own writer.
  // Under DDS Security these fail unless the daemon's permissions grant the ROS 2 topics (idl/ros2/README.md).
  reply_writer_ = check_created(publisher_.create_datawriter(reply_topic_, wire::request_writer_qos()),
                                "writer on rr/contimo/ikReply (--ros2; under DDS Security the permissions must grant it)");
  status_writer_ = check_created(publisher_.create_datawriter(status_topic_, wire::status_writer_qos()),
                                 "writer on rt/contimo/status (--ros2; under DDS Security the permissions must grant it)");
}

Ros2Bridge::~Ros2Bridge() { stop(std::chrono::milliseconds(0)); }

void Ros2Bridge::start() {
  request_reader_ = check_created(subscriber_.create_datareader(request_topic_, wire::request_reader_qos(), this),
                                  "reader on rq/contimo/ikRequest (--ros2; under DDS Security the permissions must grant it)");
}

void Ros2Bridge::on_data_available(fdds::DataReader* reader) {
  contimo::srv::dds_::Ik_Request_ in;
  fdds::SampleInfo info;
  while (reader->take_next_sample(&in, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;
    const Route route = info.sample_identity;
    contimo_msgs::Request request = ros2::to_request(in, route.sequence_number().to64long());
    bool full = false, fresh = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      full = pending_.size() >= max_pending;
      if (!full) fresh = pending_.insert(route).second;
    }
    if (full) {
      contimo_msgs::Reply refusal;
      refusal.status(static_cast<int32_t>(wire::Code::overloaded));
      refusal.message("too many ROS 2 requests in flight");
      write(route, refusal);
    } else if (fresh) {  // a sample identity seen twice is one request (only a forged one repeats)
      engine_.submit(std::move(request), route);  // may answer at once, on this thread, through answer()
    }
    in = contimo::srv::dds_::Ik_Request_();
  }
}

bool Ros2Bridge::answer(const Route& route, const contimo_msgs::Reply& reply) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (pending_.erase(route) == 0) return false;
  }
  write(route, reply);
  return true;
}

void Ros2Bridge::write(const Route& route, const contimo_msgs::Reply& reply) {
  contimo::srv::dds_::Ik_Response_ out = ros2::to_response(reply);
  eprosima::fastrtps::rtps::WriteParams params;
  params.related_sample_identity(route);  // how rmw_fastrtps pairs a response with its request
  if (!reply_writer_->write(&out, params)) spdlog::warn("cannot write a ROS 2 ik reply");
}

void Ros2Bridge::publish_status(const contimo_msgs::ServiceStatus& status) {
  contimo::msg::dds_::ServiceStatus_ out = ros2::to_status(status);
  if (!status_writer_->write(&out)) spdlog::error("cannot publish the ROS 2 status sample");
}

void Ros2Bridge::stop(std::chrono::milliseconds timeout) {
  if (stopped_) return;
  stopped_ = true;
  if (request_reader_) {
    request_reader_->set_listener(nullptr);
    subscriber_.delete_datareader(request_reader_);
  }
  const auto ms = static_cast<int32_t>(timeout.count());
  if (ms > 0) reply_writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(ms / 1000, (ms % 1000) * 1000000u));
  publisher_.delete_datawriter(reply_writer_);
  publisher_.delete_datawriter(status_writer_);
  participant_.delete_topic(request_topic_);
  participant_.delete_topic(reply_topic_);
  participant_.delete_topic(status_topic_);
}

}  // namespace contimo::service
