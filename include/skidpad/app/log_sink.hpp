#pragma once
// Where a run's log rows go as they are made: a sink sees the column names once, then each
// row in order. The run picks its sinks at run time (a CSV file streamed to disk, the
// in-memory RunLog, the online metrics, the figure's decimated data), hence the interface.

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <initializer_list>
#include <mutex>
#include <span>
#include <string>
#include <thread>
#include <vector>

namespace skidpad {

class LogSink {
 public:
  virtual ~LogSink() = default;
  // Before the first row: the column names ("quantity_unit") and at most how many rows come.
  virtual void begin(const std::vector<std::string>& columns, std::size_t max_rows) = 0;
  // One row, values in column order.
  virtual void append(std::span<const double> row) = 0;
};

// Hands every row to each of its sinks, in order.
class LogTee final : public LogSink {
 public:
  LogTee(std::initializer_list<LogSink*> sinks);  // null entries are skipped
  void begin(const std::vector<std::string>& columns, std::size_t max_rows) override;
  void append(std::span<const double> row) override;

 private:
  std::vector<LogSink*> sinks_;
};

// Hands the rows to `target` on a thread of its own, in blocks of rows through a bounded
// set of buffers, so that formatting and writing the log runs beside the simulation (on a
// second core) and memory stays flat. The target sees the same calls in the same order.
// An exception the target throws is rethrown by a later append() or by finish().
class LogThread final : public LogSink {
 public:
  static constexpr std::size_t block_rows = 256, blocks = 4;

  explicit LogThread(LogSink& target) : target_(target) {}
  ~LogThread() override;  // finishes, dropping a pending exception
  LogThread(const LogThread&) = delete;
  LogThread& operator=(const LogThread&) = delete;

  // Calls target.begin() on this thread, then starts the other.
  void begin(const std::vector<std::string>& columns, std::size_t max_rows) override;
  void append(std::span<const double> row) override;
  // Waits until the target has every row. Once; append() may not follow.
  void finish();

 private:
  void hand_over();  // queues the block being filled, then takes a free one
  void drain();      // the thread's loop

  LogSink& target_;
  std::size_t width_ = 0;  // values a row
  std::vector<std::vector<double>> buffers_;
  std::size_t filling_ = 0, rows_ = 0;  // the producer's block and its rows
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::pair<std::size_t, std::size_t>> full_;  // (block, rows), in order
  std::vector<std::size_t> free_;
  bool done_ = false;
  std::exception_ptr error_;
  std::thread thread_;
};

}  // namespace skidpad
