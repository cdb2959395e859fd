#pragma once
// A run's files: log.csv, metrics.json, figure.dat, figure.gp and figure.png in one directory.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "skidpad/app/figure.hpp"
#include "skidpad/app/metrics.hpp"
#include "skidpad/app/run.hpp"

namespace skidpad {

// Where a run came from: enough to load its scenario again (render-frames).
struct RunSource {
  std::filesystem::path scenario;       // the scenario file, absolute
  std::vector<std::string> overrides;   // the --set overrides, in order
};

// run.json in `dir`: the source. read_source throws std::runtime_error naming the file.
void write_source(const std::filesystem::path& dir, const RunSource& source);
RunSource read_source(const std::filesystem::path& dir);

// The run's files written as the run goes, a LogSink: log.csv streamed, the metrics
// computed online and the figure's decimated data; finish() adds metrics.json and figure.gp
// and draws figure.png. Memory does not grow with the run beyond MetricsAccumulator's bound.
// Throws LogWriteError / std::runtime_error naming the file that cannot be written.
class RunWriter final : public LogSink {
 public:
  RunWriter(const std::filesystem::path& dir, const Scenario& scenario, bool figure = true);
  void begin(const std::vector<std::string>& columns, std::size_t max_rows) override;
  void append(std::span<const double> row) override;
  // Closes the files, writes metrics.json and the figure; returns the metrics written.
  Metrics finish(const RunOutcome& run);

 private:
  std::filesystem::path dir_;
  const Scenario& scenario_;
  CsvLog csv_;
  MetricsAccumulator metrics_;
  std::optional<FigureData> figure_;
};

// Writes the files of a run held in memory into `dir` (which exists); returns the metrics.
Metrics write_run(const std::filesystem::path& dir, const RunResult& run, const Scenario& scenario,
                  bool figure = true);

}  // namespace skidpad
