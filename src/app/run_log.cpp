#include "skidpad/app/run_log.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>
#include <sstream>

namespace skidpad {
namespace {

constexpr std::size_t block = 64 * 1024;  // CsvLog's write size [bytes]

// One CSV line: the values in shortest round-trip form, comma separated, '\n' at the end.
void append_line(std::string& out, std::span<const double> row) {
  char buf[32];
  for (std::size_t c = 0; c < row.size(); ++c) {
    if (c) out += ',';
    const auto res = std::to_chars(buf, buf + sizeof buf, row[c]);
    out.append(buf, res.ptr);
  }
  out += '\n';
}

}  // namespace

void RunLog::begin(const std::vector<std::string>& columns, std::size_t max_rows) {
  columns_ = columns;
  values_.clear();
  values_.reserve(max_rows * columns_.size());
}

void RunLog::append(std::span<const double> row) {
  if (row.size() != columns_.size())
    throw std::logic_error("RunLog::append: row has " + std::to_string(row.size()) +
                           " values for " + std::to_string(columns_.size()) + " columns");
  values_.insert(values_.end(), row.begin(), row.end());
}

int RunLog::index(const std::string& column) const {
  const auto it = std::find(columns_.begin(), columns_.end(), column);
  return it == columns_.end() ? -1 : static_cast<int>(it - columns_.begin());
}

std::vector<double> RunLog::column(const std::string& name) const {
  const int c = index(name);
  std::vector<double> out;
  if (c < 0) return out;
  out.reserve(rows());
  for (std::size_t r = 0; r < rows(); ++r) out.push_back(at(r, static_cast<std::size_t>(c)));
  return out;
}

void RunLog::replay(LogSink& sink) const {
  sink.begin(columns_, rows());
  for (std::size_t r = 0; r < rows(); ++r) sink.append(row(r));
}

void RunLog::write_csv(const std::filesystem::path& file) const {
  CsvLog csv(file);
  replay(csv);
  csv.close();
}

RunLog RunLog::read_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot open");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> columns;
  std::istringstream header(line);
  for (std::string name; std::getline(header, name, ',');) columns.push_back(name);
  RunLog log(columns);
  std::vector<double> row;
  for (std::size_t n = 2; std::getline(in, line); ++n) {
    row.clear();
    const char* p = line.data();
    const char* end = p + line.size();
    while (p < end) {
      double v;
      const auto res = std::from_chars(p, end, v);
      if (res.ec != std::errc()) break;
      row.push_back(v);
      p = res.ptr;
      if (p < end && *p == ',') ++p;
    }
    if (row.size() != columns.size())
      throw std::runtime_error(file.string() + ": line " + std::to_string(n) + ": expected " +
                               std::to_string(columns.size()) + " numbers");
    log.append(row);
  }
  return log;
}

CsvLog::CsvLog(std::filesystem::path file) : file_(std::move(file)) {
  out_ = std::fopen(file_.c_str(), "wb");
  if (!out_)
    throw LogWriteError(file_.string() + ": cannot create (" + std::strerror(errno) + ")");
  buffer_.reserve(2 * block);
}

CsvLog::~CsvLog() {
  if (out_) std::fclose(out_);
}

void CsvLog::begin(const std::vector<std::string>& columns, std::size_t) {
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (c) buffer_ += ',';
    buffer_ += columns[c];
  }
  buffer_ += '\n';
}

void CsvLog::append(std::span<const double> row) {
  append_line(buffer_, row);
  if (buffer_.size() >= block) flush();
}

void CsvLog::flush() {
  if (!out_) throw std::logic_error("CsvLog: write after close");
  if (std::fwrite(buffer_.data(), 1, buffer_.size(), out_) != buffer_.size())
    throw LogWriteError(file_.string() + ": write failed (" + std::strerror(errno) + ")");
  buffer_.clear();
}

void CsvLog::close() {
  flush();
  const int failed = std::fclose(out_);
  out_ = nullptr;
  if (failed != 0)
    throw LogWriteError(file_.string() + ": write failed (" + std::strerror(errno) + ")");
}

}  // namespace skidpad
