#pragma once
// A run's log: one row per controller sample, columns named "quantity_unit". RunLog keeps
// it in memory (tests, compare, the Python API read columns as arrays); CsvLog streams it to
// a file as the rows are made, in the same bytes as RunLog::write_csv.

#include <cstdio>
#include <filesystem>
#include <initializer_list>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "skidpad/app/log_sink.hpp"

namespace skidpad {

class RunLog final : public LogSink {
 public:
  explicit RunLog(std::vector<std::string> columns = {}) : columns_(std::move(columns)) {}

  // LogSink: begin() replaces the columns and drops the rows.
  void begin(const std::vector<std::string>& columns, std::size_t max_rows) override;
  void append(std::span<const double> row) override;  // row.size() == columns().size()
  void append(std::initializer_list<double> row) { append(std::span(row.begin(), row.size())); }

  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t rows() const { return columns_.empty() ? 0 : values_.size() / columns_.size(); }
  double at(std::size_t row, std::size_t col) const { return values_[row * columns_.size() + col]; }
  std::span<const double> row(std::size_t r) const {
    return {values_.data() + r * columns_.size(), columns_.size()};
  }
  // Every value, row-major: rows() x columns().size() (views without copies, the Python API).
  std::span<const double> values() const { return values_; }
  // Index of a column, or -1 when the log has none of that name.
  int index(const std::string& column) const;
  // The whole column; empty when absent.
  std::vector<double> column(const std::string& name) const;
  // Gives the log's columns and rows to `sink`, as a run would.
  void replay(LogSink& sink) const;

  // CSV with a header; numbers in shortest round-trip form, so equal logs are equal files.
  void write_csv(const std::filesystem::path& file) const;
  // Reads a CSV written by write_csv; throws std::runtime_error naming the file and line.
  static RunLog read_csv(const std::filesystem::path& file);

 private:
  std::vector<std::string> columns_;
  std::vector<double> values_;  // row-major
};

// A log file that cannot be written (disk full, directory gone).
struct LogWriteError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The log streamed to a CSV file: each row formatted as it comes, written in blocks of
// 64 KiB, so memory does not grow with the run. Throws LogWriteError naming the file.
class CsvLog final : public LogSink {
 public:
  explicit CsvLog(std::filesystem::path file);  // creates (truncates) the file
  ~CsvLog() override;
  CsvLog(const CsvLog&) = delete;
  CsvLog& operator=(const CsvLog&) = delete;

  void begin(const std::vector<std::string>& columns, std::size_t max_rows) override;
  void append(std::span<const double> row) override;
  // Writes what is buffered and closes the file; throws LogWriteError on failure.
  void close();

 private:
  void flush();

  std::filesystem::path file_;
  std::FILE* out_ = nullptr;
  std::string buffer_;
};

}  // namespace skidpad
