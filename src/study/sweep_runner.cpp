#include "skidpad/study/sweep_runner.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sched.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <stdexcept>
#include <thread>
#include <vector>

namespace skidpad {
namespace {

struct Worker {
  pid_t pid = -1;
  int fd = -1;  // read end of the child's pipe
  std::size_t job = 0;
  std::string text;
};

void write_all(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;  // the parent is gone
    done += static_cast<std::size_t>(n);
  }
}

[[noreturn]] void child(int fd, pid_t parent, const std::vector<Worker>& siblings,
                        const std::function<std::string(std::size_t)>& work, std::size_t job) {
  for (const Worker& w : siblings) ::close(w.fd);
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(1);  // the parent died before prctl
  std::string text;
  int code = 0;
  try {
    text = work(job);
  } catch (const std::exception& e) {
    text = e.what();
    code = 1;
  }
  write_all(fd, text);
  ::_exit(code);  // no atexit handlers, no flushing of the parent's buffers
}

JobOutcome outcome(const Worker& w, int wait_status) {
  JobOutcome o{w.job, false, w.text};
  if (WIFEXITED(wait_status) && WEXITSTATUS(wait_status) == 0) {
    o.ok = true;
  } else if (WIFEXITED(wait_status)) {
    o.text = "worker exited with status " + std::to_string(WEXITSTATUS(wait_status)) +
             (w.text.empty() ? "" : ": " + w.text);
  } else if (WIFSIGNALED(wait_status)) {
    o.text = "worker killed by signal " + std::to_string(WTERMSIG(wait_status)) + " (" +
             ::strsignal(WTERMSIG(wait_status)) + ")";
  } else {
    o.text = "worker ended abnormally";
  }
  return o;
}

// Kills and reaps the workers still running when run_jobs leaves early.
struct Reaper {
  std::vector<Worker>& workers;
  ~Reaper() {
    for (const Worker& w : workers) {
      ::kill(w.pid, SIGKILL);
      ::close(w.fd);
      ::waitpid(w.pid, nullptr, 0);
    }
  }
};

}  // namespace

void run_jobs(std::size_t count, unsigned workers,
              const std::function<std::string(std::size_t)>& work,
              const std::function<void(const JobOutcome&)>& done) {
  const pid_t self = ::getpid();
  std::vector<Worker> active;
  Reaper reaper{active};
  std::size_t next = 0;
  char buf[65536];
  while (next < count || !active.empty()) {
    while (active.size() < std::max(1u, workers) && next < count) {
      int fds[2];
      if (::pipe2(fds, O_CLOEXEC) != 0)
        throw std::runtime_error(std::string("sweep: cannot make a pipe (") + std::strerror(errno) +
                                 ")");
      const pid_t pid = ::fork();
      if (pid < 0) {
        ::close(fds[0]);
        ::close(fds[1]);
        throw std::runtime_error(std::string("sweep: cannot fork (") + std::strerror(errno) + ")");
      }
      if (pid == 0) {
        ::close(fds[0]);
        child(fds[1], self, active, work, next);
      }
      ::close(fds[1]);
      active.push_back({pid, fds[0], next++, {}});
    }
    std::vector<pollfd> polls;
    for (const Worker& w : active) polls.push_back({w.fd, POLLIN, 0});
    if (::poll(polls.data(), polls.size(), -1) < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("sweep: poll failed (") + std::strerror(errno) + ")");
    }
    // Backwards, so that erasing a finished worker keeps the remaining indices valid.
    for (std::size_t i = polls.size(); i-- > 0;) {
      if (!polls[i].revents) continue;
      Worker& w = active[i];
      const ssize_t n = ::read(w.fd, buf, sizeof buf);
      if (n > 0) {
        w.text.append(buf, static_cast<std::size_t>(n));
        continue;
      }
      if (n < 0 && errno == EINTR) continue;
      // End of the pipe: the child has exited or is about to.
      int status = 0;
      ::close(w.fd);
      while (::waitpid(w.pid, &status, 0) < 0 && errno == EINTR) {
      }
      const JobOutcome o = outcome(w, status);
      active.erase(active.begin() + static_cast<std::ptrdiff_t>(i));
      done(o);
    }
  }
}

unsigned available_cores() {
  cpu_set_t set;
  if (::sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  return std::max(1u, std::thread::hardware_concurrency());
}

}  // namespace skidpad
