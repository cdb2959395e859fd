#pragma once
// Independent jobs in worker processes. A single-threaded parent forks one child a job, at
// most `workers` at once; the child computes the job's result text, writes it into a pipe
// and exits. A crash in one job cannot take the others down, jobs share nothing (MuJoCo's
// loader needs no lock), and a job's result does not depend on how many run at once.

#include <cstddef>
#include <functional>
#include <string>

namespace skidpad {

struct JobOutcome {
  std::size_t job = 0;
  bool ok = false;   // the child exited normally after writing its result
  std::string text;  // the result, or why there is none ("worker killed by signal 9 (Killed)")
};

// Runs work(0) ... work(count - 1), each in its own child process (work runs in the child;
// an exception it throws makes a failed outcome carrying its message). `done` runs in the
// parent as each job ends, in completion order; if it throws, the children still running
// are killed and reaped before the exception leaves. Children die with the parent (Linux).
// Throws std::runtime_error when no process or pipe can be made.
void run_jobs(std::size_t count, unsigned workers,
              const std::function<std::string(std::size_t)>& work,
              const std::function<void(const JobOutcome&)>& done);

// The cores this process may run on (its CPU affinity, which batch systems restrict), >= 1.
unsigned available_cores();

}  // namespace skidpad
