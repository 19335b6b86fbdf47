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
#include <optional>
#include <mutex>
#include <random>
#include <stdexcept>
#include <thread>
#include <unistd.h>
#include <unordered_set>

#include "contimoPubSubTypes.h"
#include "contimo_wire/instance.hpp"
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

//! Operations that may be solved twice without harm: re-sent to another instance when theirs goes (failover).
bool resendable(contimo_msgs::Operation op) {
  switch (op) {
    case contimo_msgs::OP_PING:
    case contimo_msgs::OP_IK:
    case contimo_msgs::OP_FK:
    case contimo_msgs::OP_DESCRIBE:
    case contimo_msgs::OP_PLAN:
    case contimo_msgs::OP_EVALUATE:
      return true;
    default:  // a job start is not repeated (it would start a second job); result and cancel belong to its owner
      return false;
  }
}

//! A status sample older than this says its instance is gone (it publishes every second) before the DDS lease
//! (5 s in the loopback profile) does: no new call is sent to it.
constexpr auto status_stale = std::chrono::milliseconds(2500);

}  // namespace

struct Client::Impl final : fdds::DataReaderListener {
  //! One daemon instance and this client's request writer in its partition ("" is the default partition).
  struct Instance final : fdds::DataWriterListener {
    Impl* impl = nullptr;
    std::string id;
    fdds::Publisher* publisher = nullptr;
    fdds::DataWriter* writer = nullptr;
    // Written by Fast DDS's discovery thread without `mutex` (it may hold the writer's locks there).
    std::atomic<int> matched{0};
    std::atomic<uint64_t> match_epoch{0};
    std::atomic<bool> lost{false};  // its reader unmatched: the reaper re-sends or fails its calls
    // Under Impl::mutex.
    uint64_t ready_epoch = ~uint64_t{0};  // the match epochs a ping was answered in
    uint64_t ready_reader_epoch = ~uint64_t{0};
    uint64_t draining_epoch = ~uint64_t{0};  // the match epoch it answered shutting_down in (a restart clears it)
    bool probing = false;
    uint64_t probe_epoch = ~uint64_t{0};
    Millis probe_wait{50};
    Clock::time_point next_probe{};
    int outstanding = 0;  // this client's calls waiting for it

    void on_publication_matched(fdds::DataWriter*, const fdds::PublicationMatchedStatus& s) override {
      matched.store(s.current_count);
      if (s.current_count_change != 0) match_epoch.fetch_add(1);  // a daemon came or went: handshake again
      // Its request reader went (it stopped, or its lease expired): nothing sent to it is answered any more.
      if (s.current_count == 0 && s.current_count_change < 0) lost.store(true);
      impl->wake();
    }
  };

  struct Pending {
    std::promise<Result> promise;
    Clock::time_point sent;
    Clock::time_point deadline;
    eprosima::fastrtps::rtps::SampleIdentity identity;
    eprosima::fastrtps::rtps::SampleIdentity previous;  // before a re-send: its late answer is not misrouted
    bool probe = false;  // a handshake ping: not counted as sent, lost or late
    Instance* instance = nullptr;
    std::optional<contimo_msgs::Request> request;  // kept for a re-send (resendable operations)
    std::optional<Result> held;  // a shutting_down answer, given to the caller if no other instance can take it
    bool resend = false;
    int resent = 0;
    uint64_t probe_epoch_seen = 0, reader_epoch_seen = 0;  // a probe: the match epochs it was sent in
  };

  ClientOptions options;
  fdds::DomainParticipant* participant = nullptr;
  fdds::Publisher* publisher = nullptr;
  fdds::Subscriber* subscriber = nullptr;
  fdds::Topic* request_topic = nullptr;
  fdds::Topic* reply_topic = nullptr;
  fdds::Topic* status_topic = nullptr;
  fdds::DataReader* reader = nullptr;
  fdds::DataReader* status_reader = nullptr;

