#include "skidpad/study/sweep_plot.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <set>
#include <sstream>

#include "skidpad/study/sweep_grid.hpp"

namespace skidpad {
namespace {

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

std::string value(const std::optional<double>& x) { return x ? number_text(*x) : "NaN"; }

// Four significant digits, for labels.
std::string short_number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", x);
  return buf;
}

constexpr int filled_circle = 7, open_circle = 6;  // gnuplot point types

// The data of every series as datablocks $s0, $s1, ...: mu, rms_pos, slip_lat, slip_ratio,
// point type.
void datablocks(std::ostream& gp, const std::vector<SweepSeries>& series) {
  for (std::size_t i = 0; i < series.size(); ++i) {
    const SweepSeries& s = series[i];
    gp << "$s" << i << " << EOD\n";
    for (std::size_t k = 0; k < s.mu.size(); ++k)
      gp << number_text(s.mu[k]) << ' ' << value(s.rms_pos[k]) << ' ' << value(s.peak_slip_lat[k])
         << ' ' << value(s.peak_slip_ratio[k]) << ' ' << (s.passes[k] ? filled_circle : open_circle)
         << '\n';
    gp << "EOD\n";
  }
}

// mu_req of the series (once each value) as black vertical lines, labelled.
void mu_req_marks(std::ostream& gp, const std::vector<SweepSeries>& series) {
  std::set<double> seen;
  for (const SweepSeries& s : series) {
    if (!s.mu_req || !seen.insert(*s.mu_req).second) continue;
    const std::string x = number_text(*s.mu_req);
    gp << "set arrow from " << x << ", graph 0 to " << x << ", graph 1 nohead lc 'black' lw 2\n"
       << "set label " << quote("mu_req " + short_number(*s.mu_req)) << " at " << x
       << ", graph 0.04 offset 0.5,0 textcolor 'black'\n";
  }
}

void terminal(std::ostream& gp, const std::string& png, int width, int height) {
  gp << "# skidpad sweep figure: edit and run `gnuplot <this file>` in this directory.\n"
     << "set terminal pngcairo size " << width << "," << height << " font 'Sans,10' noenhanced\n"
     << "set output " << quote(png) << "\n";
}

void header(std::ostream& gp, const std::string& png, int width, int height) {
  terminal(gp, png, width, height);
  gp << "set grid\nset key top right\nset xlabel 'wheel-ground friction mu [-]'\n";
}

// Fill colours of the statuses other than ok (Okabe-Ito), in Status order from lost_tracking.
const char* const basin_colours[] = {"#e69f00", "#cc79a7", "#d55e00", "#555555"};

// The values as given at their cell indices, at most about ten labelled; numbers written
// with more than 6 characters are shown to 4 digits, and then at most about five are
// labelled, so that the labels fit a panel.
std::vector<Tick> index_ticks(const std::vector<std::string>& values) {
  std::vector<std::string> labels;
  bool long_labels = false;
  for (const std::string& v : values) {
    char* end = nullptr;
    const double x = std::strtod(v.c_str(), &end);
    const bool shorten = !v.empty() && *end == '\0' && v.size() > 6;
    labels.push_back(shorten ? short_number(x) : v);
    long_labels = long_labels || labels.back().size() > 4;
  }
  const std::size_t most = long_labels ? 5 : 10;
  const std::size_t every = (values.size() + most - 1) / most;
  std::vector<Tick> t;
  for (std::size_t i = 0; i < values.size(); i += every) t.push_back({static_cast<double>(i), labels[i]});
  return t;
}

// "set xtics ('-1.2' 0, '-0.6' 2, ...)"
std::string tics(const char* axis, const std::vector<std::string>& values) {
  std::string t = std::string("set ") + axis + "tics (";
  bool first = true;
  for (const Tick& k : index_ticks(values)) {
    t += (first ? "" : ", ") + quote(k.label) + " " + std::to_string(static_cast<std::size_t>(k.at));
    first = false;
  }
  return t + ")\n";
}

void plot(std::ostream& gp, const std::vector<SweepSeries>& series, int column) {
  gp << "plot ";
  for (std::size_t i = 0; i < series.size(); ++i)
    gp << (i ? ", \\\n     " : "") << "$s" << i << " using 1:" << column
       << ":5 with linespoints lw 1.5 pt variable ps 0.8 lc " << i + 1 << " title "
       << quote(series[i].title);
  gp << "\n";
}

// Against friction: one series a group, points filled where the run passes, mu_req marked.
Panel friction_panel(const std::vector<SweepSeries>& series,
                     std::vector<std::optional<double>> SweepSeries::*values, std::string title,
                     std::string ylabel) {
  Panel p;
  p.title = std::move(title), p.xlabel = "wheel-ground friction mu [-]", p.ylabel = std::move(ylabel);
  p.key_inside = true;
  std::set<double> seen;
  for (const SweepSeries& g : series) {
    Series& s = p.series.emplace_back();
    s.title = g.title;
    s.x = g.mu;
    for (std::size_t k = 0; k < g.mu.size(); ++k) {
      const std::optional<double>& v = (g.*values)[k];
      s.y.push_back(v ? *v : NAN);
      s.hollow.push_back(!g.passes[k]);
    }
    if (g.mu_req && seen.insert(*g.mu_req).second)
      p.rules.push_back({true, *g.mu_req, "mu_req " + short_number(*g.mu_req), {0, 0, 0}, 2.0});
  }
  return p;
}

}  // namespace

