// Worker processes: every job's result arrives whatever the number of workers; a worker runs
// jobs in turn; a crash or an exception in one job is reported, a new worker replaces the dead
// one and the others go on; no worker outlives run_jobs.
#include "skidpad/study/sweep_runner.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <map>
#include <thread>

namespace {

using namespace skidpad;

// A job's result that depends on the job alone; some are large (beyond a pipe's buffer).
std::string result_of(std::size_t job) {
  return std::string(job % 3 == 0 ? 200000 : 10, static_cast<char>('a' + job % 26)) +
         std::to_string(job);
}

std::map<std::size_t, JobOutcome> run_all(std::size_t count, unsigned workers,
                                          const std::function<std::string(std::size_t)>& work) {
  std::map<std::size_t, JobOutcome> out;
  run_jobs(count, workers, work,
           [&](const JobOutcome& o) { EXPECT_TRUE(out.emplace(o.job, o).second); });
  return out;
}

bool no_children_left() { return ::waitpid(-1, nullptr, WNOHANG) < 0 && errno == ECHILD; }

TEST(SweepRunner, EveryResultArrivesWhateverTheNumberOfWorkers) {
  for (unsigned workers : {1u, 2u, 5u, 64u}) {
    const auto out = run_all(12, workers, result_of);
    ASSERT_EQ(out.size(), 12u) << workers;
    for (const auto& [job, o] : out) {
      EXPECT_TRUE(o.ok);
      EXPECT_EQ(o.text, result_of(job));
    }
  }
  EXPECT_TRUE(no_children_left());
  EXPECT_TRUE(run_all(0, 2, result_of).empty());
}

TEST(SweepRunner, CrashesAndExceptionsFailOnlyTheirJob) {
  const auto out = run_all(6, 2, [](std::size_t job) -> std::string {
    if (job == 1) std::abort();
    if (job == 2) ::raise(SIGKILL);
    if (job == 3) throw std::runtime_error("no grip at all");
    if (job == 4) std::_Exit(7);
    return "fine";
  });
  ASSERT_EQ(out.size(), 6u);
  EXPECT_TRUE(out.at(0).ok);
  EXPECT_EQ(out.at(0).text, "fine");
  EXPECT_FALSE(out.at(1).ok);
  EXPECT_NE(out.at(1).text.find("killed by signal " + std::to_string(SIGABRT)), std::string::npos)
      << out.at(1).text;
  EXPECT_NE(out.at(2).text.find("killed by signal " + std::to_string(SIGKILL)), std::string::npos);
  EXPECT_FALSE(out.at(3).ok);
  EXPECT_EQ(out.at(3).text, "worker exited with status 1: no grip at all");
  EXPECT_EQ(out.at(4).text, "worker exited with status 7");
  EXPECT_TRUE(out.at(5).ok);
  EXPECT_TRUE(no_children_left());
}

// A worker runs job after job; one that dies is replaced, and the jobs after it still run.
TEST(SweepRunner, AWorkerRunsJobsInTurnAndADeadOneIsReplaced) {
  const auto out = run_all(6, 1, [](std::size_t job) -> std::string {
    if (job == 2) ::raise(SIGKILL);
    return std::to_string(::getpid());
  });
  ASSERT_EQ(out.size(), 6u);
  EXPECT_EQ(out.at(0).text, out.at(1).text) << "jobs 0 and 1 ran in one worker";
  EXPECT_FALSE(out.at(2).ok);
  EXPECT_EQ(out.at(2).text, "worker killed by signal " + std::to_string(SIGKILL) + " (" +
                                ::strsignal(SIGKILL) + ")");
  for (std::size_t job : {3u, 4u, 5u}) {
    EXPECT_TRUE(out.at(job).ok);
    EXPECT_NE(out.at(job).text, out.at(0).text) << "a new worker took job " << job;
    EXPECT_EQ(out.at(job).text, out.at(3).text);
  }
  EXPECT_TRUE(no_children_left());
}

// At most `workers` run at once: 6 jobs of 0.2 s on 2 workers take at least 0.6 s.
TEST(SweepRunner, RunsAtMostWorkersAtOnce) {
  const auto start = std::chrono::steady_clock::now();
  run_all(6, 2, [](std::size_t) {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    return std::string("done");
  });
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_GE(elapsed, 0.6);
}

TEST(SweepRunner, AnExceptionFromDoneKillsAndReapsTheRunningWorkers) {
  const auto start = std::chrono::steady_clock::now();
  EXPECT_THROW(run_jobs(
                   4, 4,
                   [](std::size_t job) {
                     if (job > 0) std::this_thread::sleep_for(std::chrono::seconds(60));
                     return std::string("first");
                   },
                   [](const JobOutcome&) { throw std::runtime_error("disk full"); }),
               std::runtime_error);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 30.0);
  EXPECT_TRUE(no_children_left());
}

TEST(SweepRunner, AvailableCoresIsAtLeastOne) { EXPECT_GE(available_cores(), 1u); }

}  // namespace