  struct StatusListener final : fdds::DataReaderListener {
    Impl* impl = nullptr;
    void on_data_available(fdds::DataReader* r) override { impl->take_status(r); }
  } status_listener;
  mutable std::mutex status_mutex;  // statuses (taken after `mutex` when both are held)
  std::condition_variable status_cv;
  struct Seen {
    contimo_msgs::ServiceStatus status;
    Clock::time_point at;
  };
  std::map<std::string, Seen> statuses;

  mutable std::mutex mutex;  // pending, instances, next_id, the write itself (a reply never precedes its entry)
  std::condition_variable serving_cv;
  std::function<void(const JobInfo&)> feedback;  // job progress (called under `mutex`)
  std::map<std::string, std::unique_ptr<Instance>> instances;
  std::map<uint64_t, Instance*> job_owner;  // jobs this client started, and where (bounded by job_order)
  std::deque<uint64_t> job_order;
  std::map<uint64_t, Pending> pending;
  std::unordered_set<uint64_t> expired;  // remember_expired()
  std::deque<uint64_t> expired_order;
  uint64_t next_id = 0;
  uint64_t round_robin = 0;
  Counters counters;
  std::atomic<uint64_t> reader_epoch{0};  // our reply reader's match count changed
  std::atomic<int> reader_matched{0};

  std::thread reaper;
  std::mutex reaper_mutex;
  std::condition_variable reaper_cv;
  bool quit = false;

  bool spreading() const { return options.instance.empty() && options.spread != Spread::unaddressed; }

  explicit Impl(ClientOptions o) : options(std::move(o)) {
    if (options.client_id.empty()) options.client_id = make_client_id(client_id_prefix(options.profile));
    if (!wire::valid_client_id(options.client_id))
      throw std::runtime_error("client_id must be 1.." + std::to_string(wire::max_id_length) +
                               " letters, digits, '.', '_' or '-'");
    if (!options.instance.empty() && !wire::valid_client_id(options.instance))
      throw std::runtime_error("an instance id is 1.." + std::to_string(wire::max_id_length) +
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
    status_listener.impl = this;
    status_reader = check_created(
        subscriber->create_datareader(status_topic, wire::status_reader_qos(), &status_listener), "status reader");
    if (!spreading()) add_instance(options.instance);  // named, or "" (the default partition)
    reaper = std::thread([this] { reap_loop(); });
  }

  ~Impl() {
    {
      std::lock_guard<std::mutex> lock(reaper_mutex);
      quit = true;
    }
    reaper_cv.notify_all();
    if (reaper.joinable()) reaper.join();
    reader->set_listener(nullptr);
    status_reader->set_listener(nullptr);
    {
      std::lock_guard<std::mutex> lock(mutex);
      for (auto& [id, p] : pending) p.promise.set_value(immediate(Code::timeout, "the client was closed"));
      pending.clear();
    }
    subscriber->delete_datareader(status_reader);
    subscriber->delete_datareader(reader);
    for (auto& [id, inst] : instances) {
      inst->writer->set_listener(nullptr);
      inst->publisher->delete_datawriter(inst->writer);
      if (inst->publisher != publisher) participant->delete_publisher(inst->publisher);
    }
    participant->delete_subscriber(subscriber);
    participant->delete_publisher(publisher);
    participant->delete_topic(status_topic);
    participant->delete_topic(reply_topic);
    participant->delete_topic(request_topic);
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant);
  }

  void wake() { serving_cv.notify_all(); }

  //! A request writer for one instance: in its partition, or the shared publisher (default partition) for "".
  //! Called without `mutex`: entity creation takes Fast DDS locks its callbacks hold while they wait for ours.
  void add_instance(const std::string& id) {
    auto inst = std::make_unique<Instance>();
    inst->impl = this;
    inst->id = id;
    inst->publisher = publisher;
    if (!id.empty()) {
      fdds::PublisherQos pq = fdds::PUBLISHER_QOS_DEFAULT;
      pq.partition().push_back(wire::instance_partition(id).c_str());
      inst->publisher = check_created(participant->create_publisher(pq), "instance publisher");
    }
    inst->writer = check_created(
        inst->publisher->create_datawriter(request_topic, wire::request_writer_qos(), inst.get()), "request writer");
    std::lock_guard<std::mutex> lock(mutex);
    instances.emplace(id, std::move(inst));
  }

