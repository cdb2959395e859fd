#include "skidpad/study/compare.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iterator>
#include <optional>
#include <sstream>

#include "skidpad/app/figure.hpp"
#include "skidpad/app/number_text.hpp"
#include "skidpad/app/output_dir.hpp"
#include "skidpad/app/run.hpp"
#include "skidpad/app/run_output.hpp"
#include "skidpad/app/scenario_io.hpp"

namespace skidpad {
namespace {

namespace fs = std::filesystem;

std::optional<double> plant_metric(const Metrics& m, const char* name) {
  const auto it = m.plant.find(name);
  return it == m.plant.end() ? std::nullopt : std::optional<double>(it->second);
}

std::string three_digits(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

// One figure of a row, as a table column shows it.
struct Column {
  const char* csv;    // CSV header, "quantity_unit"
  std::string md;     // markdown header, with the unit the table prints in
  double md_scale;    // table value = scale * value
  bool in_md;         // the whole-run variants are left to the CSV
  std::function<std::optional<double>(const CompareRow&)> value;
};

const std::vector<Column>& columns() {
  static const std::vector<Column> c = {
      {"rms_pos_settled_m", "RMS pos. error [mm]", 1e3, true,
       [](const CompareRow& r) { return std::optional(r.metrics.position.rms_settled); }},
      {"max_pos_settled_m", "max pos. error [mm]", 1e3, true,
       [](const CompareRow& r) { return std::optional(r.metrics.position.max_settled); }},
      {"max_theta_settled_rad", "max abs(theta~) [mrad]", 1e3, true,
       [](const CompareRow& r) {
         return std::optional(r.metrics.errors.at("theta_err_rad").max_settled);
       }},
      {"convergence_time_s", "convergence [s]", 1.0, true,
       [](const CompareRow& r) { return r.metrics.convergence_time; }},
      {"w_tilde_tv_rate_settled_mps4", "TV(w~) [m/s^3 per s]", 1.0, true,
       [](const CompareRow& r) {
         return r.has_w_tilde ? std::optional(r.metrics.w1_tv_rate_settled +
                                              r.metrics.w2_tv_rate_settled)
                              : std::nullopt;
       }},
      {"w_tilde_hf_power_settled_m2ps6",
       "w~ power > " + three_digits(hf_cutoff) + " Hz [(m/s^3)^2]", 1.0, true,
       [](const CompareRow& r) {
         return r.has_w_tilde ? std::optional(r.metrics.w_hf_power_settled) : std::nullopt;
       }},
      {"torque_tv_rate_settled_Nmps", "TV(torque) [N m per s]", 1.0, true,
       [](const CompareRow& r) { return plant_metric(r.metrics, "torque_tv_rate_settled_Nmps"); }},
      {"torque_hf_power_settled_N2m2",
       "torque power > " + three_digits(hf_cutoff) + " Hz [(N m)^2]", 1.0, true,
       [](const CompareRow& r) { return plant_metric(r.metrics, "torque_hf_power_settled_N2m2"); }},
      {"energy_J", "energy [J]", 1.0, true,
       [](const CompareRow& r) { return plant_metric(r.metrics, "energy_J"); }},
      {"rms_pos_m", "", 1.0, false,
       [](const CompareRow& r) { return std::optional(r.metrics.position.rms); }},
      {"w_tilde_tv_rate_mps4", "", 1.0, false,
       [](const CompareRow& r) {
         return r.has_w_tilde ? std::optional(r.metrics.w1_tv_rate + r.metrics.w2_tv_rate)
                              : std::nullopt;
       }},
      {"w_tilde_hf_power_m2ps6", "", 1.0, false,
       [](const CompareRow& r) {
         return r.has_w_tilde ? std::optional(r.metrics.w_hf_power) : std::nullopt;
       }},
      {"torque_tv_rate_Nmps", "", 1.0, false,
       [](const CompareRow& r) { return plant_metric(r.metrics, "torque_tv_rate_Nmps"); }},
      {"torque_hf_power_N2m2", "", 1.0, false,
       [](const CompareRow& r) { return plant_metric(r.metrics, "torque_hf_power_N2m2"); }},
      {"peak_slip_lat_mps", "", 1.0, false,
       [](const CompareRow& r) { return plant_metric(r.metrics, "peak_slip_lat_mps"); }},
  };
  return c;
}

std::string plant_name(const Scenario& s) {
  return s.simulation.plant == PlantKind::paper ? "paper" : "MuJoCo";
}

std::string quote(const std::string& s) { return "'" + s + "'"; }

// Throws InputError unless every name is a known controller type, given once.
void check_controllers(const std::vector<std::string>& names) {
  std::string known;
  for (const char* t : controller_types) known += (known.empty() ? "" : ", ") + std::string(t);
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (std::find(controller_types.begin(), controller_types.end(), names[i]) ==
        controller_types.end())
      throw InputError("--controllers: unknown controller '" + names[i] + "' (known: " + known +
                       ")");
    if (std::find(names.begin(), names.begin() + static_cast<std::ptrdiff_t>(i), names[i]) !=
        names.begin() + static_cast<std::ptrdiff_t>(i))
      throw InputError("--controllers: '" + names[i] + "' given twice");
  }
}

void write_file(const fs::path& file, const std::string& text) {
  std::ofstream out(file);
  out << text;
  if (!out.flush()) throw CompareWriteError(file.string() + ": write failed");
}

}  // namespace

std::string compare_markdown(const std::vector<CompareRow>& rows, const Scenario& scenario) {
  std::ostringstream md;
  md << "**" << scenario.name << "** on the " << plant_name(scenario) << " plant";
  if (scenario.simulation.plant == PlantKind::mujoco)
    md << " (mujoco.mu = " << scenario.mujoco.mu << ")";
  md << ", te = " << scenario.controller.te << " s, " << scenario.simulation.duration
     << " s simulated; errors and chattering after " << scenario.metrics.settle_time
     << " s, convergence into " << scenario.metrics.tol_pos << " m and "
     << scenario.metrics.tol_theta << " rad.\n\n| controller | status |";
  // The table's columns, less those no row has (torques on the paper plant).
  std::vector<const Column*> shown;
  for (const Column& c : columns())
    if (c.in_md && std::any_of(rows.begin(), rows.end(),
                               [&](const CompareRow& r) { return c.value(r).has_value(); }))
      shown.push_back(&c);
  std::string rule = "|---|---|";
  for (const Column* c : shown) md << " " << c->md << " |", rule += "---:|";
  md << "\n" << rule << "\n";
  for (const CompareRow& r : rows) {
    const std::string status = status_name(r.metrics.verdict.status);
    md << "| " << r.controller << " | "
       << (r.metrics.verdict.status == Status::ok ? status : "**" + status + "**") << " |";
    for (const Column* c : shown) {
      const std::optional<double> v = c->value(r);
      md << " " << (v ? three_digits(c->md_scale * *v) : "-") << " |";
    }
    md << "\n";
  }
  // Why each run in bold is not ok (rules: app/run_status.hpp, README).
  bool first = true;
  for (const CompareRow& r : rows) {
    if (r.metrics.verdict.status == Status::ok) continue;
    md << (first ? "\n" : "") << "- **" << r.controller << "**: "
       << status_name(r.metrics.verdict.status) << ", " << r.metrics.verdict.reason << "\n";
    first = false;
  }
  return md.str();
}

std::string compare_csv(const std::vector<CompareRow>& rows) {
  std::ostringstream csv;
  csv << "controller,status";
  for (const Column& c : columns()) csv << "," << c.csv;
  csv << "\n";
  for (const CompareRow& r : rows) {
    csv << r.controller << "," << status_name(r.metrics.verdict.status);
    for (const Column& c : columns()) {
      const std::optional<double> v = c.value(r);
      csv << "," << (v ? number_text(*v) : "");
    }
    csv << "\n";
  }
  return csv.str();
}

namespace {

// Okabe-Ito colours, one a row in every panel.
const char* const colours[] = {"#d55e00", "#009e73", "#0072b2", "#e69f00", "#cc79a7", "#000000"};

// One second from the settling time, within the run [s].
std::pair<double, double> zoom(const Scenario& scenario) {
  const double T = scenario.simulation.duration;
  const double from = std::max(0.0, std::min(scenario.metrics.settle_time, T - 1.0));
  return {from, std::min(from + 1.0, T)};
}

}  // namespace

CompareCurves compare_curves(const RunLog& log) {
  CompareCurves c;
  c.t = log.column("t_s");
  const std::vector<double> x = log.column("x_err_m"), y = log.column("y_err_m"),
                            theta = log.column("theta_err_rad");
  for (std::size_t k = 0; k < c.t.size(); ++k) {
    c.position.push_back(std::hypot(x[k], y[k]));
    c.heading.push_back(std::abs(theta[k]));
  }
  c.input = log.index("tau_left_Nm") >= 0 ? log.column("tau_left_Nm") : log.column("w1_tilde_mps3");
  return c;
}

Chart compare_figure_chart(const std::vector<CompareRow>& rows,
                           const std::vector<CompareCurves>& curves, const Scenario& scenario,
                           bool has_torque) {
  const std::string input = has_torque ? "left wheel torque" : "w~1";
  Chart c;
  c.title = scenario.name + " on the " + plant_name(scenario) + " plant: the controllers compared";
  c.columns = 2, c.panel_width = 500, c.panel_height = 337;
  const auto panel = [&](std::string title, std::string ylabel,
                         std::vector<double> CompareCurves::*y, bool key) {
    Panel p;
    p.title = std::move(title), p.xlabel = "t [s]", p.ylabel = std::move(ylabel);
    p.key_inside = true;
    for (std::size_t i = 0; i < rows.size() && i < curves.size(); ++i) {
      if ((curves[i].*y).empty()) continue;
      Series& s = p.series.emplace_back();
      if (key) s.title = rows[i].controller;
      s.x = curves[i].t, s.y = curves[i].*y;
      s.colour = rgb_from_hex(colours[i % std::size(colours)]);
    }
    return p;
  };
  Panel a = panel("(a) position error |M - M_r|", "[m]", &CompareCurves::position, true);
  Panel b = panel("(b) heading error |theta~|", "[rad]", &CompareCurves::heading, false);
  a.log_y = b.log_y = true;
  a.y_floor = b.y_floor = 1e-6;
  const std::string unit = has_torque ? "[N m]" : "[m/s^3]";
  Panel in = panel("(c) " + input, unit, &CompareCurves::input, false);
  Panel zoomed = panel("(d) " + input + ", one second after settling", unit, &CompareCurves::input, false);
  zoomed.x_range = zoom(scenario);
  c.panels = {std::move(a), std::move(b), std::move(in), std::move(zoomed)};
  return c;
}

std::string compare_figure_script(const std::vector<CompareRow>& rows, const Scenario& scenario,
                                  bool has_torque, const std::string& png) {
  auto csv = [](const CompareRow& r) { return quote(r.controller + "/log.csv"); };
  // One curve a row (only rows with w~ when w~ is drawn).
  auto plot = [&](const std::string& y, bool needs_w_tilde) {
    std::ostringstream p;
    p << "plot ";
    bool first = true;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (needs_w_tilde && !rows[i].has_w_tilde) continue;
      p << (first ? "" : ", \\\n     ") << csv(rows[i]) << " using (column(\"t_s\")):(" << y
        << ") with lines lw 1.2 lc rgb '" << colours[i % std::size(colours)] << "' title "
        << quote(rows[i].controller);
      first = false;
    }
    return p.str() + "\n";
  };
  const std::string input = has_torque ? "left wheel torque" : "w~1";
  const std::string input_y = has_torque ? "column(\"tau_left_Nm\")" : "column(\"w1_tilde_mps3\")";
  const std::string input_unit = has_torque ? "[N m]" : "[m/s^3]";
  const auto [zoom0, zoom1] = zoom(scenario);
  std::ostringstream gp;
  gp << "# skidpad compare figure: edit and run `gnuplot compare.gp` in this directory.\n"
     << "set terminal pngcairo size 1000,700 font 'Sans,9' noenhanced\n"
     << "set output " << quote(png) << "\n"
     << "set datafile separator ','\nset grid\nset key top right\n"
     << "set multiplot layout 2,2 title "
     << quote(scenario.name + " on the " + plant_name(scenario) +
              " plant: the controllers compared")
     << "\n"
     << "set title '(a) position error |M - M_r|'\nset xlabel 't [s]'\nset ylabel '[m]'\n"
     << "set logscale y\nset format y '%.0e'\nset yrange [1e-6:*]\n"
     << plot("sqrt(column(\"x_err_m\")**2 + column(\"y_err_m\")**2)", false)
     << "set title '(b) heading error |theta~|'\nset ylabel '[rad]'\nunset key\n"
     << plot("abs(column(\"theta_err_rad\"))", false)
     << "unset logscale y\nset format y '%g'\nset yrange [*:*]\n"
     << "set title " << quote("(c) " + input) << "\nset ylabel " << quote(input_unit) << "\n"
     << plot(input_y, !has_torque)
     << "set title " << quote("(d) " + input + ", one second after settling")
     << "\nset xrange ["
     << zoom0 << ":" << zoom1 << "]\n"
     << plot(input_y, !has_torque) << "unset multiplot\n";
  return gp.str();
}

