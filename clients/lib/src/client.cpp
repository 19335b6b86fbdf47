#include "contimo_client/client.hpp"
#include "contimo_client/raw.hpp"

#include <atomic>
#include <condition_variable>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <deque>
#include <map>
#include <mutex>
#include <random>
#include <stdexcept>
#include <thread>
#include <unistd.h>
#include <unordered_set>

#include "contimoPubSubTypes.h"
#include "contimo_wire/participant.hpp"
#include "contimo_wire/profile.hpp"
#include "contimo_wire/qos.hpp"
#include "contimo_wire/wire.hpp"

namespace contimo::client {
namespace {

namespace fdds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;
using eprosima::fastrtps::types::ReturnCode_t;

using wire::check_created;

uint64_t now_ns() {
  return static_cast<uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch()).count());
}

//! [prefix-]host-pid-counter-random, restricted to the characters a topic name takes (wire::valid_client_id).
std::string make_client_id(const std::string& prefix) {
  char host[64] = {};
  gethostname(host, sizeof host - 1);
  std::string h;
  for (const char* p = host; *p; ++p)
    if (std::isalnum(static_cast<unsigned char>(*p)) || *p == '-') h += *p;
  std::random_device rd;
  std::mt19937_64 rng((uint64_t{rd()} << 32) ^ rd() ^ now_ns());
  static std::atomic<unsigned> counter{0};
  char tail[32];
  std::snprintf(tail, sizeof tail, "%08llx", static_cast<unsigned long long>(rng() & 0xffffffffu));
  std::string id = (h.empty() ? "host" : h) + "-" + std::to_string(getpid()) + "-" + std::to_string(counter++) + "-" + tail;
  return prefix.empty() ? id : (prefix + "-" + id).substr(0, wire::max_id_length);
}

//! Under DDS Security a client may read only the reply topics its permissions name ("contimo_reply/<CN>-*"):
//! the profile says which prefix with the property contimo.client_id_prefix (make-test-pki.sh writes it).
std::string client_id_prefix(const std::string& profile) {
  const wire::AppliedProfile applied = wire::load_profile(profile);  // named: the loop reads into it
  for (const auto& p : applied.qos.properties().properties())
    if (p.name() == "contimo.client_id_prefix") return p.value();
  return {};
}

//! Marks handshake pings' request ids.
constexpr uint64_t probe_bit = uint64_t{1} << 63;

Result immediate(Code code, std::string message) {
  Result r;
  r.code = code;
  r.message = std::move(message);
  return r;
}

std::future<Result> ready(Result r) {
  std::promise<Result> p;
  p.set_value(std::move(r));
  return p.get_future();
}

}  // namespace

struct Client::Impl final : fdds::DataReaderListener, fdds::DataWriterListener {
  struct Pending {
    std::promise<Result> promise;
    Clock::time_point sent;
    Clock::time_point deadline;
    eprosima::fastrtps::rtps::SampleIdentity identity;
    bool probe = false;  // a handshake ping: not counted as sent, lost or late
  };

  ClientOptions options;
  fdds::DomainParticipant* participant = nullptr;
  fdds::Publisher* publisher = nullptr;
  fdds::Subscriber* subscriber = nullptr;
  fdds::Topic* request_topic = nullptr;
  fdds::Topic* reply_topic = nullptr;
  fdds::Topic* status_topic = nullptr;
  fdds::DataWriter* writer = nullptr;
  fdds::DataReader* reader = nullptr;
  fdds::DataReader* status_reader = nullptr;
  std::mutex status_mutex;

  std::mutex mutex;  // pending, next_id, the write itself (so a reply never precedes its entry), feedback
  std::function<void(const JobInfo&)> feedback;  // job progress (called under `mutex`)
  std::map<uint64_t, Pending> pending;
  std::unordered_set<uint64_t> expired;  // remember_expired()
  std::deque<uint64_t> expired_order;
  uint64_t next_id = 0;
  Counters counters;

  std::mutex match_mutex;
  std::condition_variable match_cv;
  int writer_matched = 0, reader_matched = 0;
  bool is_ready = false;  // matched and a ping answered since the last (re)match
  std::mutex handshake_mutex;

  std::thread reaper;
  std::mutex reaper_mutex;
  std::condition_variable reaper_cv;
  bool quit = false;

