// contimo_loss_shim: packet loss and delay on loopback UDP without netem, for the `loss` tests.
//
// This kernel has no netem qdisc (tc qdisc ... netem fails, no modules), so tests/service/netns_loss.sh skips and
// nothing exercised Fast DDS's repair path. This LD_PRELOAD library stands in for netem on the sending side: it
// wraps sendto, sendmsg and sendmmsg (Fast DDS 2.9.1's UDPv4 transport sends each datagram through asio's
// synchronous send_to, which is ::sendto: `strace -f -e trace=sendto,sendmsg,sendmmsg contimod` shows
// sendto(fd, "RTPS...", n, MSG_NOSIGNAL, {AF_INET, 127.0.0.1:port}, 16) and no sendmsg; the other two are wrapped
// so that another asio or glibc version cannot bypass the shim unnoticed)
// and, for a UDP datagram whose destination is 127.0.0.0/8:
//   - drops it with probability CONTIMO_LOSS (0..1): the call still reports success, as a lossy network would;
//   - otherwise, with probability CONTIMO_DELAY_FRACTION (0..1, default 0), sends a copy CONTIMO_DELAY_MS
//     milliseconds later from a background thread. The caller never waits: Fast DDS sends from its event and
//     writer threads, and blocking them would measure our sleep, not the protocol. The copy goes out through a
//     dup() of the socket, so the application closing its descriptor (or reusing the number) in the meantime
//     cannot send our copy through the wrong socket; the copy keeps the port open at most DELAY_MS longer.
// Decisions come from a counter-based generator (splitmix64) seeded by CONTIMO_LOSS_SEED (default 1) and the
// program's name, so the daemon and a client do not drop the same datagram numbers; the sequence each thread
// sees still depends on how threads interleave, so a run is reproducible in its rates, not datagram for datagram.
//
// Both directions lose when the daemon and its clients all run with LD_PRELOAD (a sender-side shim covers the
// receiver's outgoing traffic only, which is why every process gets it).
//
// At exit (a normal exit or return from main; not SIGKILL) a process that sent any loopback datagram prints one
// line to stderr:
//   contimo-loss[<pid> <name>]: loopback datagrams 1234, dropped 250, delayed 61 (sent 60, failed 0,
//   pending at exit 1), overflow 0
// The tests parse it and require dropped (and delayed, when asked for) > 0: a shim that did nothing fails them.
//
// Nothing here is for production: it is built only with the tests (tests/support/CMakeLists.txt).

#include <dlfcn.h>
#include <errno.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <pthread.h>
#include <sys/socket.h>
#include <sys/types.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <queue>
#include <thread>
#include <vector>