  //! Fast DDS calls this holding the reader's own lock, and take_next_sample takes it again: the samples are
  //! taken before `status_mutex` is locked, so that lock is never held while the reader's is taken (TSan).
  void take_status(fdds::DataReader* r) {
    std::vector<contimo_msgs::ServiceStatus> taken;
    contimo_msgs::ServiceStatus st;
    fdds::SampleInfo info;
    while (r->take_next_sample(&st, &info) == ReturnCode_t::RETCODE_OK)
      if (info.valid_data) taken.push_back(st);
    if (taken.empty()) return;
    const Clock::time_point now = Clock::now();
    std::lock_guard<std::mutex> lock(status_mutex);
    for (auto& s : taken) {
      std::string id = s.instance_id();  // before the move below (an assignment's right side goes first)
      statuses[std::move(id)] = Seen{std::move(s), now};
    }
    status_cv.notify_all();
  }

  //! A ping answered since its request writer last (re)matched. Unaddressed, also since our reply reader last
  //! (re)matched: any daemon may be the one answering. An instance's own writer re-matches when it restarts;
  //! another daemon's reply writer coming or going says nothing about it (a killed one must not hold up the rest).
  bool handshaken(const Instance& inst) const {
    return inst.ready_epoch == inst.match_epoch.load() &&
           (!inst.id.empty() || inst.ready_reader_epoch == reader_epoch.load());
  }

  //! Serving: matched and handshaken; when spreading, also not draining and its status fresh.
  bool serving(const Instance& inst, Clock::time_point now) const {
    if (inst.matched.load() == 0 || !handshaken(inst)) return false;
    if (!spreading()) return true;  // one instance to ask: it answers for itself, shutting_down included
    if (inst.draining_epoch == inst.match_epoch.load()) return false;
    std::lock_guard<std::mutex> lock(status_mutex);
    auto it = statuses.find(inst.id);
    return it == statuses.end() || (!it->second.status.shutting_down() && now - it->second.at < status_stale);
  }

  int32_t queued(const Instance& inst) const {
    std::lock_guard<std::mutex> lock(status_mutex);
    auto it = statuses.find(inst.id);
    return it == statuses.end() ? 0 : it->second.status.queue_depth() + it->second.status.in_flight();
  }

  //! The instance the policy picks among the serving ones (under `mutex`), or null.
  Instance* choose(Clock::time_point now, const Instance* avoid = nullptr) {
    std::vector<Instance*> up;
    for (auto& [id, inst] : instances)
      if (inst.get() != avoid && serving(*inst, now)) up.push_back(inst.get());
    if (up.empty()) return nullptr;
    if (up.size() == 1 || !spreading()) return up.front();
    switch (options.spread) {
      case Spread::round_robin:
        return up[round_robin++ % up.size()];
      case Spread::least_queued: {
        Instance* best = nullptr;
        std::pair<int, int32_t> best_load{};
        for (Instance* i : up) {
          const std::pair<int, int32_t> load{i->outstanding, queued(*i)};
          if (!best || load < best_load) best = i, best_load = load;
        }
        return best;
      }
      default: {  // affinity: the same instance for this client while it serves (rendezvous hashing)
        Instance* best = nullptr;
        std::size_t best_hash = 0;
        for (Instance* i : up) {
          const std::size_t h = std::hash<std::string>{}(options.client_id + "/" + i->id);
          if (!best || h > best_hash) best = i, best_hash = h;
        }
        return best;
      }
    }
  }

