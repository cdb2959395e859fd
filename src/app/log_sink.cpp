#include "skidpad/app/log_sink.hpp"

#include <algorithm>
#include <utility>

namespace skidpad {

LogTee::LogTee(std::initializer_list<LogSink*> sinks) {
  for (LogSink* s : sinks)
    if (s) sinks_.push_back(s);
}

void LogTee::begin(const std::vector<std::string>& columns, std::size_t max_rows) {
  for (LogSink* s : sinks_) s->begin(columns, max_rows);
}

void LogTee::append(std::span<const double> row) {
  for (LogSink* s : sinks_) s->append(row);
}

LogThread::~LogThread() {
  try {
    finish();
  } catch (...) {  // the caller did not finish(): nobody is left to hear of it
  }
}

void LogThread::begin(const std::vector<std::string>& columns, std::size_t max_rows) {
  target_.begin(columns, max_rows);
  width_ = columns.size();
  buffers_.assign(blocks, std::vector<double>(block_rows * width_));
  for (std::size_t b = 1; b < blocks; ++b) free_.push_back(b);
  filling_ = 0, rows_ = 0;
  thread_ = std::thread([this] { drain(); });
}

void LogThread::append(std::span<const double> row) {
  std::copy_n(row.begin(), std::min(row.size(), width_), buffers_[filling_].begin() + rows_ * width_);
  if (++rows_ == block_rows) hand_over();
}

void LogThread::hand_over() {
  std::unique_lock lock(mutex_);
  if (error_) std::rethrow_exception(error_);
  full_.emplace_back(filling_, rows_);
  changed_.notify_all();
  changed_.wait(lock, [&] { return !free_.empty(); });
  filling_ = free_.back();
  free_.pop_back();
  rows_ = 0;
}

void LogThread::drain() {
  for (;;) {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return !full_.empty() || done_; });
    if (full_.empty()) return;  // done, and every block written
    const auto [block, rows] = full_.front();
    full_.pop_front();
    const bool failed = error_ != nullptr;
    lock.unlock();
    try {
      const std::vector<double>& b = buffers_[block];
      for (std::size_t r = 0; r < rows && !failed; ++r)
        target_.append(std::span(b).subspan(r * width_, width_));
    } catch (...) {
      lock.lock();
      error_ = std::current_exception();
      lock.unlock();
    }
    lock.lock();
    free_.push_back(block);
    changed_.notify_all();
  }
}

void LogThread::finish() {
  if (!thread_.joinable()) return;
  {
    std::unique_lock lock(mutex_);
    if (rows_ > 0) full_.emplace_back(filling_, rows_);
    rows_ = 0;
    done_ = true;
    changed_.notify_all();
  }
  thread_.join();
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

}  // namespace skidpad
