#pragma once
// A sweep's directory, which makes a sweep resumable:
//   sweep.json   the sweep's arguments, canonical (written first, compared on every start)
//   rows.jsonl   one finished run a line, appended and flushed as each run ends
//   results.csv, results.json, sweep.gp, sweep.png, slip.gp, slip.png, basin.gp, basin.png
//                the final files
// Opening a directory that holds the same sweep resumes it; one holding another sweep, or
// other files, is refused unless `force`, and then only the sweep's own files are replaced.

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "skidpad/study/sweep_row.hpp"

namespace skidpad {

// A sweep's file could not be written (the CLI exits with 4).
struct SweepWriteError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The arguments stored in `dir`/sweep.json, or null when there are none. Throws InputError
// when the file is not JSON.
nlohmann::json read_sweep_args(const std::filesystem::path& dir);

// The first top-level field in which `a` and `b` differ, as "field: <a> vs <b>" (values
// shortened), or "" when they are equal.
std::string args_difference(const nlohmann::json& a, const nlohmann::json& b);

// Finished rows of `dir`/rows.jsonl; keys name the rows' varied values. A last line cut
// short (a killed sweep) is dropped; any other bad line throws InputError.
std::vector<SweepRow> read_rows(const std::filesystem::path& dir,
                                const std::vector<std::string>& keys);

class SweepStore {
 public:
  // Opens or creates `dir` for the sweep `args` and holds an exclusive lock on it while
  // open. Throws InputError for a refused directory or one another sweep holds, and
  // SweepWriteError when it cannot be written.
  SweepStore(std::filesystem::path dir, const nlohmann::json& args, std::vector<std::string> keys,
             bool force);
  ~SweepStore();
  SweepStore(const SweepStore&) = delete;
  SweepStore& operator=(const SweepStore&) = delete;

  // Rows finished before (read when opened) and since, in the order they finished.
  const std::vector<SweepRow>& rows() const { return rows_; }
  const SweepRow* find(bool refine, std::size_t group, std::size_t point) const;
  // Appends the row to rows.jsonl with one write and keeps it. Throws SweepWriteError.
  void append(const SweepRow& row);
  // Writes `name` in the directory whole or not at all (a temporary file, then rename).
  void write_file(const std::string& name, const std::string& text) const;

 private:
  std::filesystem::path dir_;
  std::vector<std::string> keys_;
  int fd_ = -1;  // rows.jsonl, locked
  std::vector<SweepRow> rows_;
  // (refine, group or 0 for a grid row, point) -> index in rows_
  std::map<std::tuple<bool, std::size_t, std::size_t>, std::size_t> index_;

  void keep(SweepRow row);
};

}  // namespace skidpad
