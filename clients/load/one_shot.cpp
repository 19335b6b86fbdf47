#include "one_shot.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>

extern char** environ;

namespace contimo::load {
namespace {

using Clock = std::chrono::steady_clock;

struct Run {
  double ms = 0;
  bool ok = false;
  std::string error;  // why it failed: exit status, signal or timeout, and the first line it printed to stderr
};

struct Child {
  pid_t pid = -1;
  int pidfd = -1, err = -1;  // err: the read end of the child's stderr
  Clock::time_point start;
};

Child spawn(const std::vector<std::string>& argv) {
  int pipefd[2];
  if (pipe2(pipefd, O_CLOEXEC) != 0) throw std::runtime_error("pipe failed");
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&fa, pipefd[1], 2);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  Child c;
  c.start = Clock::now();
  const int rc = posix_spawn(&c.pid, args[0], &fa, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  close(pipefd[1]);
  if (rc != 0) {
    close(pipefd[0]);
    throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(rc));
  }
  c.err = pipefd[0];
  // A descriptor that becomes readable when the child exits: poll() waits for several at once, with a timeout.
  c.pidfd = static_cast<int>(syscall(SYS_pidfd_open, c.pid, 0));
  if (c.pidfd < 0) throw std::runtime_error("pidfd_open failed (Linux 5.3 or later is needed)");
  return c;
}

Run reap(Child& c, bool timed_out) {
  Run r;
  if (timed_out) kill(c.pid, SIGKILL);
  int status = 0;
  waitpid(c.pid, &status, 0);
  r.ms = std::chrono::duration<double, std::milli>(Clock::now() - c.start).count();
  char buf[512];
  const ssize_t n = read(c.err, buf, sizeof buf - 1);
  std::string text = n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : "";
  text = text.substr(0, text.find('\n'));
  close(c.err);
  close(c.pidfd);
  r.ok = !timed_out && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  if (timed_out)
    r.error = "killed after the timeout";
  else if (WIFSIGNALED(status))
    r.error = "ended by signal " + std::to_string(WTERMSIG(status));
  else if (!r.ok)
    r.error = "exit " + std::to_string(WEXITSTATUS(status));
  if (!r.ok && !text.empty()) r.error += ": " + text;
  return r;
}

//! Starts every command at once and waits for all (each at most timeout_ms).
std::vector<Run> run_together(const std::vector<std::vector<std::string>>& commands, int timeout_ms) {
  std::vector<Child> children;
  for (const auto& c : commands) children.push_back(spawn(c));
  std::vector<Run> runs(children.size());
  std::vector<bool> done(children.size(), false);
  const auto deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
  for (std::size_t left = children.size(); left > 0;) {
    std::vector<pollfd> fds;
    std::vector<std::size_t> which;
    for (std::size_t i = 0; i < children.size(); ++i)
      if (!done[i]) {
        fds.push_back({children[i].pidfd, POLLIN, 0});
        which.push_back(i);
      }
    const auto wait = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    const int n = poll(fds.data(), fds.size(), static_cast<int>(std::max<long long>(0, wait)));
    if (n <= 0) {  // the timeout: whatever still runs is killed
      for (std::size_t i : which) runs[i] = reap(children[i], true);
      break;
    }
    for (std::size_t k = 0; k < fds.size(); ++k)
      if (fds[k].revents & POLLIN) {
        runs[which[k]] = reap(children[which[k]], false);
        done[which[k]] = true;
        --left;
      }
  }
  return runs;
}

double pct(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double rank = std::ceil(p * static_cast<double>(v.size()));
  const std::size_t i = rank < 1.0 ? 0 : static_cast<std::size_t>(rank) - 1;
  return v[std::min(i, v.size() - 1)];
}

struct Summary {
  std::vector<double> ms;
  int failed = 0;
  std::string first_error;
  void add(const Run& r) {
    ms.push_back(r.ms);
    if (!r.ok && failed++ == 0) first_error = r.error;
  }
  nlohmann::json json() const {
    return {{"runs", ms.size()}, {"failed", failed}, {"p50_ms", pct(ms, 0.5)}, {"p90_ms", pct(ms, 0.9)},
            {"p99_ms", pct(ms, 0.99)}, {"max_ms", pct(ms, 1.0)}, {"first_error", first_error}};
  }
};

}  // namespace

std::string default_cli() {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path here = fs::canonical("/proc/self/exe", ec).parent_path();
  for (const fs::path& p : {here / "contimo", here.parent_path() / "contimo" / "contimo"})
    if (fs::exists(p, ec)) return p.string();
  return "contimo";
}

int run_one_shot(const OneShotOptions& o) {
  std::vector<std::string> remote{o.cli, "--domain", std::to_string(o.domain)};
  remote.insert(remote.end(), o.command.begin(), o.command.end());
  std::vector<std::string> local{o.cli, "--local"};
  local.insert(local.end(), o.command.begin(), o.command.end());
  // ping and status exist only through the daemon: no baseline for them.
  const bool baseline = o.command.empty() || (o.command.front() != "ping" && o.command.front() != "status");
  const auto stop_at = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.duration_s));

  // Sequential, the baseline interleaved: both see the same machine.
  Summary seq, base, together;
  const bool progress = !o.json && isatty(2);  // a progress line only for a person watching
  for (int i = 0; i < o.runs && Clock::now() < stop_at; ++i) {
    if (baseline) base.add(run_together({local}, o.timeout_ms).front());
    seq.add(run_together({remote}, o.timeout_ms).front());
    if (progress && (i + 1) % 10 == 0) std::fprintf(stderr, "\rone-shot: %d/%d sequential runs", i + 1, o.runs);
  }
  if (progress && o.runs >= 10) std::fprintf(stderr, "\n");
  int rounds = 0;
  for (; rounds < o.rounds && Clock::now() < stop_at; ++rounds)
    for (const Run& r : run_together(std::vector<std::vector<std::string>>(static_cast<std::size_t>(o.parallel), remote),
                                     o.timeout_ms))
      together.add(r);

  nlohmann::json report{{"command", remote}, {"sequential", seq.json()}, {"together", together.json()},
                        {"rounds", rounds}, {"parallel", o.parallel}};
  if (baseline) report["local_baseline"] = base.json();
  const double b50 = pct(base.ms, 0.5);
  if (b50 > 0) report["p50_vs_local"] = pct(seq.ms, 0.5) / b50;
  if (o.json) {
    std::cout << report.dump() << std::endl;
  } else {
    auto line = [](const char* name, const Summary& s) {
      std::printf("%-22s %5zu runs  p50 %7.1f ms  p90 %7.1f ms  p99 %7.1f ms  max %7.1f ms  failed %d%s%s\n", name,
                  s.ms.size(), pct(s.ms, 0.5), pct(s.ms, 0.9), pct(s.ms, 0.99), pct(s.ms, 1.0), s.failed,
                  s.failed ? "  first: " : "", s.first_error.c_str());
    };
    std::printf("contimo-load one-shot: each run a whole process, spawn to exit\n");
    line("through contimod", seq);
    if (baseline) line("--local (baseline)", base);
    if (rounds > 0) line(("x" + std::to_string(o.parallel) + " at once").c_str(), together);
    if (b50 > 0) std::printf("p50 through contimod / --local: %.2fx\n", pct(seq.ms, 0.5) / b50);
  }
  return seq.failed == 0 && together.failed == 0 && base.failed == 0 ? 0 : 1;
}

}  // namespace contimo::load
