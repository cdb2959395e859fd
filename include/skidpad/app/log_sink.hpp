#pragma once
// Where a run's log rows go as they are made: a sink sees the column names once, then each
// row in order. The run picks its sinks at run time (a CSV file streamed to disk, the
// in-memory RunLog, the online metrics, the figure's decimated data), hence the interface.

#include <cstddef>
#include <initializer_list>
#include <span>
#include <string>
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

}  // namespace skidpad