Chart sweep_figure_chart(const std::vector<SweepSeries>& series, double tol) {
  Chart c;
  c.columns = 1, c.panel_width = 1000, c.panel_height = 624;
  Panel p = friction_panel(series, &SweepSeries::rms_pos,
                           "tracking error after settling against friction (open points: run not ok)",
                           "RMS position error of M [m]");
  p.log_y = true;
  for (std::size_t i = 0; i < series.size(); ++i) {
    if (!series[i].mu_star) continue;
    Rule r{true, *series[i].mu_star, "mu* " + short_number(*series[i].mu_star),
           line_colour(i), 1.5, true, 0.96 - 0.05 * static_cast<double>(i % 10)};
    p.rules.push_back(r);
  }
  p.rules.push_back({false, tol, "tol " + number_text(tol) + " m", {102, 102, 102}, 1.0, true, 0.01});
  c.panels.push_back(std::move(p));
  return c;
}

Chart slip_figure_chart(const std::vector<SweepSeries>& series) {
  Chart c;
  c.title = "peak slip against friction";
  c.columns = 2, c.panel_width = 700, c.panel_height = 524;
  c.panels.push_back(friction_panel(series, &SweepSeries::peak_slip_lat, "lateral slip of N",
                                    "peak |v_x| [m/s]"));
  c.panels.push_back(friction_panel(series, &SweepSeries::peak_slip_ratio, "wheel slip ratio",
                                    "peak |slip ratio| [-]"));
  return c;
}

Chart basin_figure_chart(const Basin& basin) {
  double t_max = 0.0;  // the colour bar spans the slowest convergence
  for (const BasinPanel& p : basin.panels)
    for (const BasinCell& c : p.cells)
      if (c.status == Status::ok && c.convergence_time) t_max = std::max(t_max, *c.convergence_time);
  if (t_max <= 0.0) t_max = 1.0;
  const Rgb fast{199, 233, 192}, slow{0, 68, 27};  // '#c7e9c0' to '#00441b'
  Chart c;
  c.title = "basin of attraction: a cell per start, green converges (darker: later), other "
            "colours say why not";
  c.columns = static_cast<int>(basin.columns), c.panel_width = 560, c.panel_height = 420;
  for (const BasinPanel& bp : basin.panels) {
    Panel& p = c.panels.emplace_back();
    p.title = bp.title(), p.xlabel = basin.x.key, p.ylabel = basin.y.key;
    p.x_range = {-0.5, static_cast<double>(basin.x.values.size()) - 0.5};
    p.y_range = {-0.5, static_cast<double>(basin.y.values.size()) - 0.5};
    p.x_ticks = index_ticks(basin.x.values), p.y_ticks = index_ticks(basin.y.values);
    for (const BasinCell& cell : bp.cells) {
      const Rgb colour =
          cell.status == Status::ok
              ? mix(fast, slow, std::clamp(cell.convergence_time.value_or(0.0) / t_max, 0.0, 1.0))
              : rgb_from_hex(basin_colours[static_cast<int>(cell.status) - 1]);
      const double x = static_cast<double>(cell.x), y = static_cast<double>(cell.y);
      p.cells.push_back({x - 0.5, y - 0.5, x + 0.5, y + 0.5, colour});
    }
    p.swatches.emplace_back("ok", rgb_from_hex("#41ab5d"));
    for (int st = 0; st < 4; ++st)
      p.swatches.emplace_back(status_name(static_cast<Status>(st + 1)), rgb_from_hex(basin_colours[st]));
    p.colour_bar = ColourBar{0.0, t_max, fast, slow, "convergence time [s]"};
  }
  return c;
}

std::string sweep_figure_script(const std::vector<SweepSeries>& series, double tol,
                                const std::string& png) {
  std::ostringstream gp;
  header(gp, png, 1000, 650);
  datablocks(gp, series);
  gp << "set title 'tracking error after settling against friction (open points: run not ok)'\n"
     << "set ylabel 'RMS position error of M [m]'\nset logscale y\n";
  mu_req_marks(gp, series);
  for (std::size_t i = 0; i < series.size(); ++i) {
    if (!series[i].mu_star) continue;
    const std::string x = number_text(*series[i].mu_star);
    gp << "set arrow from " << x << ", graph 0 to " << x << ", graph 1 nohead dt 2 lw 1.5 lc "
       << i + 1 << "\n"
       << "set label " << quote("mu* " + short_number(*series[i].mu_star)) << " at " << x
       << ", graph " << number_text(0.96 - 0.05 * static_cast<double>(i % 10))
       << " offset 0.5,0 textcolor lt " << i + 1 << "\n";
  }
  gp << "set arrow from graph 0, first " << number_text(tol) << " to graph 1, first "
     << number_text(tol) << " nohead dt 3 lc 'gray40'\n"
     << "set label " << quote("tol " + number_text(tol) + " m") << " at graph 0.01, first "
     << number_text(tol) << " offset 0,0.6 textcolor 'gray40'\n";
  plot(gp, series, 2);
  return gp.str();
}

