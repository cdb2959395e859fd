#pragma once
// The paper's figure for one run, from decimated data kept while the run goes: drawn by
// skidpad (plot/) as figure.png, and written as figure.dat with figure.gp for gnuplot.

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "skidpad/app/log_sink.hpp"
#include "skidpad/plot/chart.hpp"

namespace skidpad {

// The figure's data (figure.dat), a LogSink: the run's time is cut into `bins` equal
// columns (at least one per pixel column of a panel), and each column keeps, for each curve,
// the samples at its first and last time and at its minimum and maximum (for the path
// panel: at x's and y's minimum and maximum), written in time order as four rows as soon as
// the column is complete, and kept for chart(). A line through them covers the same pixels
// as one through every sample (chattering panels look the same) at a size that does not
// grow with the run.
// Panels: (a) position and orientation errors, (b) lateral and longitudinal velocity
// errors, (c) the inputs, (d) the paths in the (x, y) plane, and where the log has them
// (e) slip and (f) wheel torques. Throws std::runtime_error naming the file on a failed write.
class FigureData final : public LogSink {
 public:
  static constexpr int default_bins = 700;  // a panel is 700 px wide in figure.png

  FigureData(std::filesystem::path file, double duration, int bins = default_bins);
  ~FigureData() override;
  FigureData(const FigureData&) = delete;
  FigureData& operator=(const FigureData&) = delete;

  void begin(const std::vector<std::string>& columns, std::size_t max_rows) override;
  void append(std::span<const double> row) override;
  // Writes the last column and closes the file.
  void close();

  // The figure from the columns written so far (all of them after close()).
  Chart chart(const std::string& title) const;
  // The gnuplot script that draws `png` from the data file `dat` (paths as written in the
  // script), the same panels as chart() in gnuplot's look.
  std::string script(const std::string& title, const std::string& dat,
                     const std::string& png) const;

 private:
  struct Curve {
    std::string title;
    int x = -1, y = -1;  // log columns
    bool path = false;   // a curve in the (x, y) plane, not against time
  };
  struct Panel {
    std::string title, xlabel, ylabel;
    std::vector<std::size_t> curves;  // into curves_
    bool path = false;
  };
  struct Sample {
    std::size_t k;  // row number
    double x, y;
  };
  // Per curve and bin, four samples: against time the first, the minimum, the maximum and
  // the last; on the path those at the minimum and maximum of x and of y.
  struct Keep {
    Sample s[4];
    bool set = false;
  };

  void keep(std::size_t curve, std::size_t k, double x, double y);
  void write_bin();
  bool equal_axes() const;  // for the path panel

  std::filesystem::path file_;
  double duration_;
  int bins_;
  std::FILE* out_ = nullptr;
  std::vector<Curve> curves_;
  std::vector<Panel> panels_;
  int t_ = -1;              // the time column
  std::vector<Keep> bin_;  // the current bin, per curve
  std::vector<std::vector<double>> kept_x_, kept_y_;  // per curve, the samples written
  long current_ = -1;      // its index
  std::size_t rows_ = 0;   // rows seen
  double min_[4] = {}, max_[4] = {};  // of x_m, x_ref_m, y_m, y_ref_m
  int span_cols_[4] = {-1, -1, -1, -1};
  std::string line_;
};

// Draws `chart` into the PNG file `png` (written under a temporary name and renamed). False,
// with a line on stderr once a process, when there is no font (Font::find_default): the
// figure is optional, the run's data is not. Throws std::runtime_error on a failed write.
bool write_chart_png(const std::filesystem::path& png, const Chart& chart);

// Runs gnuplot on `script` in `dir` (its working directory) and waits for it. False, with a
// line on stderr (once a process for a missing gnuplot), when gnuplot is missing or fails.
bool run_gnuplot(const std::filesystem::path& dir, const std::string& script);

}  // namespace skidpad
