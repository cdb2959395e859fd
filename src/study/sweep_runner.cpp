#include "skidpad/study/sweep_runner.hpp"

#include <fcntl.h>
#include <malloc.h>
#include <poll.h>
#include <sched.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <thread>
#include <vector>

namespace skidpad {
namespace {

// What a worker sends back for each job: a tag, the length of the text, the text.
constexpr char tag_ok = '+', tag_error = '!';  // error: an exception; the worker then exits 1
constexpr std::size_t header = 1 + sizeof(std::uint64_t);

struct Worker {
  pid_t pid = -1;
  int fd = -1;                     // the parent's end of the worker's socket
  std::optional<std::size_t> job;  // the job it is on
  std::string text;                // what it sent of that job's reply so far
};

// Sends all of `data` (MSG_NOSIGNAL: a closed peer is an error, not SIGPIPE). false if the
// peer is gone.
bool send_all(int fd, const void* data, std::size_t size) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::send(fd, p, size, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

// Reads exactly `size` bytes; false at the end of the stream.
bool read_all(int fd, void* data, std::size_t size) {
  char* p = static_cast<char*>(data);
  while (size > 0) {
    const ssize_t n = ::read(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

void send_reply(int fd, char tag, const std::string& text) {
  char head[header];
  head[0] = tag;
  const std::uint64_t size = text.size();
  std::memcpy(head + 1, &size, sizeof size);
  if (send_all(fd, head, sizeof head)) send_all(fd, text.data(), text.size());
}

// A worker: runs the jobs the parent sends, one after another, until the parent closes its
// end; an exception ends the worker (exit status 1) after its message is sent.
[[noreturn]] void worker_main(int fd, pid_t parent, const std::vector<Worker>& siblings,
                              const std::function<std::string(std::size_t)>& work) {
  for (const Worker& w : siblings) ::close(w.fd);
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(1);  // the parent died before prctl
  // Freed memory stays in the worker for its next job: mapped afresh, every page of a job's
  // buffers (model, mjData, log) would fault again, a cost here of about 3 ms a MB.
  ::mallopt(M_MMAP_THRESHOLD, 32 << 20);
  ::mallopt(M_TRIM_THRESHOLD, 1 << 30);
  std::uint64_t job = 0;
  while (read_all(fd, &job, sizeof job)) {
    try {
      send_reply(fd, tag_ok, work(static_cast<std::size_t>(job)));
    } catch (const std::exception& e) {
      send_reply(fd, tag_error, e.what());
      ::_exit(1);
    }
  }
  ::_exit(0);  // no atexit handlers, no flushing of the parent's buffers
}

Worker spawn(pid_t self, const std::vector<Worker>& siblings,
             const std::function<std::string(std::size_t)>& work) {
  int fds[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0)
    throw std::runtime_error(std::string("sweep: cannot make a socket pair (") +
                             std::strerror(errno) + ")");
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw std::runtime_error(std::string("sweep: cannot fork (") + std::strerror(errno) + ")");
  }
  if (pid == 0) {
    ::close(fds[0]);
    worker_main(fds[1], self, siblings, work);
  }
  ::close(fds[1]);
  return {pid, fds[0], std::nullopt, {}};
}

// The text of the reply `w` has sent so far, without its header.
std::string reply_text(const Worker& w) {
  return w.text.size() > header ? w.text.substr(header) : std::string();
}

// The outcome of a job whose worker ended before it replied in full.
JobOutcome outcome(const Worker& w, int wait_status) {
  JobOutcome o{*w.job, false, reply_text(w)};
  if (WIFEXITED(wait_status) && WEXITSTATUS(wait_status) == 0) {
    o.ok = true;
  } else if (WIFEXITED(wait_status)) {
    o.text = "worker exited with status " + std::to_string(WEXITSTATUS(wait_status)) +
             (o.text.empty() ? "" : ": " + o.text);
  } else if (WIFSIGNALED(wait_status)) {
    o.text = "worker killed by signal " + std::to_string(WTERMSIG(wait_status)) + " (" +
             ::strsignal(WTERMSIG(wait_status)) + ")";
  } else {
    o.text = "worker ended abnormally";
  }
  return o;
}

// The length of the complete ok reply in w.text, if there is one.
std::optional<std::size_t> complete_reply(const Worker& w) {
  if (w.text.size() < header || w.text[0] != tag_ok) return std::nullopt;
  std::uint64_t size = 0;
  std::memcpy(&size, w.text.data() + 1, sizeof size);
  if (w.text.size() < header + size) return std::nullopt;
  return static_cast<std::size_t>(size);
}

int reap(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

// Kills and reaps the workers still running when run_jobs leaves early.
struct Reaper {
  std::vector<Worker>& workers;
  ~Reaper() {
    for (const Worker& w : workers) {
      ::kill(w.pid, SIGKILL);
      ::close(w.fd);
      reap(w.pid);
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
  auto retire = [&](std::size_t i) {  // closes, reaps and forgets active[i]; its wait status
    ::close(active[i].fd);
    const int status = reap(active[i].pid);
    active.erase(active.begin() + static_cast<std::ptrdiff_t>(i));
    return status;
  };
  auto give = [&](Worker& w) {  // the next job to an idle worker; false if it is gone
    const std::uint64_t job = next;
    if (!send_all(w.fd, &job, sizeof job)) return false;
    w.job = next++;
    w.text.clear();
    return true;
  };
  while (next < count || !active.empty()) {
    // Idle workers take the next jobs; those left without one stop. One that died between
    // jobs is dropped: it was on none.
    for (std::size_t i = active.size(); i-- > 0;)
      if (!active[i].job && (next >= count || !give(active[i]))) retire(i);
    // A worker a slot while jobs remain: at the start, and in place of those that ended.
    while (active.size() < std::max(1u, workers) && next < count) {
      active.push_back(spawn(self, active, work));
      if (!give(active.back())) {
        const int status = retire(active.size() - 1);
        throw std::runtime_error("sweep: a new worker ended at once (wait status " +
                                 std::to_string(status) + ")");
      }
    }
    if (active.empty()) continue;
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
      if (n < 0 && errno == EINTR) continue;
      if (n > 0) {
        w.text.append(buf, static_cast<std::size_t>(n));
        if (const auto size = complete_reply(w)) {
          const JobOutcome o{*w.job, true, w.text.substr(header, *size)};
          w.job.reset();
          w.text.clear();
          done(o);
        }
        continue;
      }
      // End of the stream: the worker has exited or is about to.
      const Worker ended = w;
      const int status = retire(i);
      if (ended.job) done(outcome(ended, status));
    }
  }
}

unsigned available_cores() {
  cpu_set_t set;
  if (::sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  return std::max(1u, std::thread::hardware_concurrency());
}

}  // namespace skidpad
