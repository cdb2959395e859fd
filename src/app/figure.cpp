#include "skidpad/app/figure.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "skidpad/render/png_io.hpp"

namespace skidpad {
namespace {

std::string quote(const std::string& s) { return "'" + s + "'"; }

int find(const std::vector<std::string>& columns, const std::string& name) {
  const auto it = std::find(columns.begin(), columns.end(), name);
  return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
}

// Eight significant digits: far below a pixel on any axis.
void append_number(std::string& out, double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 8);
  out.append(buf, res.ptr);
}

}  // namespace

FigureData::FigureData(std::filesystem::path file, double duration, int bins)
    : file_(std::move(file)), duration_(duration), bins_(std::max(1, bins)) {
  out_ = std::fopen(file_.c_str(), "wb");
  if (!out_)
    throw std::runtime_error(file_.string() + ": cannot create (" + std::strerror(errno) + ")");
}

FigureData::~FigureData() {
  if (out_) std::fclose(out_);
}

void FigureData::begin(const std::vector<std::string>& columns, std::size_t) {
  curves_.clear();
  panels_.clear();
  auto panel = [&](std::string title, std::string xlabel, std::string ylabel,
                   std::vector<std::pair<std::string, std::string>> curves, bool path = false) {
    Panel p{std::move(title), std::move(xlabel), std::move(ylabel), {}, path};
    for (const auto& [column, name] : curves) {
      const std::string x = path ? (column == "x_m" ? "x_m" : "x_ref_m") : "t_s";
      const std::string y = path ? (column == "x_m" ? "y_m" : "y_ref_m") : column;
      if (find(columns, x) < 0 || find(columns, y) < 0) continue;
      p.curves.push_back(curves_.size());
      curves_.push_back({name, find(columns, x), find(columns, y), path});
    }
    panels_.push_back(std::move(p));
  };
  panel("(a) position and orientation errors", "t [s]", "error [m], [rad]",
        {{"x_err_m", "x~ [m]"}, {"y_err_m", "y~ [m]"}, {"theta_err_rad", "theta~ [rad]"}});
  panel("(b) velocity errors", "t [s]", "error [m/s]",
        {{"vx_err_mps", "v~x lateral"}, {"vy_err_mps", "v~y longitudinal"}});
  if (find(columns, "w1_mps3") >= 0)
    panel("(c) inputs w~", "t [s]", "[m/s^3]", {{"w1_tilde_mps3", "w~1"}, {"w2_tilde_mps3", "w~2"}});
  else
    panel("(c) velocity set-points", "t [s]", "[m/s]",
          {{"v_y_cmd_mps", "v_y cmd"}, {"v_theta_cmd_mps", "v_theta cmd"}});
  panel("(d) paths of M", "x [m]", "y [m]", {{"x_ref_m", "reference"}, {"x_m", "robot"}}, true);
  if (find(columns, "slip_lat_mps") >= 0) {
    std::vector<std::pair<std::string, std::string>> slip{{"slip_lat_mps", "lateral slip of N [m/s]"}};
    for (const char* c : {"slip_ratio_left", "slip_ratio_right"})
      if (find(columns, c) >= 0) slip.emplace_back(c, c);
    panel("(e) slip", "t [s]", "[m/s], [-]", slip);
  }
  if (find(columns, "tau_left_Nm") >= 0)
    panel("(f) wheel torques", "t [s]", "[N m]", {{"tau_left_Nm", "left"}, {"tau_right_Nm", "right"}});
  const char* span_names[4] = {"x_m", "x_ref_m", "y_m", "y_ref_m"};
  for (int i = 0; i < 4; ++i) {
    span_cols_[i] = find(columns, span_names[i]);
    min_[i] = HUGE_VAL, max_[i] = -HUGE_VAL;
  }
  t_ = find(columns, "t_s");
  if (t_ < 0) throw std::invalid_argument("figure: the log has no t_s column");
  bin_.assign(curves_.size(), Keep{});
  kept_x_.assign(curves_.size(), {});
  kept_y_.assign(curves_.size(), {});
  current_ = -1;
  rows_ = 0;
}

void FigureData::keep(std::size_t curve, std::size_t k, double x, double y) {
  Keep& b = bin_[curve];
  const Sample s{k, x, y};
  if (!b.set) {
    std::fill(std::begin(b.s), std::end(b.s), s);
    b.set = true;
    return;
  }
  if (curves_[curve].path) {
    if (x < b.s[0].x) b.s[0] = s;
    if (x > b.s[1].x) b.s[1] = s;
    if (y < b.s[2].y) b.s[2] = s;
    if (y > b.s[3].y) b.s[3] = s;
  } else {
    if (y < b.s[1].y) b.s[1] = s;
    if (y > b.s[2].y) b.s[2] = s;
    b.s[3] = s;
  }
}

void FigureData::append(std::span<const double> row) {
  const double t = row[static_cast<std::size_t>(t_)];
  const long bin = duration_ > 0.0
                       ? std::clamp(static_cast<long>(std::floor(t / duration_ * bins_)), 0L,
                                    static_cast<long>(bins_ - 1))
                       : 0;
  if (bin != current_) {
    write_bin();
    current_ = bin;
  }
  for (std::size_t c = 0; c < curves_.size(); ++c)
    keep(c, rows_, row[static_cast<std::size_t>(curves_[c].x)],
         row[static_cast<std::size_t>(curves_[c].y)]);
  for (int i = 0; i < 4; ++i) {
    if (span_cols_[i] < 0) continue;
    const double v = row[static_cast<std::size_t>(span_cols_[i])];
    min_[i] = std::min(min_[i], v), max_[i] = std::max(max_[i], v);
  }
  ++rows_;
}

