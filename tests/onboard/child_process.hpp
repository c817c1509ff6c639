#pragma once
// A program under test as a child process: its stdout through a pipe (read line by line,
// each read bounded by a timeout so a hung child fails the test instead of hanging it),
// signals, and its exit code.

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <string>
#include <vector>

extern char** environ;

namespace teleop::onboard::testing {

class ChildProcess {
 public:
  explicit ChildProcess(const std::vector<std::string>& argv) {
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) {
      return;
    }
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_adddup2(&fa, fds[1], STDOUT_FILENO);
    std::vector<char*> args;
    for (const std::string& a : argv) {
      args.push_back(const_cast<char*>(a.c_str()));  // posix_spawn's historical signature
    }
    args.push_back(nullptr);
    if (::posix_spawn(&pid_, args[0], &fa, nullptr, args.data(), environ) != 0) {
      pid_ = -1;
    }
    posix_spawn_file_actions_destroy(&fa);
    ::close(fds[1]);
    out_ = fds[0];
  }
  ~ChildProcess() {
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      (void)wait();
    }
    if (out_ >= 0) {
      ::close(out_);
    }
  }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  bool started() const noexcept { return pid_ > 0; }

  /// The next line of the child's stdout (without the newline); empty on EOF or when
  /// nothing arrives within `timeout_ms`.
  std::string read_line(int timeout_ms) {
    for (;;) {
      const std::size_t nl = buf_.find('\n');
      if (nl != std::string::npos) {
        std::string line = buf_.substr(0, nl);
        buf_.erase(0, nl + 1);
        return line;
      }
      pollfd p{out_, POLLIN, 0};
      if (::poll(&p, 1, timeout_ms) <= 0) {
        return {};
      }
      char chunk[512];
      const ssize_t n = ::read(out_, chunk, sizeof chunk);
      if (n <= 0) {
        return {};
      }
      buf_.append(chunk, static_cast<std::size_t>(n));
    }
  }

  /// Everything the child still writes, until it closes its stdout.
  std::string read_rest() {
    std::string all = buf_;
    buf_.clear();
    char chunk[4096];
    for (ssize_t n = ::read(out_, chunk, sizeof chunk); n > 0;
         n = ::read(out_, chunk, sizeof chunk)) {
      all.append(chunk, static_cast<std::size_t>(n));
    }
    return all;
  }

  void signal(int sig) const { ::kill(pid_, sig); }

  /// Waits for the child to exit: its exit code, or 128 + the signal that ended it.
  int wait() {
    int status = 0;
    if (pid_ <= 0 || ::waitpid(pid_, &status, 0) != pid_) {
      return -1;
    }
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }

 private:
  pid_t pid_ = -1;
  int out_ = -1;
  std::string buf_;
};

}  // namespace teleop::onboard::testing