namespace {

using SendtoFn = ssize_t (*)(int, const void*, size_t, int, const struct sockaddr*, socklen_t);
using SendmsgFn = ssize_t (*)(int, const struct msghdr*, int);

SendtoFn real_sendto = nullptr;
SendmsgFn real_sendmsg = nullptr;

struct Config {
  double loss = 0;
  double delay_fraction = 0;
  std::chrono::nanoseconds delay{0};
  std::uint64_t seed = 1;
};
Config config;

// Counters for the exit line (relaxed: they are read once, at exit).
std::atomic<std::uint64_t> n_loopback{0}, n_dropped{0}, n_delayed{0}, n_delayed_sent{0}, n_delayed_failed{0},
    n_overflow{0}, n_pending{0}, n_draw{0};

// The delayed datagrams' bounds: a run that delays everything at a high rate must not grow without limit
// (beyond them a datagram is dropped and counted as overflow, as a full netem queue would).
constexpr std::size_t max_pending = 65536;
constexpr std::size_t max_pending_bytes = 64u << 20;

struct Pending {
  std::chrono::steady_clock::time_point due;
  std::uint64_t order;  // FIFO among equal due times (a constant delay keeps the send order)
  int fd;               // our dup() of the caller's socket, closed after the send
  int flags;
  sockaddr_storage addr;
  socklen_t addrlen;
  std::vector<char> data;
};
struct Later {
  bool operator()(const Pending* a, const Pending* b) const {
    return a->due != b->due ? a->due > b->due : a->order > b->order;
  }
};

// Heap-allocated and never freed: exit runs static destructors while Fast DDS threads (and our sender) may still
// call in; a destroyed mutex or queue there would be undefined behaviour.
struct Delayer {
  std::mutex mutex;
  std::condition_variable wake;
  std::priority_queue<Pending*, std::vector<Pending*>, Later> queue;
  std::size_t bytes = 0;
  std::uint64_t order = 0;
  bool started = false;
};
Delayer* delayer = nullptr;

void die(const char* what) {
  std::fprintf(stderr, "contimo_loss_shim: %s\n", what);
  std::abort();  // a mistyped rate must not silently test nothing
}

double env_fraction(const char* name, double fallback) {
  const char* s = std::getenv(name);
  if (s == nullptr || *s == '\0') return fallback;
  char* end = nullptr;
  const double v = std::strtod(s, &end);
  if (end == s || *end != '\0' || !(v >= 0.0 && v <= 1.0)) die("CONTIMO_LOSS / CONTIMO_DELAY_FRACTION must be in [0, 1]");
  return v;
}

std::uint64_t env_u64(const char* name, std::uint64_t fallback, std::uint64_t max) {
  const char* s = std::getenv(name);
  if (s == nullptr || *s == '\0') return fallback;
  char* end = nullptr;
  errno = 0;
  const unsigned long long v = std::strtoull(s, &end, 10);
  if (end == s || *end != '\0' || errno != 0 || v > max) die("CONTIMO_LOSS_SEED / CONTIMO_DELAY_MS: not a valid integer");
  return v;
}

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// A uniform draw in [0, 1): 53 bits of the next counter value's hash.
double draw() {
  const std::uint64_t n = n_draw.fetch_add(1, std::memory_order_relaxed);
  return static_cast<double>(splitmix64(config.seed ^ splitmix64(n)) >> 11) * 0x1.0p-53;
}

void init() {
  // The next definitions in the lookup order: libc's (or a sanitizer's interceptors).
  real_sendto = reinterpret_cast<SendtoFn>(dlsym(RTLD_NEXT, "sendto"));
  real_sendmsg = reinterpret_cast<SendmsgFn>(dlsym(RTLD_NEXT, "sendmsg"));
  if (real_sendto == nullptr || real_sendmsg == nullptr) die("dlsym(RTLD_NEXT) found no sendto/sendmsg");
  config.loss = env_fraction("CONTIMO_LOSS", 0.0);
  config.delay_fraction = env_fraction("CONTIMO_DELAY_FRACTION", 0.0);
  config.delay = std::chrono::milliseconds(env_u64("CONTIMO_DELAY_MS", 0, 60000));
  // The program name enters the seed so that two processes of one test (same seed) draw different streams.
  std::uint64_t name_hash = 1469598103934665603ULL;  // FNV-1a
  for (const char* p = program_invocation_short_name; p != nullptr && *p != '\0'; ++p)
    name_hash = (name_hash ^ static_cast<unsigned char>(*p)) * 1099511628211ULL;
  config.seed = splitmix64(env_u64("CONTIMO_LOSS_SEED", 1, UINT64_MAX) ^ name_hash);
  delayer = new Delayer;
}

// Whether this send is ours to disturb: an IPv4 UDP datagram to 127.0.0.0/8 with no ancillary data.
bool targeted(int fd, const void* addr, socklen_t addrlen) {
  if (addr == nullptr || addrlen < static_cast<socklen_t>(sizeof(sockaddr_in))) return false;
  const auto* sa = static_cast<const sockaddr*>(addr);
  if (sa->sa_family != AF_INET) return false;
  const auto* in = static_cast<const sockaddr_in*>(addr);
  if ((ntohl(in->sin_addr.s_addr) >> 24) != 127) return false;
  int type = 0;
  socklen_t len = sizeof type;
  // A stream socket ignores the address: losing its bytes would corrupt a stream, not emulate a network.
  return getsockopt(fd, SOL_SOCKET, SO_TYPE, &type, &len) == 0 && type == SOCK_DGRAM;
}

void sender_loop() {
  Delayer& d = *delayer;
  std::unique_lock<std::mutex> lock(d.mutex);
  for (;;) {
    if (d.queue.empty()) {
      d.wake.wait(lock);
      continue;
    }
    Pending* p = d.queue.top();
    if (std::chrono::steady_clock::now() < p->due) {
      d.wake.wait_until(lock, p->due);
      continue;
    }
    d.queue.pop();
    d.bytes -= p->data.size();
    lock.unlock();
    // MSG_DONTWAIT: one full socket buffer must not hold back every other delayed datagram; a refused send is
    // a lost datagram, counted as failed.
    const ssize_t r = real_sendto(p->fd, p->data.data(), p->data.size(), p->flags | MSG_DONTWAIT,
                                  reinterpret_cast<const sockaddr*>(&p->addr), p->addrlen);
    (r >= 0 ? n_delayed_sent : n_delayed_failed).fetch_add(1, std::memory_order_relaxed);
    n_pending.fetch_sub(1, std::memory_order_relaxed);
    close(p->fd);
    delete p;
    lock.lock();
  }
}

// Queues a copy of the datagram; false when the bounds are reached or the socket cannot be duplicated.
bool delay_copy(int fd, const msghdr* msg, int flags) {
  auto* p = new Pending;
  p->due = std::chrono::steady_clock::now() + config.delay;
  p->flags = flags & ~MSG_DONTWAIT;
  std::memset(&p->addr, 0, sizeof p->addr);
  p->addrlen = msg->msg_namelen < sizeof p->addr ? msg->msg_namelen : static_cast<socklen_t>(sizeof p->addr);
  std::memcpy(&p->addr, msg->msg_name, p->addrlen);
  for (std::size_t i = 0; i < msg->msg_iovlen; ++i) {
    const char* base = static_cast<const char*>(msg->msg_iov[i].iov_base);
    p->data.insert(p->data.end(), base, base + msg->msg_iov[i].iov_len);
  }
  Delayer& d = *delayer;
  std::lock_guard<std::mutex> guard(d.mutex);
  if (d.queue.size() >= max_pending || d.bytes + p->data.size() > max_pending_bytes ||
      (p->fd = fcntl(fd, F_DUPFD_CLOEXEC, 0)) < 0) {  // CLOEXEC: exec'd children (Ipopt workers) get no copy
    delete p;
    return false;
  }
  p->order = d.order++;
  d.bytes += p->data.size();
  d.queue.push(p);
  n_pending.fetch_add(1, std::memory_order_relaxed);
  if (!d.started) {
    d.started = true;
    std::thread(sender_loop).detach();
  }
  d.wake.notify_one();
  return true;
}

}  // namespace