std::string slip_figure_script(const std::vector<SweepSeries>& series, const std::string& png) {
  std::ostringstream gp;
  header(gp, png, 1400, 550);
  datablocks(gp, series);
  gp << "set multiplot layout 1,2 title 'peak slip against friction'\n"
     << "set title 'lateral slip of N'\nset ylabel 'peak |v_x| [m/s]'\n";
  mu_req_marks(gp, series);
  plot(gp, series, 3);
  gp << "set title 'wheel slip ratio'\nset ylabel 'peak |slip ratio| [-]'\n";
  plot(gp, series, 4);
  gp << "unset multiplot\n";
  return gp.str();
}

std::string basin_figure_script(const Basin& basin, const std::string& png) {
  const std::size_t rows = (basin.panels.size() + basin.columns - 1) / basin.columns;
  double t_max = 0.0;  // the colour box spans the slowest convergence
  for (const BasinPanel& p : basin.panels)
    for (const BasinCell& c : p.cells)
      if (c.status == Status::ok && c.convergence_time)
        t_max = std::max(t_max, *c.convergence_time);
  std::ostringstream gp;
  // In pixels: panels of about 330 x 300 with their labels and colour boxes around them.
  const int columns = static_cast<int>(basin.columns), width = 70 + 470 * columns - 10,
            height = 150 + 390 * static_cast<int>(rows);
  const auto screen = [](int px, int of) { return number_text(static_cast<double>(px) / of); };
  terminal(gp, png, width, height);
  // Per panel: $ok<i> holds x, y, convergence time; $not<i> x, y, colour.
  for (std::size_t i = 0; i < basin.panels.size(); ++i) {
    std::ostringstream ok, other;
    for (const BasinCell& c : basin.panels[i].cells) {
      if (c.status == Status::ok)
        ok << c.x << ' ' << c.y << ' ' << value(c.convergence_time) << '\n';
      else
        other << c.x << ' ' << c.y << ' '
              << std::stoul(basin_colours[static_cast<int>(c.status) - 1] + 1, nullptr, 16)
              << '\n';
    }
    gp << "$ok" << i << " << EOD\n" << ok.str() << "EOD\n"
       << "$not" << i << " << EOD\n" << other.str() << "EOD\n";
  }
  // Room below the panels for one key, drawn by the first panel.
  gp << "set multiplot layout " << rows << "," << basin.columns << " margins "
     << screen(70, width) << "," << screen(width - 130, width) << "," << screen(110, height) << ","
     << screen(height - 80, height) << " spacing " << screen(150, width) << ","
     << screen(90, height) << " title "
     << quote("basin of attraction: a cell per start, green converges (darker: later), "
              "other colours say why not")
     << "\n"
     << "set xlabel " << quote(basin.x.key) << "\nset ylabel " << quote(basin.y.key) << "\n"
     << tics("x", basin.x.values) << tics("y", basin.y.values)
     << "set xrange [-0.5:" << basin.x.values.size() - 0.5 << "]\n"
     << "set yrange [-0.5:" << basin.y.values.size() - 0.5 << "]\n"
     << "set style fill solid 1.0 noborder\n"
     << "set palette defined (0 '#c7e9c0', 1 '#00441b')\n"
     << "set cbrange [0:" << number_text(t_max > 0.0 ? t_max : 1.0) << "]\n"
     << "set cblabel 'convergence time [s]'\n"
     << "set key at screen 0.5, screen 0.01 center bottom horizontal maxcols 5 width 2 samplen 1\n";
  for (std::size_t i = 0; i < basin.panels.size(); ++i) {
    const BasinPanel& p = basin.panels[i];
    gp << "set title " << quote(p.title()) << "\nplot ";
    const bool any_ok = p.converging() > 0, any_other = p.converging() < p.cells.size();
    if (any_ok)
      gp << "$ok" << i << " using 1:2:(0.5):(0.5):3 with boxxy fc palette notitle, \\\n     ";
    if (any_other)
      gp << "$not" << i
         << " using 1:2:(0.5):(0.5):3 with boxxy fc rgb variable notitle, \\\n     ";
    gp << "keyentry with boxes fc rgb '#41ab5d' title 'ok'";
    for (int s = 0; s < 4; ++s)
      gp << ", \\\n     keyentry with boxes fc rgb '" << basin_colours[s] << "' title "
         << quote(status_name(static_cast<Status>(s + 1)));
    gp << "\n";
    if (i == 0) gp << "unset key\n";
  }
  gp << "unset multiplot\n";
  return gp.str();
}

}  // namespace skidpad