void FigureData::write_bin() {
  if (current_ < 0 || curves_.empty() || !bin_[0].set) return;
  for (Keep& b : bin_) {
    std::stable_sort(std::begin(b.s), std::end(b.s),
                     [](const Sample& a, const Sample& c) { return a.k < c.k; });
    b.set = false;
  }
  line_.clear();
  for (int r = 0; r < 4; ++r) {
    for (std::size_t c = 0; c < bin_.size(); ++c) {
      kept_x_[c].push_back(bin_[c].s[r].x);
      kept_y_[c].push_back(bin_[c].s[r].y);
      if (c) line_ += ' ';
      append_number(line_, bin_[c].s[r].x);
      line_ += ' ';
      append_number(line_, bin_[c].s[r].y);
    }
    line_ += '\n';
  }
  if (std::fwrite(line_.data(), 1, line_.size(), out_) != line_.size())
    throw std::runtime_error(file_.string() + ": write failed (" + std::strerror(errno) + ")");
}

void FigureData::close() {
  write_bin();
  current_ = -1;
  const int failed = std::fclose(out_);
  out_ = nullptr;
  if (failed != 0)
    throw std::runtime_error(file_.string() + ": write failed (" + std::strerror(errno) + ")");
}

// Equal axes unless the path is so elongated (a straight line) that they would hide it.
bool FigureData::equal_axes() const {
  auto span = [&](int i) { return max_[i] >= min_[i] ? max_[i] - min_[i] : 0.0; };
  const double sx = std::max(span(0), span(1)), sy = std::max(span(2), span(3));
  return std::min(sx, sy) > 0.25 * std::max(sx, sy);
}

Chart FigureData::chart(const std::string& title) const {
  Chart c;
  c.title = title;
  for (const Panel& p : panels_) {
    skidpad::Panel& out = c.panels.emplace_back();
    out.title = p.title, out.xlabel = p.xlabel, out.ylabel = p.ylabel;
    out.equal_axes = p.path && equal_axes();
    for (const std::size_t k : p.curves) {
      Series& s = out.series.emplace_back();
      s.title = curves_[k].title, s.x = kept_x_[k], s.y = kept_y_[k];
    }
  }
  return c;
}

std::string FigureData::script(const std::string& title, const std::string& dat,
                               const std::string& png) const {
  const bool equal = equal_axes();
  const int rows = static_cast<int>((panels_.size() + 1) / 2);
  std::ostringstream gp;
  gp << "# skidpad figure: edit and run `gnuplot figure.gp` in this directory to restyle.\n"
     << "# " << dat << ": per column of the time axis, four rows of (x, y) pairs, one pair a\n"
     << "# curve, keeping each curve's first, last, least and greatest samples in that column.\n"
     << "set terminal pngcairo size 1400," << 420 * rows << " font 'Sans,10' noenhanced\n"
     << "set output " << quote(png) << "\n"
     << "set grid\nset key outside right top vertical samplen 2\n"
     << "set multiplot layout " << rows << ",2 title " << quote(title) << "\n";
  for (const Panel& p : panels_) {
    gp << "set title " << quote(p.title) << "\nset xlabel " << quote(p.xlabel)
       << "\nset ylabel " << quote(p.ylabel) << "\n"
       << (p.path && equal ? "set size ratio -1\n" : "set size noratio\n") << "plot ";
    for (std::size_t i = 0; i < p.curves.size(); ++i) {
      const std::size_t c = p.curves[i];
      gp << (i ? ", \\\n     " : "") << quote(dat) << " using " << 2 * c + 1 << ":" << 2 * c + 2
         << " with lines lw 1.5 title " << quote(curves_[c].title);
    }
    gp << "\n";
  }
  gp << "unset multiplot\n";
  return gp.str();
}

// libdeflate's level for figures: on figure.png level 2 deflates faster than level 1 (long
// runs of white), and higher levels gain a few percent of size for more time.
constexpr int png_level = 2;

bool write_chart_png(const std::filesystem::path& png, const Chart& chart) {
  const auto font = Font::find_default();
  if (!font) {
    static bool warned = false;
    if (!warned)
      std::cerr << "skidpad: no font for figures (DejaVuSans.ttf of fonts-dejavu-core, or "
                   "$SKIDPAD_FONT): no figure drawn (the data is kept)\n";
    warned = true;
    return false;
  }
  std::vector<unsigned char> bytes;
  draw_chart(chart, Font(*font)).encode_png(bytes, png_level);
  write_file_atomic(png, bytes);
  return true;
}

namespace {

void warn_no_gnuplot() {
  static bool warned = false;
  if (!warned) std::cerr << "skidpad: gnuplot not found: no figure drawn (the data is kept)\n";
  warned = true;
}

}  // namespace

bool run_gnuplot(const std::filesystem::path& dir, const std::string& script) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addchdir_np(&actions, dir.c_str());
  std::string name = "gnuplot", file = script;
  char* argv[] = {name.data(), file.data(), nullptr};
  pid_t pid = -1;
  const int error = posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (error == ENOENT) {
    warn_no_gnuplot();
    return false;
  }
  if (error != 0) {
    std::cerr << "skidpad: cannot start gnuplot (" << std::strerror(error) << ")\n";
    return false;
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::cerr << "skidpad: gnuplot failed on " << (dir / script).string() << "\n";
    return false;
  }
  return true;
}

}  // namespace skidpad