namespace {

std::size_t payload_size(const msghdr* msg) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < msg->msg_iovlen; ++i) n += msg->msg_iov[i].iov_len;
  return n;
}

// The one decision for every datagram that targeted() selected: drop, delay or send now.
ssize_t disturb(int fd, const msghdr* msg, int flags) {
  n_loopback.fetch_add(1, std::memory_order_relaxed);
  const std::size_t size = payload_size(msg);
  if (config.loss > 0 && draw() < config.loss) {
    n_dropped.fetch_add(1, std::memory_order_relaxed);
    return static_cast<ssize_t>(size);  // "sent": the network lost it
  }
  if (config.delay_fraction > 0 && draw() < config.delay_fraction) {
    if (delay_copy(fd, msg, flags)) {
      n_delayed.fetch_add(1, std::memory_order_relaxed);
    } else {
      n_overflow.fetch_add(1, std::memory_order_relaxed);
    }
    return static_cast<ssize_t>(size);
  }
  return real_sendmsg(fd, msg, flags);
}

ssize_t shim_sendmsg(int fd, const msghdr* msg, int flags) {
  if (real_sendmsg == nullptr) init();  // a constructor that ran before ours may already send
  if (msg == nullptr || msg->msg_controllen != 0 || !targeted(fd, msg->msg_name, msg->msg_namelen))
    return real_sendmsg(fd, msg, flags);
  return disturb(fd, msg, flags);
}

void reset_after_fork() {
  // The child has no sender thread and maybe a mutex held by a thread that is gone: start over (the old state
  // leaks in the child, which normally execs at once).
  delayer = new Delayer;
  n_loopback = n_dropped = n_delayed = n_delayed_sent = n_delayed_failed = n_overflow = n_pending = 0;
}

__attribute__((constructor)) void shim_load() {
  if (real_sendmsg == nullptr) init();
  pthread_atfork(nullptr, nullptr, reset_after_fork);
}

__attribute__((destructor)) void shim_report() {
  if (n_loopback.load() == 0) return;  // a process that never sent to loopback (a child, a tool) stays quiet
  char line[400];
  const int n = std::snprintf(
      line, sizeof line,
      "contimo-loss[%d %s]: loopback datagrams %llu, dropped %llu, delayed %llu (sent %llu, failed %llu, pending "
      "at exit %llu), overflow %llu\n",
      static_cast<int>(getpid()), program_invocation_short_name,
      static_cast<unsigned long long>(n_loopback.load()), static_cast<unsigned long long>(n_dropped.load()),
      static_cast<unsigned long long>(n_delayed.load()), static_cast<unsigned long long>(n_delayed_sent.load()),
      static_cast<unsigned long long>(n_delayed_failed.load()), static_cast<unsigned long long>(n_pending.load()),
      static_cast<unsigned long long>(n_overflow.load()));
  if (n > 0) (void)!write(2, line, static_cast<std::size_t>(n));
}

}  // namespace

extern "C" {

ssize_t sendmsg(int fd, const struct msghdr* msg, int flags) { return shim_sendmsg(fd, msg, flags); }

ssize_t sendto(int fd, const void* buf, size_t len, int flags, const struct sockaddr* addr, socklen_t addrlen) {
  iovec iov{const_cast<void*>(buf), len};
  msghdr msg{};
  msg.msg_name = const_cast<sockaddr*>(addr);
  msg.msg_namelen = addr == nullptr ? 0 : addrlen;
  msg.msg_iov = &iov;
  msg.msg_iovlen = 1;
  if (real_sendto == nullptr) init();
  // Not ours: the real sendto, so connected sockets (addr == NULL) and other families behave exactly as before.
  if (!targeted(fd, addr, msg.msg_namelen)) return real_sendto(fd, buf, len, flags, addr, addrlen);
  return disturb(fd, &msg, flags);
}

int sendmmsg(int fd, struct mmsghdr* vec, unsigned int n, int flags) {
  // One datagram at a time through the same decision; stops at the first error as the kernel's does.
  unsigned int i = 0;
  for (; i < n; ++i) {
    const ssize_t r = shim_sendmsg(fd, &vec[i].msg_hdr, flags);
    if (r < 0) return i == 0 ? -1 : static_cast<int>(i);
    vec[i].msg_len = static_cast<unsigned int>(r);
  }
  return static_cast<int>(i);
}

}  // extern "C"