  explicit Impl(ClientOptions o) : options(std::move(o)) {
    if (options.client_id.empty()) options.client_id = make_client_id(client_id_prefix(options.profile));
    if (!wire::valid_client_id(options.client_id))
      throw std::runtime_error("client_id must be 1.." + std::to_string(wire::max_id_length) +
                               " letters, digits, '.', '_' or '-'");
    const wire::ParticipantEntities dds = wire::create_participant(
        {options.profile, options.domain, "contimo client " + options.client_id});
    participant = dds.participant;
    publisher = dds.publisher;
    subscriber = dds.subscriber;
    request_topic = dds.request_topic;
    status_topic = dds.status_topic;
    // This client's own reply topic: the daemon creates a writer on it when it discovers this reader.
    reply_topic = check_created(participant->create_topic(wire::reply_topic_for(options.client_id), dds.reply_type,
                                                          fdds::TOPIC_QOS_DEFAULT),
                                "reply topic");
    reader = check_created(subscriber->create_datareader(reply_topic, wire::reply_reader_qos(), this),
                           "reply reader");
    writer = check_created(publisher->create_datawriter(request_topic, wire::request_writer_qos(), this),
                           "request writer");
    reaper = std::thread([this] { reap_loop(); });
  }

  ~Impl() {
    {
      std::lock_guard<std::mutex> lock(reaper_mutex);
      quit = true;
    }
    reaper_cv.notify_all();
    if (reaper.joinable()) reaper.join();
    if (reader) reader->set_listener(nullptr);
    if (writer) writer->set_listener(nullptr);
    {
      std::lock_guard<std::mutex> lock(mutex);
      for (auto& [id, p] : pending) p.promise.set_value(immediate(Code::timeout, "the client was closed"));
      pending.clear();
    }
    if (status_reader) subscriber->delete_datareader(status_reader);
    subscriber->delete_datareader(reader);
    publisher->delete_datawriter(writer);
    participant->delete_subscriber(subscriber);
    participant->delete_publisher(publisher);
    participant->delete_topic(status_topic);
    participant->delete_topic(reply_topic);
    participant->delete_topic(request_topic);
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant);
  }

  void on_publication_matched(fdds::DataWriter*, const fdds::PublicationMatchedStatus& s) override {
    {
      std::lock_guard<std::mutex> lock(match_mutex);
      writer_matched = s.current_count;
      if (s.current_count_change != 0) is_ready = false;  // a daemon came or went: handshake again
      match_cv.notify_all();
    }
    // The daemon's request reader went (it stopped, or its lease expired): nothing sent is answered any more.
    // Fail those calls now rather than at their timeouts.
    if (s.current_count == 0 && s.current_count_change < 0) fail_pending(Code::shutting_down,
        "the contimod service went away before answering (its request reader unmatched)");
  }

  void fail_pending(Code code, const std::string& message) {
    std::lock_guard<std::mutex> lock(mutex);
    for (auto& [id, p] : pending) {
      p.promise.set_value(immediate(code, message));
      if (!p.probe) ++counters.lost;
      remember_expired(id);
    }
    pending.clear();
  }

  //! Ids of calls that ended without a reply (bounded): a reply for one of them is late, any other unknown id
  //! is one this client never asked for (misrouted, or injected by another participant).
  void remember_expired(uint64_t id) {
    if (expired.insert(id).second) expired_order.push_back(id);
    while (expired_order.size() > 4096) {
      expired.erase(expired_order.front());
      expired_order.pop_front();
    }
  }
  void on_subscription_matched(fdds::DataReader*, const fdds::SubscriptionMatchedStatus& s) override {
    std::lock_guard<std::mutex> lock(match_mutex);
    reader_matched = s.current_count;
    if (s.current_count_change != 0) is_ready = false;
    match_cv.notify_all();
  }

  void on_data_available(fdds::DataReader* r) override {
    contimo_msgs::Reply reply;
    fdds::SampleInfo info;
    while (r->take_next_sample(&reply, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      const auto now = Clock::now();
      std::lock_guard<std::mutex> lock(mutex);
      ++counters.received;
      if (reply.client_id() != options.client_id) {
        ++counters.misrouted;
        continue;
      }
      if (reply.op() == contimo_msgs::OP_JOB_FEEDBACK) {
        if (feedback && !reply.job().empty()) feedback(raw::to_job_info(reply.job()[0]));
        continue;
      }
      auto it = pending.find(reply.request_id());
      if (it == pending.end()) {
        if (expired.count(reply.request_id())) {
          if (!(reply.request_id() & probe_bit)) ++counters.late;  // a retried handshake's answer is not late
        } else {
          ++counters.misrouted;  // never asked for (or forgotten long ago)
        }
        continue;
      }
      if (!(info.related_sample_identity == it->second.identity)) {
        ++counters.misrouted;
        continue;
      }
      Result res;
      res.code = static_cast<Code>(reply.status());
      res.message = reply.message();
      res.request_id = reply.request_id();
      res.round_trip_us = std::chrono::duration<double, std::micro>(now - it->second.sent).count();
      if (reply.op() == contimo_msgs::OP_IK || reply.op() == contimo_msgs::OP_FK) {
        res.solution = wire::to_solution(reply);
        res.solve_time_us = reply.solve_time_us();
      }
      res.description = std::move(reply.description());
      if (!reply.kinetostatic().empty() || !reply.constrained().empty() || !reply.plan().empty() ||
          !reply.job().empty())
        res.reply = std::make_shared<const RawReply>(RawReply{std::move(reply)});
      if (!it->second.probe) ++counters.replies;
      it->second.promise.set_value(std::move(res));
      pending.erase(it);
    }
  }

  void reap_loop() {
    std::unique_lock<std::mutex> lock(reaper_mutex);
    while (!reaper_cv.wait_for(lock, std::chrono::milliseconds(5), [this] { return quit; })) {
      const auto now = Clock::now();
      std::lock_guard<std::mutex> plock(mutex);
      for (auto it = pending.begin(); it != pending.end();) {
        if (now >= it->second.deadline) {
          it->second.promise.set_value(immediate(Code::timeout, "no reply within the timeout"));
          if (!it->second.probe) ++counters.lost;
          remember_expired(it->first);
          it = pending.erase(it);
        } else {
          ++it;
        }
      }
    }
  }

  bool wait_matched(Clock::time_point deadline) {
    std::unique_lock<std::mutex> lock(match_mutex);
    return match_cv.wait_until(lock, deadline, [this] { return writer_matched > 0 && reader_matched > 0; });
  }

  //! Matched both ways and one ping answered: until then the daemon's writer may not know our reader.
  bool ensure_ready(Clock::time_point deadline) {
    {
      std::lock_guard<std::mutex> lock(match_mutex);
      if (is_ready) return true;
    }
    std::lock_guard<std::mutex> hs(handshake_mutex);
    Millis probe_wait(50);
    for (;;) {
      {
        std::lock_guard<std::mutex> lock(match_mutex);
        if (is_ready) return true;
      }
      if (!wait_matched(deadline)) return false;
      const auto now = Clock::now();
      if (now >= deadline) return false;
      // Short first tries: a probe lost in discovery is retried soon, within a 1 s health check.
      CallOptions o;
      o.timeout = std::min(probe_wait, std::chrono::duration_cast<Millis>(deadline - now) + Millis(1));
      probe_wait = std::min(probe_wait * 2, Millis(400));
      contimo_msgs::Request ping;
      ping.op(contimo_msgs::OP_PING);
      Result r = send(std::move(ping), o, true).get();
      if (r.code != Code::timeout) {
        std::lock_guard<std::mutex> lock(match_mutex);
        is_ready = true;
        return true;
      }
    }
  }

  std::future<Result> send(contimo_msgs::Request request, const CallOptions& o, bool probe = false) {
    request.client_id(options.client_id);
    request.warm_start(o.warm_start);
    request.model(static_cast<contimo_msgs::Model>(o.model));  // the same numbers (enum_mirrors.cpp)
    request.deadline_ns(static_cast<uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(o.deadline).count()));
    std::lock_guard<std::mutex> lock(mutex);
    const uint64_t id = ++next_id | (probe ? probe_bit : 0);
    request.request_id(id);
    const auto sent = Clock::now();
    request.sent_ns(now_ns());
    Pending& p = pending[id];
    p.sent = sent;
    p.deadline = sent + o.timeout;
    p.probe = probe;
    std::future<Result> f = p.promise.get_future();
    eprosima::fastrtps::rtps::WriteParams params;
    bool written = false;
    try {
      written = writer->write(&request, params);
    } catch (const std::exception&) {  // e.g. a sequence over its IDL bound
      written = false;
    }
    if (!written) {
      p.promise.set_value(immediate(Code::invalid_request, "the request could not be serialised or written"));
      pending.erase(id);
      return f;
    }
    p.identity = params.sample_identity();
    ++(probe ? counters.probes : counters.sent);
    return f;
  }

  std::future<Result> call(contimo_msgs::Request request, const CallOptions& o) {
    if (!ensure_ready(Clock::now() + o.timeout)) {
      std::lock_guard<std::mutex> lock(mutex);
      ++counters.lost;
      return client::ready(immediate(Code::timeout, "the contimod service was not found within the timeout"));
    }
    return send(std::move(request), o);
  }
};