CompareReport run_compare(const CompareOptions& o) {
  std::vector<std::string> types = o.controllers;
  if (types.empty()) types.assign(controller_types.begin(), controller_types.end());
  check_controllers(types);
  std::vector<Scenario> scenarios;
  for (const std::string& type : types) {
    std::vector<std::string> sets = o.sets;
    sets.push_back("controller.type=\"" + type + "\"");
    scenarios.push_back(load_scenario(o.scenario, sets));
  }
  const Scenario& first = scenarios.front();
  if (first.metrics.settle_time >= first.simulation.duration) {
    std::ostringstream msg;
    msg << o.scenario.string() << ": metrics.settle_time: must be below simulation.duration ("
        << first.metrics.settle_time << " >= " << first.simulation.duration
        << " s): compare's figures are taken after settling";
    throw InputError(msg.str());
  }
  CompareReport report;
  report.dir = o.out.empty() ? fs::path("compare") / first.name : o.out;
  std::optional<OutputDir> dir;
  try {
    dir.emplace(report.dir);
  } catch (const std::runtime_error& e) {
    throw CompareWriteError(e.what());
  }
  bool has_torque = false;
  std::vector<CompareCurves> curves;
  for (std::size_t i = 0; i < types.size(); ++i) {
    const RunResult run = simulate(scenarios[i]);
    curves.push_back(compare_curves(run.log));
    CompareRow row;
    row.controller = types[i];
    row.has_w_tilde = run.log.index("w1_mps3") >= 0;
    has_torque = has_torque || run.log.index("tau_left_Nm") >= 0;
    try {
      const fs::path run_dir = dir->path() / types[i];
      fs::create_directory(run_dir);
      row.metrics = write_run(run_dir, run, scenarios[i]);
    } catch (const std::runtime_error& e) {  // std::filesystem_error is one too
      throw CompareWriteError(e.what());
    }
    report.rows.push_back(std::move(row));
  }
  report.table = compare_markdown(report.rows, scenarios.front());
  write_file(dir->path() / "compare.md", report.table);
  write_file(dir->path() / "compare.csv", compare_csv(report.rows));
  write_file(dir->path() / "compare.gp",
             compare_figure_script(report.rows, scenarios.front(), has_torque, "compare.png"));
  try {
    write_chart_png(dir->path() / "compare.png",
                    compare_figure_chart(report.rows, curves, scenarios.front(), has_torque));
  } catch (const std::runtime_error& e) {
    throw CompareWriteError(e.what());
  }
  try {
    dir->commit();
  } catch (const std::runtime_error& e) {
    throw CompareWriteError(e.what());
  }
  return report;
}

}  // namespace skidpad
