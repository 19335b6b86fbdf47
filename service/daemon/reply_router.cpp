#include "reply_router.hpp"

#include <algorithm>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <spdlog/spdlog.h>

#include "contimo_wire/qos.hpp"
#include "contimo_wire/wire.hpp"

namespace contimo::service {
namespace {

namespace fdds = eprosima::fastdds::dds;

std::string client_of(const std::string& topic) {
  const std::string prefix = wire::reply_topic_prefix;
  if (topic.compare(0, prefix.size(), prefix) != 0) return {};
  std::string id = topic.substr(prefix.size());
  return wire::valid_client_id(id) ? id : std::string();
}

}  // namespace

ReplyRouter::ReplyRouter(fdds::DomainParticipant& participant, fdds::Publisher& publisher, std::string reply_type_name,
                         std::size_t capacity)
    : participant_(participant), publisher_(publisher), type_name_(std::move(reply_type_name)), capacity_(capacity) {
  thread_ = std::thread([this] { loop(); });
}

ReplyRouter::~ReplyRouter() { stop(); }

void ReplyRouter::reader_discovered(const std::string& topic, const std::string& type_name,
                                    const eprosima::fastrtps::rtps::GUID_t& reader) {
  if (type_name != type_name_) return;
  std::string id = client_of(topic);
  if (!id.empty()) push({Command::add, std::move(id), reader});
}

void ReplyRouter::reader_removed(const eprosima::fastrtps::rtps::GUID_t& reader) {
  push({Command::remove_reader, {}, reader});
}

void ReplyRouter::on_publication_matched(fdds::DataWriter* writer, const fdds::PublicationMatchedStatus& s) {
  // A writer may not be deleted from its own callback: the router thread checks it again.
  if (s.current_count == 0 && s.current_count_change < 0)
    push({Command::check_unmatched, client_of(writer->get_topic()->get_name()), {}});
}

bool ReplyRouter::write(const std::string& client_id, contimo_msgs::Reply& reply,
                        eprosima::fastrtps::rtps::WriteParams& params) {
  std::shared_lock<std::shared_mutex> lock(routes_mutex_);
  const auto it = routes_.find(client_id);
  return it != routes_.end() && it->second.writer->write(&reply, params);
}

std::size_t ReplyRouter::clients() const {
  std::shared_lock<std::shared_mutex> lock(routes_mutex_);
  return routes_.size();
}

void ReplyRouter::push(Command c) {
  {
    std::lock_guard<std::mutex> lock(commands_mutex_);
    if (quit_) return;
    commands_.push_back(std::move(c));
  }
  commands_cv_.notify_one();
}

void ReplyRouter::loop() {
  std::unique_lock<std::mutex> lock(commands_mutex_);
  for (;;) {
    commands_cv_.wait(lock, [this] { return quit_ || !commands_.empty(); });
    if (quit_) return;
    Command c = std::move(commands_.front());
    commands_.pop_front();
    lock.unlock();
    apply(c);
    lock.lock();
  }
}

// Entities are created and deleted without routes_mutex_ held: a reply write (holding it shared) can run on
// a Fast DDS receive thread that holds locks create/delete_datawriter need (lock-order inversion, TSan).
void ReplyRouter::apply(const Command& c) {
  switch (c.kind) {
    case Command::add: {
      {
        std::unique_lock<std::shared_mutex> lock(routes_mutex_);
        auto it = routes_.find(c.client_id);
        if (it != routes_.end()) {  // a QoS change, or a second reader on the same client's topic
          auto& rs = it->second.readers;
          if (std::find(rs.begin(), rs.end(), c.reader) == rs.end()) rs.push_back(c.reader);
          return;
        }
        if (routes_.size() >= capacity_) {
          if (refused_.fetch_add(1, std::memory_order_relaxed) % 100 == 0)
            spdlog::warn("reply routes full ({} clients): client {} gets no replies (--max-clients)", capacity_,
                         c.client_id);
          return;
        }
      }
      // Only this thread adds routes, so the client is still absent when the writer exists.
      Route r;
      r.readers.push_back(c.reader);
      r.topic = participant_.create_topic(wire::reply_topic_for(c.client_id), type_name_, fdds::TOPIC_QOS_DEFAULT);
      if (r.topic)
        r.writer = publisher_.create_datawriter(r.topic, wire::reply_writer_qos(), this,
                                                fdds::StatusMask::publication_matched());
      if (!r.writer) {
        if (r.topic) participant_.delete_topic(r.topic);
        spdlog::error("cannot create the reply writer of client {}", c.client_id);
        return;
      }
      std::unique_lock<std::shared_mutex> lock(routes_mutex_);
      routes_.emplace(c.client_id, r);
      return;
    }
    case Command::remove_reader: {
      std::unique_lock<std::shared_mutex> lock(routes_mutex_);
      for (auto it = routes_.begin(); it != routes_.end(); ++it) {
        auto& rs = it->second.readers;
        const auto r = std::find(rs.begin(), rs.end(), c.reader);
        if (r == rs.end()) continue;
        rs.erase(r);
        if (rs.empty()) {
          const Route gone = it->second;
          routes_.erase(it);
          lock.unlock();  // no write uses it any more: the unique lock waited for every writer
          destroy(gone);
        }
        return;
      }
      return;
    }
    case Command::check_unmatched: {
      fdds::DataWriter* writer = nullptr;
      {
        std::shared_lock<std::shared_mutex> lock(routes_mutex_);
        auto it = routes_.find(c.client_id);
        if (it == routes_.end()) return;
        writer = it->second.writer;  // only this thread deletes writers: valid below
      }
      fdds::PublicationMatchedStatus s;
      if (writer->get_publication_matched_status(s) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK ||
          s.current_count != 0)
        return;
      std::unique_lock<std::shared_mutex> lock(routes_mutex_);
      auto it = routes_.find(c.client_id);
      const Route gone = it->second;
      routes_.erase(it);
      lock.unlock();
      destroy(gone);
      return;
    }
  }
}

void ReplyRouter::destroy(const Route& r) {
  r.writer->set_listener(nullptr);
  publisher_.delete_datawriter(r.writer);
  participant_.delete_topic(r.topic);
}

void ReplyRouter::stop() {
  {
    std::lock_guard<std::mutex> lock(commands_mutex_);
    quit_ = true;
    commands_.clear();
  }
  commands_cv_.notify_all();
  if (thread_.joinable()) thread_.join();
  std::unordered_map<std::string, Route> all;
  {
    std::unique_lock<std::shared_mutex> lock(routes_mutex_);
    all.swap(routes_);
  }
  for (auto& [id, r] : all) destroy(r);
}

}  // namespace contimo::service