Client::Client(ClientOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {}
Client::~Client() = default;

bool Client::wait_for_service(Millis timeout) { return impl_->ensure_ready(Clock::now() + timeout); }

std::future<Result> Client::ik_async(const std::string& robot, const IkRequest& request, const CallOptions& o) {
  contimo_msgs::Request r;
  r.robot(robot);
  wire::fill_ik(request, r);
  return impl_->call(std::move(r), o);
}
std::future<Result> Client::fk_async(const std::string& robot, const FkRequest& request, const CallOptions& o) {
  contimo_msgs::Request r;
  r.robot(robot);
  wire::fill_fk(request, r);
  return impl_->call(std::move(r), o);
}
std::future<Result> Client::ping_async(const CallOptions& o) {
  contimo_msgs::Request r;
  r.op(contimo_msgs::OP_PING);
  return impl_->call(std::move(r), o);
}
std::future<Result> Client::describe_async(const std::string& robot, const CallOptions& o) {
  contimo_msgs::Request r;
  r.op(contimo_msgs::OP_DESCRIBE);
  r.robot(robot);
  return impl_->call(std::move(r), o);
}
//! raw::send_async's way in: Client befriends it, so that client.hpp names no IDL type.
struct RawAccess {
  static std::future<Result> call(Client& c, contimo_msgs::Request request, const CallOptions& o) {
    return c.impl_->call(std::move(request), o);
  }
};

std::future<Result> raw::send_async(Client& client, contimo_msgs::Request request, const CallOptions& o) {
  return RawAccess::call(client, std::move(request), o);
}

Result Client::ik(const std::string& robot, const IkRequest& request, const CallOptions& o) {
  return ik_async(robot, request, o).get();
}
Result Client::fk(const std::string& robot, const FkRequest& request, const CallOptions& o) {
  return fk_async(robot, request, o).get();
}
Result Client::ping(const CallOptions& o) { return ping_async(o).get(); }
Result Client::describe(const std::string& robot, const CallOptions& o) { return describe_async(robot, o).get(); }

std::vector<ServiceStatus> Client::status(Millis timeout) {
  Impl& m = *impl_;
  std::lock_guard<std::mutex> lock(m.status_mutex);
  if (!m.status_reader)
    m.status_reader = check_created(m.subscriber->create_datareader(m.status_topic, wire::status_reader_qos()),
                                    "status reader");
  std::map<std::string, contimo_msgs::ServiceStatus> latest;
  const auto deadline = Clock::now() + timeout;
  while (latest.empty()) {
    const auto left = deadline - Clock::now();
    if (left <= Clock::duration::zero()) break;
    eprosima::fastrtps::Duration_t wait(std::chrono::duration<double>(left).count());
    if (!m.status_reader->wait_for_unread_message(wait)) break;
    contimo_msgs::ServiceStatus st;
    fdds::SampleInfo info;
    while (m.status_reader->take_next_sample(&st, &info) == ReturnCode_t::RETCODE_OK)
      if (info.valid_data) latest[st.instance_id()] = st;
  }
  std::vector<ServiceStatus> out;
  for (const auto& [id, st] : latest) out.push_back(raw::to_service_status(st));
  return out;
}

const std::string& Client::client_id() const { return impl_->options.client_id; }

Counters Client::counters() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->counters;
}

void Client::on_feedback(std::function<void(const JobInfo&)> handler) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->feedback = std::move(handler);
}

RobotDescription description_of(const Result& r) {
  if (!r.ok()) throw std::runtime_error(r.message.empty() ? std::string("describe failed: ") + to_string(r.code)
                                                          : r.message);
  return parse_robot_description(r.description, r.message.empty() ? "contimod" : r.message);
}

}  // namespace contimo::client