  //! Ends a call without (or, `answered`, with a held) reply from its instance.
  void fail(uint64_t id, Pending& p, Result r, bool answered = false) {
    if (p.instance) --p.instance->outstanding;
    r.instance = p.instance ? p.instance->id : std::string();
    r.resent = p.resent;
    p.promise.set_value(std::move(r));
    if (!p.probe) ++(answered ? counters.replies : counters.lost);
    if (p.probe && p.instance) p.instance->probing = false;
    remember_expired(id);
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
    reader_matched.store(s.current_count);
    if (s.current_count_change != 0) reader_epoch.fetch_add(1);
    wake();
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
      Pending& p = it->second;
      if (!(info.related_sample_identity == p.identity)) {
        if (p.resent > 0 && info.related_sample_identity == p.previous) ++counters.late;  // the instance it left
        else ++counters.misrouted;
        continue;
      }
      Result res;
      res.code = static_cast<Code>(reply.status());
      res.message = reply.message();
      res.request_id = reply.request_id();
      res.round_trip_us = std::chrono::duration<double, std::micro>(now - p.sent).count();
      if (reply.op() == contimo_msgs::OP_IK || reply.op() == contimo_msgs::OP_FK) {
        res.solution = wire::to_solution(reply);
        res.solve_time_us = reply.solve_time_us();
      }
      res.description = std::move(reply.description());
      if (p.instance && res.code == Code::shutting_down) p.instance->draining_epoch = p.instance->match_epoch.load();
      if (p.probe && p.instance) {
        p.instance->probing = false;
        if (res.code != Code::shutting_down) {
          p.instance->ready_epoch = p.probe_epoch_seen;
          p.instance->ready_reader_epoch = p.reader_epoch_seen;
          serving_cv.notify_all();
        }
      }
      if (res.code == Code::shutting_down && p.request && !p.probe) {
        p.held = std::move(res);  // the reaper re-sends it elsewhere, or gives this answer
        p.resend = true;
        continue;
      }
      if (!reply.job().empty() && reply.op() == contimo_msgs::OP_JOB_START && p.instance) {
        job_owner[reply.job()[0].job_id()] = p.instance;
        job_order.push_back(reply.job()[0].job_id());
        while (job_order.size() > 4096) {
          job_owner.erase(job_order.front());
          job_order.pop_front();
        }
      }
      if (!reply.kinetostatic().empty() || !reply.constrained().empty() || !reply.plan().empty() ||
          !reply.job().empty())
        res.reply = std::make_shared<const RawReply>(RawReply{std::move(reply)});
      if (!p.probe) ++counters.replies;
      if (p.instance) {
        --p.instance->outstanding;
        res.instance = p.instance->id;
      }
      res.resent = p.resent;
      p.promise.set_value(std::move(res));
      pending.erase(it);
    }
  }
  //! New instances on the status topic get a request writer (spreading only; never under `mutex`).
  void add_new_instances() {
    if (!spreading()) return;
    std::vector<std::string> seen, fresh;
    {
      std::lock_guard<std::mutex> slock(status_mutex);
      for (const auto& [id, st] : statuses)
        if (!st.status.shutting_down() && wire::valid_client_id(id)) seen.push_back(id);
    }
    {
      std::lock_guard<std::mutex> lock(mutex);  // after status_mutex, never inside it
      for (const std::string& id : seen)
        if (!instances.count(id) && instances.size() + fresh.size() < 64) fresh.push_back(id);
    }
    for (const std::string& id : fresh) add_instance(id);
  }

  //! Handshake: a matched instance is served once it answered a ping in its current match epochs (until then
  //! its reply writer may not know our reader). Probes start short (50 ms) and back off to 400 ms.
  void probe_instances(Clock::time_point now) {
    if (reader_matched.load() == 0) return;
    for (auto& [id, inst] : instances) {
      Instance& i = *inst;
      const uint64_t epoch = i.match_epoch.load();
      if (i.matched.load() == 0 || i.probing || now < i.next_probe || handshaken(i)) continue;
      if (i.probe_epoch != epoch) i.probe_wait = Millis(50), i.probe_epoch = epoch;
      CallOptions o;
      o.timeout = i.probe_wait;
      i.next_probe = now + i.probe_wait;
      i.probe_wait = std::min(i.probe_wait * 2, Millis(400));
      contimo_msgs::Request ping;
      ping.op(contimo_msgs::OP_PING);
      i.probing = true;
      write_new(std::move(ping), o, true, &i);  // its future is dropped: the reply marks the instance ready
    }
  }

  //! Calls whose instance went or drained: re-sent to another serving one while their deadline allows, else
  //! failed at once (shutting_down, or the instance's own answer).
  void fail_over(Clock::time_point now) {
    std::unordered_set<Instance*> gone;
    for (auto& [id, inst] : instances)
      if (inst->lost.exchange(false)) gone.insert(inst.get());
    for (auto it = pending.begin(); it != pending.end();) {
      Pending& p = it->second;
      const bool lost = gone.count(p.instance) > 0;
      if (!lost && !p.resend) {
        ++it;
        continue;
      }
      Instance* to = (p.request && !p.probe && now < p.deadline) ? choose(now, p.instance) : nullptr;
      if (to && rewrite(p, to)) {
        p.resend = false;
        ++it;
        continue;
      }
      const bool answered = p.held.has_value();
      Result r = answered ? std::move(*p.held)
                          : immediate(Code::shutting_down,
                                      lost ? "the contimod instance went away before answering (its request reader "
                                             "unmatched)"
                                           : "the contimod instance is shutting down");
      fail(it->first, p, std::move(r), answered);
      it = pending.erase(it);
    }
  }

  void reap_loop() {
    std::unique_lock<std::mutex> rlock(reaper_mutex);
    while (!reaper_cv.wait_for(rlock, std::chrono::milliseconds(5), [this] { return quit; })) {
      add_new_instances();
      const auto now = Clock::now();
      std::lock_guard<std::mutex> lock(mutex);
      fail_over(now);
      for (auto it = pending.begin(); it != pending.end();) {
        if (now >= it->second.deadline) {
          fail(it->first, it->second, immediate(Code::timeout, "no reply within the timeout"));
          it = pending.erase(it);
        } else {
          ++it;
        }
      }
      probe_instances(now);
    }
  }

  //! Writes a pending call's request through an instance's writer (under `mutex`).
  bool write_to(Pending& p, contimo_msgs::Request& request, Instance* inst) {
    eprosima::fastrtps::rtps::WriteParams params;
    bool written = false;
    try {
      written = inst->writer->write(&request, params);
    } catch (const std::exception&) {  // e.g. a sequence over its IDL bound
      written = false;
    }
    if (!written) return false;
    p.identity = params.sample_identity();
    p.instance = inst;
    ++inst->outstanding;
    return true;
  }

  //! Failover: the same request (same id) to another instance.
  bool rewrite(Pending& p, Instance* to) {
    Instance* from = p.instance;
    const auto previous = p.identity;
    if (!write_to(p, *p.request, to)) return false;
    if (from) --from->outstanding;
    p.previous = previous;
    p.held.reset();
    ++p.resent;
    ++counters.resent;
    return true;
  }

  //! A new call to `inst` (under `mutex`).
  std::future<Result> write_new(contimo_msgs::Request request, const CallOptions& o, bool probe, Instance* inst) {
    request.client_id(options.client_id);
    request.warm_start(o.warm_start);
    request.model(static_cast<contimo_msgs::Model>(o.model));  // the same numbers (enum_mirrors.cpp)
    request.deadline_ns(static_cast<uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(o.deadline).count()));
    const uint64_t id = ++next_id | (probe ? probe_bit : 0);
    request.request_id(id);
    const auto sent = Clock::now();
    request.sent_ns(now_ns());
    Pending& p = pending[id];
    p.sent = sent;
    p.deadline = sent + o.timeout;
    p.probe = probe;
    p.probe_epoch_seen = inst->match_epoch.load();
    p.reader_epoch_seen = reader_epoch.load();
    std::future<Result> f = p.promise.get_future();
    // A call to a named instance (CallOptions::instance) stays there: it is never kept for failover.
    if (!probe && resendable(request.op()) && spreading() && o.instance.empty()) p.request = request;
    if (!write_to(p, request, inst)) {
      if (probe) inst->probing = false;
      p.promise.set_value(immediate(Code::invalid_request, "the request could not be serialised or written"));
      pending.erase(id);
      return f;
    }
    ++(probe ? counters.probes : counters.sent);
    return f;
  }

  //! The instance a call goes to: a job's own for its result and cancel, else the policy's; waits for one to
  //! serve until the deadline (under `lock`).
  Instance* pick(const contimo_msgs::Request& request, const std::string& named, Clock::time_point deadline,
                 std::unique_lock<std::mutex>& lock, std::string& why) {
    const bool job_call = request.op() == contimo_msgs::OP_JOB_RESULT || request.op() == contimo_msgs::OP_JOB_CANCEL;
    for (;;) {
      const auto now = Clock::now();
      const auto owner = job_call && spreading() ? job_owner.find(request.job_id()) : job_owner.end();
      if (!named.empty() && spreading()) {  // CallOptions::instance
        const auto it = instances.find(named);
        if (it != instances.end() && serving(*it->second, now)) return it->second.get();
        why = "the contimod instance '" + named + "' is not serving";
      } else if (owner != job_owner.end()) {
        if (serving(*owner->second, now)) return owner->second;
        if (owner->second->matched.load() == 0 && now - owner->second->next_probe > std::chrono::seconds(1)) {
          why = "the contimod instance that started the job (" + owner->second->id + ") is gone";
          return nullptr;
        }
      } else if (Instance* i = choose(now)) {
        return i;
      }
      if (now >= deadline) return nullptr;
      serving_cv.wait_until(lock, std::min(deadline, now + Millis(5)));
    }
  }

  std::future<Result> call(contimo_msgs::Request request, const CallOptions& o) {
    std::unique_lock<std::mutex> lock(mutex);
    std::string why = "the contimod service was not found within the timeout";
    Instance* inst = pick(request, o.instance, Clock::now() + o.timeout, lock, why);
    if (!inst) {
      ++counters.lost;
      return client::ready(immediate(Code::timeout, why));
    }
    return write_new(std::move(request), o, false, inst);
  }
};

