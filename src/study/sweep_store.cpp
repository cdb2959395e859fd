#include "skidpad/study/sweep_store.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "skidpad/app/scenario_io.hpp"

namespace skidpad {
namespace fs = std::filesystem;
namespace {

const char* const own_files[] = {"sweep.json", "rows.jsonl", "results.csv", "results.json",
                                 "sweep.gp",   "sweep.png",  "slip.gp",     "slip.png",
                                 "basin.gp",   "basin.png"};

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string shortened(const nlohmann::json& j) {
  const std::string s = j.dump();
  return s.size() <= 60 ? s : s.substr(0, 57) + "...";
}

std::string system_error(const std::string& what) {
  return what + " (" + std::strerror(errno) + ")";
}

// The length of rows.jsonl up to its last newline: what a cut-short last line leaves whole.
std::size_t whole_lines_length(const std::string& text) {
  const auto nl = text.rfind('\n');
  return nl == std::string::npos ? 0 : nl + 1;
}

}  // namespace

nlohmann::json read_sweep_args(const fs::path& dir) {
  const fs::path file = dir / "sweep.json";
  if (!fs::exists(file)) return nullptr;
  try {
    return nlohmann::json::parse(slurp(file));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.string() + ": not a sweep's arguments (" + e.what() + ")");
  }
}

std::string args_difference(const nlohmann::json& a, const nlohmann::json& b) {
  std::vector<std::string> fields;
  for (const nlohmann::json* j : {&a, &b})
    for (auto it = j->begin(); j->is_object() && it != j->end(); ++it)
      if (std::find(fields.begin(), fields.end(), it.key()) == fields.end())
        fields.push_back(it.key());
  for (const std::string& f : fields) {
    const nlohmann::json va = a.value(f, nlohmann::json()), vb = b.value(f, nlohmann::json());
    if (va != vb) return f + ": " + shortened(va) + " vs " + shortened(vb);
  }
  return a == b ? "" : "the arguments are not an object";
}

std::vector<SweepRow> read_rows(const fs::path& dir, const std::vector<std::string>& keys) {
  const fs::path file = dir / "rows.jsonl";
  const std::string text = slurp(file);
  std::vector<SweepRow> rows;
  std::istringstream in(text.substr(0, whole_lines_length(text)));
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    try {
      rows.push_back(row_from_json(nlohmann::json::parse(line), keys));
    } catch (const std::exception& e) {
      throw InputError(file.string() + ":" + std::to_string(n) + ": not a sweep row (" + e.what() +
                       ")");
    }
  }
  return rows;
}

SweepStore::SweepStore(fs::path dir, const nlohmann::json& args, std::vector<std::string> keys,
                       bool force)
    : dir_(std::move(dir)), keys_(std::move(keys)) {
  const std::string where = dir_.string();
  bool fresh = true;
  std::error_code ec;
  if (fs::exists(dir_)) {
    if (!fs::is_directory(dir_)) throw InputError(where + ": exists and is not a directory");
    const nlohmann::json stored = read_sweep_args(dir_);
    if (stored.is_null()) {
      if (!fs::is_empty(dir_) && !force)
        throw InputError(where +
                         ": holds files but no sweep (no sweep.json); use --force to "
                         "write a sweep into it, or another --out");
    } else if (stored != args) {
      if (!force)
        throw InputError(where + ": holds a sweep with other arguments (there vs here: " +
                         args_difference(stored, args) +
                         "); use --force to replace it, or another --out");
    } else {
      fresh = false;
    }
  } else if (!fs::create_directories(dir_, ec)) {
    throw SweepWriteError(where + ": cannot create the directory (" + ec.message() + ")");
  }
  const fs::path rows_file = dir_ / "rows.jsonl";
  fd_ = ::open(rows_file.c_str(), O_RDWR | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) throw SweepWriteError(system_error(rows_file.string() + ": cannot open"));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd_);
    throw InputError(where + ": another sweep is running in this directory");
  }
  try {
    if (fresh) {
      if (::ftruncate(fd_, 0) != 0) throw SweepWriteError(system_error(rows_file.string()));
      for (const char* f : own_files)
        if (std::string(f) != "rows.jsonl") fs::remove(dir_ / f, ec);
      write_file("sweep.json", args.dump(2) + "\n");
    } else {
      for (SweepRow& r : read_rows(dir_, keys_)) keep(std::move(r));
      const std::string text = slurp(rows_file);
      if (whole_lines_length(text) != text.size() &&
          ::ftruncate(fd_, static_cast<off_t>(whole_lines_length(text))) != 0)
        throw SweepWriteError(system_error(rows_file.string() + ": cannot drop a cut line"));
    }
  } catch (...) {
    ::close(fd_);
    throw;
  }
}

SweepStore::~SweepStore() { ::close(fd_); }

const SweepRow* SweepStore::find(bool refine, std::size_t group, std::size_t point) const {
  const auto it = index_.find({refine, refine ? group : 0, point});
  return it == index_.end() ? nullptr : &rows_[it->second];
}

void SweepStore::keep(SweepRow row) {
  index_.emplace(std::tuple(row.refine, row.refine ? row.group : 0, row.point), rows_.size());
  rows_.push_back(std::move(row));
}

void SweepStore::append(const SweepRow& row) {
  const nlohmann::ordered_json j = row_json(row, keys_);
  const std::string line = j.dump() + "\n";
  std::size_t done = 0;
  while (done < line.size()) {
    const ssize_t n = ::write(fd_, line.data() + done, line.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0)
      throw SweepWriteError(system_error((dir_ / "rows.jsonl").string() + ": write failed"));
    done += static_cast<std::size_t>(n);
  }
  // Kept as read back, so a resumed sweep holds exactly what an uninterrupted one does.
  keep(row_from_json(nlohmann::json::parse(line), keys_));
}

void SweepStore::write_file(const std::string& name, const std::string& text) const {
  const fs::path file = dir_ / name, tmp = dir_ / ("." + name + ".tmp");
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out.flush()) throw SweepWriteError(tmp.string() + ": write failed");
  }
  std::error_code ec;
  fs::rename(tmp, file, ec);
  if (ec) throw SweepWriteError(file.string() + ": cannot write (" + ec.message() + ")");
}

}  // namespace skidpad
