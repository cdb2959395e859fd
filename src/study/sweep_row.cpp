#include "skidpad/study/sweep_row.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <span>
#include <stdexcept>
#include <tuple>

#include "skidpad/app/log_sink.hpp"
#include "skidpad/app/metrics.hpp"
#include "skidpad/app/scenario_io.hpp"
#include "skidpad/study/sweep_grid.hpp"

namespace skidpad {
namespace {

using nlohmann::ordered_json;
using Metric = std::optional<double> SweepRow::*;

// The metric columns, in file order.
const std::pair<const char*, Metric> metric_columns[] = {
    {"rms_pos_m", &SweepRow::rms_pos},
    {"max_pos_m", &SweepRow::max_pos},
    {"rms_theta_rad", &SweepRow::rms_theta},
    {"max_theta_rad", &SweepRow::max_theta},
    {"convergence_time_s", &SweepRow::convergence_time},
    {"torque_tv_rate_Nmps", &SweepRow::torque_tv_rate},
    {"energy_J", &SweepRow::energy},
    {"peak_slip_lat_mps", &SweepRow::peak_slip_lat},
    {"peak_slip_ratio", &SweepRow::peak_slip_ratio},
    {"max_tilt_rad", &SweepRow::max_tilt},
    {"mu_req", &SweepRow::mu_req},
    {"mu_phys", &SweepRow::mu_phys},
};

// Absent unless finite: a row holds what its files can hold.
std::optional<double> finite(double x) {
  return std::isfinite(x) ? std::optional<double>(x) : std::nullopt;
}

std::optional<double> plant_metric(const Metrics& m, const char* name) {
  const auto it = m.plant.find(name);
  return it == m.plant.end() ? std::nullopt : finite(it->second);
}

// A value as JSON: a number where the TOML literal is one, else the text.
ordered_json value_json(const std::string& v) {
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  if (!v.empty() && *end == '\0' && std::isfinite(x) && number_text(x) == v) return x;
  return v;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// The largest value of one column (as std::max_element picks it), if the log has the
// column and a row.
class ColumnMax final : public LogSink {
 public:
  explicit ColumnMax(std::string name) : name_(std::move(name)) {}
  void begin(const std::vector<std::string>& columns, std::size_t) override {
    const auto it = std::find(columns.begin(), columns.end(), name_);
    column_ = it == columns.end() ? std::nullopt
                                  : std::optional<std::size_t>(static_cast<std::size_t>(it - columns.begin()));
  }
  void append(std::span<const double> row) override {
    if (!column_) return;
    const double x = row[*column_];
    if (!max_ || *max_ < x) max_ = x;
  }
  std::optional<double> max() const { return max_; }

 private:
  std::string name_;
  std::optional<std::size_t> column_;
  std::optional<double> max_;
};

// The outcome of a finished run: its status by the scenario's metrics.tol_lost (m, its
// metrics), and the convergence time into that ball.
void fill_row(SweepRow& row, const RunOutcome& run, const Metrics& m,
              const std::optional<double>& max_tilt) {
  row.mu_req = finite(run.mu_req);
  if (run.mu_phys) row.mu_phys = finite(*run.mu_phys);
  row.status = m.verdict.status;
  row.failure = m.verdict.reason;
  if (row.status == Status::diverged) return;
  row.rms_pos = finite(m.position.rms_settled);
  row.max_pos = finite(m.position.max_settled);
  const ErrorStats& theta = m.errors.at("theta_err_rad");
  row.rms_theta = finite(theta.rms_settled);
  row.max_theta = finite(theta.max_settled);
  if (m.convergence_time) row.convergence_time = finite(*m.convergence_time);
  row.torque_tv_rate = plant_metric(m, "torque_tv_rate_Nmps");
  row.energy = plant_metric(m, "energy_J");
  row.peak_slip_lat = plant_metric(m, "peak_slip_lat_mps");
  const auto left = plant_metric(m, "peak_slip_ratio_left"),
             right = plant_metric(m, "peak_slip_ratio_right");
  if (left && right) row.peak_slip_ratio = std::max(*left, *right);
  if (max_tilt) row.max_tilt = finite(*max_tilt);
}

}  // namespace

bool SweepRow::operator<(const SweepRow& o) const {
  if (refine != o.refine) return !refine;
  return refine ? std::tie(group, point) < std::tie(o.group, o.point) : point < o.point;
}

void run_row(SweepRow& row, const Scenario& scenario) {
  try {  // the metrics and the tilt as the rows come: no log is kept
    MetricsConfig config = scenario.metrics;
    config.tol_pos = config.tol_lost;  // the convergence time into the ball tracking is judged by
    MetricsAccumulator metrics(config, scenario.controller.te);
    ColumnMax tilt("tilt_rad");
    LogTee log{&metrics, &tilt};
    const RunOutcome run = simulate(scenario, log);
    fill_row(row, run, metrics.finish(run), tilt.max());
  } catch (const std::exception& e) {  // a set-up the parent's checks did not catch
    row.status = Status::error;
    row.failure = e.what();
  }
}

ordered_json row_json(const SweepRow& row, const std::vector<std::string>& keys) {
  ordered_json j;
  j["kind"] = row.refine ? "refine" : "grid";
  j["group"] = row.group;
  j["point"] = row.point;
  j["mu"] = row.mu ? ordered_json(*row.mu) : ordered_json(nullptr);
  j["controller"] = row.controller;
  for (std::size_t i = 0; i < keys.size(); ++i) j[keys[i]] = value_json(row.values.at(i));
  j["status"] = status_name(row.status);
  for (const auto& [name, member] : metric_columns) {
    const std::optional<double>& v = row.*member;
    j[name] = v ? ordered_json(*v) : ordered_json(nullptr);
  }
  j["failure"] = row.failure;
  return j;
}

SweepRow row_from_json(const nlohmann::json& j, const std::vector<std::string>& keys) {
  try {
    SweepRow row;
    const std::string kind = j.at("kind").get<std::string>();
    if (kind != "grid" && kind != "refine") throw std::invalid_argument("kind '" + kind + "'");
    row.refine = kind == "refine";
    row.group = j.at("group").get<std::size_t>();
    row.point = j.at("point").get<std::size_t>();
    if (!j.at("mu").is_null()) row.mu = j.at("mu").get<double>();
    row.controller = j.at("controller").get<std::string>();
    for (const std::string& k : keys) {
      const nlohmann::json& v = j.at(k);
      row.values.push_back(v.is_number() ? number_text(v.get<double>()) : v.get<std::string>());
    }
    row.status = status_from_name(j.at("status").get<std::string>());
    for (const auto& [name, member] : metric_columns) {
      const nlohmann::json& v = j.at(name);
      if (!v.is_null()) row.*member = v.get<double>();
    }
    row.failure = j.at("failure").get<std::string>();
    return row;
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(e.what());
  }
}

std::string rows_csv(const std::vector<SweepRow>& rows, const std::vector<std::string>& keys) {
  std::string out = "kind,group,point,mu,controller";
  for (const std::string& k : keys) out += "," + csv_field(k);
  out += ",status";
  for (const auto& [name, member] : metric_columns) out += std::string(",") + name;
  out += ",failure\n";
  for (const SweepRow& row : rows) {
    out += row.refine ? "refine," : "grid,";
    out += std::to_string(row.group) + "," + std::to_string(row.point) + "," +
           (row.mu ? number_text(*row.mu) : "") +
           "," + csv_field(row.controller);
    for (const std::string& v : row.values) out += "," + csv_field(v);
    out += "," + status_name(row.status);
    for (const auto& [name, member] : metric_columns) {
      const std::optional<double>& v = row.*member;
      out += "," + (v ? number_text(*v) : std::string());
    }
    out += "," + csv_field(row.failure) + "\n";
  }
  return out;
}

}  // namespace skidpad
