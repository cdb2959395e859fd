// Where rows go: LogTee hands them to each sink; LogThread hands them to its target on a
// thread of its own, the same rows in the same order, and passes on what the target throws.
#include "skidpad/app/log_sink.hpp"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

namespace skidpad {
namespace {

struct Recorded final : LogSink {
  std::vector<std::string> columns;
  std::size_t max_rows = 0;
  std::vector<std::vector<double>> rows;
  long throw_at = -1;  // the row whose append throws, or -1
  void begin(const std::vector<std::string>& c, std::size_t m) override { columns = c, max_rows = m; }
  void append(std::span<const double> row) override {
    if (static_cast<long>(rows.size()) == throw_at) throw std::runtime_error("disk full");
    rows.emplace_back(row.begin(), row.end());
  }
};

std::vector<double> row(std::size_t k, std::size_t width) {
  std::vector<double> r(width);
  for (std::size_t c = 0; c < width; ++c) r[c] = static_cast<double>(k * 1000 + c) + 0.25;
  return r;
}

TEST(LogTee, EverySinkSeesEveryRow) {
  Recorded a, b;
  LogTee tee{&a, nullptr, &b};
  tee.begin({"t_s", "x_m"}, 2);
  tee.append(row(0, 2));
  tee.append(row(1, 2));
  EXPECT_EQ(a.rows, b.rows);
  EXPECT_EQ(a.rows.size(), 2u);
  EXPECT_EQ(b.columns, (std::vector<std::string>{"t_s", "x_m"}));
}

// A property test: any number of rows (none, within a block, across many blocks) arrives
// whole and in order.
TEST(LogThread, TheTargetSeesTheSameRowsInOrder) {
  std::mt19937 rng(3);
  std::uniform_int_distribution<std::size_t> count(0, 5 * LogThread::block_rows * LogThread::blocks);
  for (int trial = 0; trial < 20; ++trial) {
    const std::size_t n = trial < 3 ? std::size_t(trial) * LogThread::block_rows : count(rng);
    Recorded target;
    {
      LogThread log(target);
      log.begin({"t_s", "a", "b"}, n);
      for (std::size_t k = 0; k < n; ++k) log.append(row(k, 3));
      log.finish();
    }
    ASSERT_EQ(target.max_rows, n);
    ASSERT_EQ(target.rows.size(), n) << "trial " << trial;
    for (std::size_t k = 0; k < n; ++k) ASSERT_EQ(target.rows[k], row(k, 3)) << k;
  }
}

TEST(LogThread, WhatTheTargetThrowsReachesTheRun) {
  for (const long at : {0L, 100L, long(LogThread::block_rows), 3000L}) {
    Recorded target;
    target.throw_at = at;
    LogThread log(target);
    log.begin({"t_s"}, 5000);
    bool thrown = false;
    try {
      for (std::size_t k = 0; k < 5000; ++k) log.append(row(k, 1));
      log.finish();
    } catch (const std::runtime_error& e) {
      thrown = true;
      EXPECT_STREQ(e.what(), "disk full");
    }
    EXPECT_TRUE(thrown) << "at " << at;
    EXPECT_EQ(target.rows.size(), static_cast<std::size_t>(at));  // nothing after the failure
  }
}

TEST(LogThread, EndsWithoutFinishOrRows) {
  Recorded target;
  { LogThread unused(target); }  // never begun
  {
    LogThread log(target);
    log.begin({"t_s"}, 10);
    log.append(row(0, 1));
  }  // not finished: the destructor waits for the row
  EXPECT_EQ(target.rows.size(), 1u);
}

}  // namespace
}  // namespace skidpad