Client::Client(ClientOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {}
Client::~Client() = default;

bool Client::wait_for_service(Millis timeout) { return wait_for_instances(1, timeout); }

bool Client::wait_for_instances(std::size_t count, Millis timeout) {
  Impl& m = *impl_;
  const auto deadline = Clock::now() + timeout;
  std::unique_lock<std::mutex> lock(m.mutex);
  for (;;) {
    const auto now = Clock::now();
    std::size_t n = 0;
    for (const auto& [id, inst] : m.instances) n += m.serving(*inst, now) ? 1 : 0;
    if (n >= count) return true;
    if (now >= deadline) return false;
    m.serving_cv.wait_until(lock, std::min(deadline, now + Millis(5)));
  }
}

std::vector<std::string> Client::instances() const {
  Impl& m = *impl_;
  std::lock_guard<std::mutex> lock(m.mutex);
  std::vector<std::string> out;
  const auto now = Clock::now();
  for (const auto& [id, inst] : m.instances)
    if (m.serving(*inst, now)) out.push_back(id);
  return out;
}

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
  std::unique_lock<std::mutex> lock(m.status_mutex);
  // The first sample, then a little longer: every instance's last sample comes as its writer matches.
  const auto deadline = Clock::now() + timeout;
  if (m.status_cv.wait_until(lock, deadline, [&m] { return !m.statuses.empty(); }))
    m.status_cv.wait_until(lock, std::min(deadline, Clock::now() + Millis(300)), [] { return false; });
  std::vector<ServiceStatus> out;
  const auto now = Clock::now();
  for (const auto& [id, seen] : m.statuses)  // a daemon that went keeps its last sample here: not listed
    if (now - seen.at < status_stale) out.push_back(raw::to_service_status(seen.status));
  return out;
}

const char* to_string(Spread s) {
  switch (s) {
    case Spread::affinity: return "affinity";
    case Spread::round_robin: return "round-robin";
    case Spread::least_queued: return "least-queued";
    case Spread::unaddressed: return "unaddressed";
  }
  return "affinity";
}

Spread parse_spread(const std::string& name) {
  for (Spread s : {Spread::affinity, Spread::round_robin, Spread::least_queued, Spread::unaddressed})
    if (name == to_string(s)) return s;
  throw std::invalid_argument("unknown spreading policy '" + name +
                              "' (affinity, round-robin, least-queued, unaddressed)");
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
