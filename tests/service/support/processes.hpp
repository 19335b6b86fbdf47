#pragma once
//! Child processes for the end-to-end tests: contimod, client processes and CLI runs are real executables,
//! so the tests start them as children (and never leave one behind) or run them as shell commands.

#include <chrono>
#include <csignal>
#include <cstddef>
#include <cstdio>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <sys/prctl.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

namespace contimo::test_support {

//! A child process (argv[0] is the executable's path), killed (SIGKILL) at the end of the test if still running,
//! so that a failed assertion never leaves a daemon serving on the test's domain.
class Process {
 public:
  explicit Process(std::vector<std::string> args) {
    // argv is built before fork: the test process has DDS threads, and the child may only exec or _exit.
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    const pid_t parent = getpid();
    pid_ = fork();
    if (pid_ == 0) {
      // Killed with the test process too: a test that crashes (its destructors never run) must not leave a
      // daemon serving on its domain, where the next test's clients would find it among their instances.
      // (The signal comes when the forking thread ends: the tests start children from the threads that own them.)
      prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (getppid() != parent) _exit(127);  // the parent died before prctl
      execv(argv[0], argv.data());
      _exit(127);
    }
  }
  ~Process() {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;

  //! The child's pid while it is not yet reaped, else -1.
  pid_t pid() const { return pid_; }
  //! Sends `s` to the child (nothing once it has been reaped: kill(-1, s) would signal every process we may).
  void signal(int s) {
    if (pid_ > 0) kill(pid_, s);
  }
  //! Whether the child still runs (an exited child is reaped here and its status kept for wait()).
  bool running() { return !reaped(); }
  //! Exit status (128 + signal if killed), or -1 if still running after the timeout (then it is left to the
  //! destructor).
  int wait(std::chrono::milliseconds timeout) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    for (;;) {
      if (reaped()) return status_;
      if (std::chrono::steady_clock::now() > end) return -1;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }
  //! Resident memory [MB] from /proc (0 if unreadable).
  double rss_mb() const {
    std::ifstream in("/proc/" + std::to_string(pid_) + "/status");
    std::string line;
    while (std::getline(in, line))
      if (line.rfind("VmRSS:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
    return 0.0;
  }

 private:
  bool reaped() {
    if (pid_ <= 0) return true;
    int st = 0;
    if (waitpid(pid_, &st, WNOHANG) != pid_) return false;
    pid_ = -1;
    status_ = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
    return true;
  }

  pid_t pid_ = -1;
  int status_ = -1;
};

struct CommandOutput {
  int status = -1;  //!< exit status, -1 if it did not exit normally (or could not be started)
  std::string out;  //!< everything it wrote to stdout
};

//! Runs a shell command line and waits for it: its stdout captured, stderr left to the test log unless the
//! command redirects it.
inline CommandOutput run_command(const std::string& command) {
  CommandOutput r;
  FILE* p = popen(command.c_str(), "r");
  if (!p) return r;
  char buf[65536];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

}  // namespace contimo::test_support
