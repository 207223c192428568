// A child process for tests: started with fork/exec, killed and reaped when it goes out of
// scope, so a failing test leaves nothing running.
#pragma once

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace activedoor::testing {

class ChildProcess {
 public:
  explicit ChildProcess(std::vector<std::string> argv) : argv_(std::move(argv)) {
    // Built before fork: between fork and exec a process with other threads (DDS) may only
    // make async-signal-safe calls, and allocating is not one.
    std::vector<char*> args;
    for (auto& a : argv_) args.push_back(a.data());
    args.push_back(nullptr);
    pid_ = fork();
    if (pid_ == 0) {
      execv(args[0], args.data());
      _exit(127);
    }
  }
  ~ChildProcess() {
    if (pid_ > 0 && !reaped_) {
      kill(pid_, SIGKILL);
      Wait();
    }
  }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  bool started() const { return pid_ > 0; }
  void Signal(int sig) const { kill(pid_, sig); }
  // Waits for the exit; returns the raw status from waitpid.
  int Wait() {
    int status = 0;
    if (!reaped_) waitpid(pid_, &status, 0);
    reaped_ = true;
    return status;
  }
  // Waits up to `limit` for the exit: the raw status from waitpid, or nullopt if the process
  // still runs (the destructor kills it).
  std::optional<int> WaitFor(std::chrono::milliseconds limit) {
    const auto end = std::chrono::steady_clock::now() + limit;
    int status = 0;
    while (!reaped_) {
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        reaped_ = true;
        return status;
      }
      if (std::chrono::steady_clock::now() >= end) return std::nullopt;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return status;
  }

 private:
  std::vector<std::string> argv_;
  pid_t pid_ = -1;
  bool reaped_ = false;
};

}  // namespace activedoor::testing
