#include "contimo_pool/ipopt_pool.hpp"

#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <thread>

#include "protocol.hpp"

extern char** environ;

namespace contimo::pool {

std::string IpoptPool::default_worker_path() {
  if (const char* env = std::getenv("CONTIMO_IPOPT_WORKER"); env && *env) return env;
  char self[4096];
  const ssize_t n = ::readlink("/proc/self/exe", self, sizeof self - 1);
  if (n > 0) {
    std::string dir(self, static_cast<std::size_t>(n));
    dir = dir.substr(0, dir.find_last_of('/'));
    const std::string beside = dir + "/contimo-ipopt-worker";
    if (::access(beside.c_str(), X_OK) == 0) return beside;
  }
  return CONTIMO_IPOPT_WORKER_BUILD_PATH;
}

IpoptPool::IpoptPool(PoolConfig config) : config_(std::move(config)) {
  if (config_.worker_path.empty()) config_.worker_path = default_worker_path();
  robot_dir_ = config_.robot_dir;
  if (config_.workers < 1) throw std::runtime_error("ipopt pool: at least one worker is needed");
  slots_.resize(static_cast<std::size_t>(config_.workers));
  try {
    for (Slot& s : slots_) spawn(s);
  } catch (...) {
    for (Slot& s : slots_)
      if (s.pid > 0) retire(s, true);
    throw;
  }
}

IpoptPool::~IpoptPool() {
  {
    std::unique_lock<std::mutex> lock(mutex_);
    stopping_ = true;
    idle_.notify_all();
    // Busy slots are finished by their callers, who see stopping_ and retire nothing more.
    idle_.wait(lock, [&] {
      for (const Slot& s : slots_)
        if (s.busy) return false;
      return true;
    });
  }
  for (Slot& s : slots_) {
    if (s.fd >= 0) ::close(s.fd);  // end of input: the worker exits by itself
    s.fd = -1;
  }
  for (Slot& s : slots_) {
    for (int k = 0; k < 50 && s.pid > 0; ++k) {
      if (::waitpid(s.pid, nullptr, WNOHANG) == s.pid) s.pid = -1;
      else std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    if (s.pid > 0) retire(s, true);
  }
}

void IpoptPool::spawn(Slot& s) {
  int sv[2];
  // A socket pair instead of two pipes: one descriptor each way, and send(MSG_NOSIGNAL) never raises SIGPIPE.
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0)
    throw std::runtime_error(std::string("ipopt pool: socketpair: ") + std::strerror(errno));
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, sv[1], 0);
  posix_spawn_file_actions_adddup2(&fa, sv[1], 1);
  std::vector<std::string> args{config_.worker_path};
  std::string dir;
  {
    std::lock_guard<std::mutex> lock(mutex_);  // never held by spawn's callers
    dir = robot_dir_;
  }
  if (!dir.empty()) args.insert(args.end(), {"--robot-dir", dir});
  if (config_.allow_fault_injection) args.emplace_back("--allow-fault-injection");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = ::posix_spawn(&pid, config_.worker_path.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  ::close(sv[1]);
  if (rc != 0) {
    ::close(sv[0]);
    throw std::runtime_error("ipopt pool: cannot start " + config_.worker_path + ": " + std::strerror(rc));
  }
  s.pid = pid;
  s.fd = sv[0];
  std::string body;
  const protocol::Read r = protocol::read_frame(s.fd, body, Clock::now() + config_.start_timeout);
  if (r != protocol::Read::frame || !protocol::is_ready(body)) {
    retire(s, true);
    throw std::runtime_error("ipopt pool: worker " + config_.worker_path + " did not become ready");
  }
}

void IpoptPool::retire(Slot& s, bool kill_first) {
  if (s.fd >= 0) ::close(s.fd);
  s.fd = -1;
  if (s.pid <= 0) return;
  if (kill_first) ::kill(s.pid, SIGKILL);
  int st = 0;
  while (::waitpid(s.pid, &st, 0) < 0 && errno == EINTR) {
  }
  s.pid = -1;
}

void IpoptPool::replace(Slot& s, Fault fault, std::string& why) {
  const bool kill_first = fault != Fault::died;
  int st = 0;
  if (kill_first) ::kill(s.pid, SIGKILL);
  if (fault == Fault::hang) ++hangs_;
  if (fault == Fault::bad_reply) ++bad_replies_;
  if (s.fd >= 0) ::close(s.fd);
  s.fd = -1;
  if (!kill_first) {
    // The peer closed or misbehaved; give it a moment to exit, then make sure.
    pid_t r = 0;
    for (int k = 0; k < 100 && (r = ::waitpid(s.pid, &st, WNOHANG)) == 0; ++k)
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    if (r == 0) {
      ::kill(s.pid, SIGKILL);
      ::waitpid(s.pid, &st, 0);
      ++exits_;  // it closed its end of the channel: counted as an exit
      why += " (closed its channel; killed)";
    } else if (WIFSIGNALED(st)) {
      ++crashes_;
      why += " (killed by signal " + std::to_string(WTERMSIG(st)) + ")";
    } else if (WIFEXITED(st)) {
      ++exits_;
      why += " (exited with status " + std::to_string(WEXITSTATUS(st)) + ")";
    }
  } else {
    ::waitpid(s.pid, &st, 0);
  }
  s.pid = -1;
  ++restarts_;
  try {
    spawn(s);
  } catch (const std::exception& e) {
    why += "; replacement failed: " + std::string(e.what());  // the slot retries at its next use
  }
}

PoolReply IpoptPool::solve(const std::string& robot, const ConstrainedIkRequest& request, Clock::time_point deadline,
                           const std::string& fault) {
  const auto t0 = Clock::now();
  PoolReply reply;
  Slot* slot = nullptr;
  bool stale = false;
  std::uint64_t generation = 0;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    auto free_slot = [&]() -> Slot* {
      for (Slot& s : slots_)
        if (!s.busy) return &s;
      return nullptr;
    };
    idle_.wait_until(lock, deadline, [&] { return stopping_ || free_slot() != nullptr; });
    if (stopping_) {
      reply.status = Status::shutting_down;
      reply.message = "the constrained-IK pool is shutting down";
      return reply;
    }
    slot = free_slot();
    if (!slot) {
      reply.status = Status::deadline_exceeded;
      reply.message = "no constrained-IK worker became free before the deadline";
      return reply;
    }
    slot->busy = true;
    stale = slot->generation != generation_;
    generation = generation_;
  }
  auto release = [&] {
    std::lock_guard<std::mutex> lock(mutex_);
    slot->busy = false;
    idle_.notify_all();
  };
  Slot& s = *slot;
  // A worker started before the last reload_robots() has the old robots: it is retired (idle, so nothing is
  // lost) and started again below. Not counted as a restart: nothing failed.
  if (stale && s.pid > 0) {
    retire(s, true);
    try {
      spawn(s);
    } catch (const std::exception& e) {  // the slot (pid -1) is started again at its next use
      reply.status = Status::internal;
      reply.message = std::string("no constrained-IK worker after the robot reload: ") + e.what();
      release();
      return reply;
    }
  }
  // A worker that died while idle (or whose replacement failed) is replaced before use.
  if (s.pid <= 0 || ::waitpid(s.pid, nullptr, WNOHANG) == s.pid) {
    if (s.pid > 0) ++exits_;
    s.pid = -1;
    std::string why;
    if (s.fd >= 0) ::close(s.fd);
    s.fd = -1;
    ++restarts_;
    try {
      spawn(s);
    } catch (const std::exception& e) {
      reply.status = Status::internal;
      reply.message = std::string("no constrained-IK worker: ") + e.what();
      release();
      return reply;
    }
  }
  s.generation = generation;  // only this thread touches a busy slot
  std::string body;
  using protocol::Read;
  Read r = protocol::write_frame(s.fd, protocol::encode_request(robot, request, fault)) ? Read::frame : Read::closed;
  if (r == Read::frame) r = protocol::read_frame(s.fd, body, deadline);
  if (r == Read::frame) {
    try {
      reply.result = protocol::decode_result(body, reply.solve_time_us);
      reply.status = Status::ok;
      ++solved_;
    } catch (const std::exception& e) {
      reply.status = Status::internal;
      reply.message = "constrained-IK worker " + std::to_string(s.pid) + " sent a malformed reply; replaced";
      replace(s, Fault::bad_reply, reply.message);
    }
  } else if (r == Read::timed_out) {
    reply.status = Status::deadline_exceeded;
    reply.message = "constrained-IK worker " + std::to_string(s.pid) + " did not answer before the deadline; replaced";
    replace(s, Fault::hang, reply.message);
  } else {
    reply.status = Status::internal;
    reply.message = "constrained-IK worker " + std::to_string(s.pid) + " failed during the request; replaced";
    replace(s, r == Read::oversized ? Fault::bad_reply : Fault::died, reply.message);
  }
  reply.round_trip_us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
  release();
  return reply;
}

void IpoptPool::reload_robots(const std::string& robot_dir) {
  std::lock_guard<std::mutex> lock(mutex_);
  robot_dir_ = robot_dir;
  ++generation_;
}

void IpoptPool::set_robot_dir(const std::string& robot_dir) {
  std::lock_guard<std::mutex> lock(mutex_);
  robot_dir_ = robot_dir;
}

PoolCounters IpoptPool::counters() const {
  return {solved_.load(), restarts_.load(), crashes_.load(), exits_.load(), hangs_.load(), bad_replies_.load()};
}

std::vector<int> IpoptPool::pids() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<int> out;
  for (const Slot& s : slots_) out.push_back(s.pid);
  return out;
}

}  // namespace contimo::pool
