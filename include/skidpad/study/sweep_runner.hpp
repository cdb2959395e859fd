#pragma once
// Independent jobs in worker processes. A single-threaded parent forks `workers` children
// (fewer for fewer jobs), each running job after job as the parent hands them out over a
// socket and sending back each job's result text; so a worker keeps what a process caches
// (a compiled model, its allocations) from one job to the next, while what it
// computes depends on the job alone. A crash in one job cannot take the others down: that
// job fails, and a new worker takes the dead one's place for the jobs left.

#include <cstddef>
#include <functional>
#include <string>

namespace skidpad {

struct JobOutcome {
  std::size_t job = 0;
  bool ok = false;   // the worker sent the whole result (or exited with status 0)
  std::string text;  // the result, or why there is none ("worker killed by signal 9 (Killed)")
};

// Runs work(0) ... work(count - 1) in worker processes (work runs in a child, in job order
// within each child; an exception it throws makes a failed outcome carrying its message,
// "worker exited with status 1: <message>", and ends that worker). `done` runs in the
// parent as each job ends, in completion order; if it throws, the children still running
// are killed and reaped before the exception leaves. Children die with the parent (Linux).
// Throws std::runtime_error when no process or socket can be made.
void run_jobs(std::size_t count, unsigned workers,
              const std::function<std::string(std::size_t)>& work,
              const std::function<void(const JobOutcome&)>& done);

// The cores this process may run on (its CPU affinity, which batch systems restrict), >= 1.
unsigned available_cores();

}  // namespace skidpad
