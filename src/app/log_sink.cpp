#include "skidpad/app/log_sink.hpp"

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

}  // namespace skidpad
