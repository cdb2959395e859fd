#include "skidpad/study/sweep_plot.hpp"

#include <cstdio>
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

void header(std::ostream& gp, const std::string& png, int width, int height) {
  gp << "# skidpad sweep figure: edit and run `gnuplot <this file>` in this directory.\n"
     << "set terminal pngcairo size " << width << "," << height << " font 'Sans,10' noenhanced\n"
     << "set output " << quote(png) << "\n"
     << "set grid\nset key top right\nset xlabel 'wheel-ground friction mu [-]'\n";
}

void plot(std::ostream& gp, const std::vector<SweepSeries>& series, int column) {
  gp << "plot ";
  for (std::size_t i = 0; i < series.size(); ++i)
    gp << (i ? ", \\\n     " : "") << "$s" << i << " using 1:" << column
       << ":5 with linespoints lw 1.5 pt variable ps 0.8 lc " << i + 1 << " title "
       << quote(series[i].title);
  gp << "\n";
}

}  // namespace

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

}  // namespace skidpad
