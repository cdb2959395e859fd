// A sweep row: its status from real runs by the stated rules, exact round trips through
// rows.jsonl, and results.csv's text.
#include "skidpad/study/sweep_row.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>

#include "skidpad/app/metrics.hpp"
#include "skidpad/app/number_text.hpp"
#include "skidpad/app/scenario_io.hpp"
#include "skidpad/study/sweep_runner.hpp"

namespace {

using namespace skidpad;

const std::string circle = std::string(SKIDPAD_SOURCE_DIR) + "/scenarios/paper-circle.toml";

// A tight circle (1 m radius at 1 m/s, mu_req about 0.1), started on the path.
Scenario tight_circle(const std::string& plant, double mu) {
  return load_scenario(
      circle,
      {"reference.v_thetar=1.0", "initial.x=0", "initial.y=0", "initial.theta=0", "initial.v_y=1",
       "initial.v_theta=1", "simulation.duration=4", "metrics.settle_time=2",
       "simulation.plant=\"" + plant + "\"", "mujoco.mu=" + std::to_string(mu)});
}

// The rules of sweep_row.hpp, recomputed from the log.
Status expected_status(const RunResult& run, const Scenario& s, double tol) {
  if (run.status == RunStatus::diverged) return Status::diverged;
  const std::vector<double> tilt = run.log.column("tilt_rad");
  for (double a : tilt)
    if (a > M_PI / 4) return Status::tipped_over;
  const std::vector<double> t = run.log.column("t_s"), x = run.log.column("x_err_m"),
                            y = run.log.column("y_err_m"), th = run.log.column("theta_err_rad");
  double sum = 0.0;
  std::size_t n = 0;
  bool inside_at_end = true;  // inside the ball from some sample to the end
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double e = std::hypot(x[k], y[k]);
    inside_at_end = e <= tol && std::abs(th[k]) <= s.metrics.tol_theta;
    if (t[k] >= s.metrics.settle_time) sum += e * e, ++n;
  }
  if (!inside_at_end || !(std::sqrt(sum / n) < tol)) return Status::lost_tracking;
  return Status::ok;
}

TEST(SweepRow, StatusFollowsTheRulesOnRealMujocoRuns) {
  const double tol = 0.05;
  std::vector<Status> seen;
  for (double mu : {0.02, 0.1, 0.14, 0.5}) {
    Scenario s = tight_circle("mujoco", mu);
    s.metrics.tol_lost = tol;
    const RunResult run = simulate(s);  // the same run, its log kept
    SweepRow row;
    run_row(row, s);
    EXPECT_EQ(row.status, expected_status(run, s, tol)) << mu << ": " << row.failure;
    EXPECT_EQ(row.failure.empty(), row.status == Status::ok) << row.failure;
    ASSERT_TRUE(row.rms_pos && row.peak_slip_lat && row.peak_slip_ratio && row.energy &&
                row.torque_tv_rate && row.max_tilt && row.mu_req);
    EXPECT_EQ(*row.mu_req, run.mu_req);
    EXPECT_GT(*row.energy, 0.0);
    seen.push_back(row.status);
  }
  EXPECT_NE(seen.front(), Status::ok);             // mu 0.02 is far below mu_req
  EXPECT_EQ(seen.back(), Status::ok);              // mu 0.5 is far above it
}

TEST(SweepRow, NonFiniteStateIsDivergedWithoutMetrics) {
  Scenario s = load_scenario(circle, {"simulation.duration=4", "metrics.settle_time=2",
                                      "controller.lambda_m1=1e300", "controller.lambda_M1=1e307"});
  SweepRow row;
  run_row(row, s);
  EXPECT_EQ(row.status, Status::diverged);
  EXPECT_NE(row.failure.find("non-finite"), std::string::npos) << row.failure;
  EXPECT_FALSE(row.rms_pos);
  EXPECT_TRUE(row.mu_req);
}

TEST(SweepRow, PaperPlantRunWithinToleranceIsOk) {
  SweepRow row;
  run_row(row, tight_circle("paper", 0.8));
  EXPECT_EQ(row.status, Status::ok) << row.failure;
  EXPECT_FALSE(row.peak_slip_ratio);  // the paper plant has no wheels
}

// A worker runs row after row; each is the row run alone, bit for bit: other controllers,
// sensors and frictions before it leave nothing behind, and a rest cached by an earlier
// row of the same model and pose is the rest it would settle.
TEST(SweepRow, ARowAfterOtherRowsInOneWorkerIsTheRowRunAlone) {
  const auto scenario = [](const std::string& controller, double mu,
                           std::vector<std::string> extra) {
    std::vector<std::string> sets = {"controller.type=\"" + controller + "\"",
                                     "reference.v_thetar=1.0", "initial.x=0.0123",
                                     "initial.y=0", "initial.theta=0", "initial.v_y=1",
                                     "initial.v_theta=1", "simulation.duration=3",
                                     "metrics.settle_time=1", "simulation.plant=\"mujoco\"",
                                     "mujoco.mu=" + number_text(mu)};
    sets.insert(sets.end(), extra.begin(), extra.end());
    return load_scenario(circle, sets);
  };
  const std::vector<Scenario> rows = {
      scenario("cascade", 0.3, {"sensors.profile=\"field\"", "mujoco.traction.enabled=true"}),
      scenario("qc3", 0.5, {}),
      scenario("twisting", 0.3, {}),  // the model and pose of the first: its rest, cached
      scenario("twisting", 0.4, {"sensors.profile=\"lab\""})};
  const auto run = [&](const std::vector<std::size_t>& which) {
    std::map<std::size_t, std::string> text;
    run_jobs(which.size(), 1,
             [&](std::size_t i) {
               SweepRow row;
               run_row(row, rows[which[i]]);
               return row_json(row, {}).dump();
             },
             [&](const JobOutcome& o) { text[which[o.job]] = o.ok ? o.text : "failed: " + o.text; });
    return text;
  };
  const std::map<std::size_t, std::string> in_turn = run({0, 1, 2, 3});
  ASSERT_EQ(in_turn.size(), 4u);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(in_turn.at(i).find("failed"), std::string::npos) << in_turn.at(i);
    EXPECT_EQ(in_turn.at(i), run({i}).at(i)) << "row " << i;
  }
}

std::optional<double> maybe(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  if (rng() % 4 == 0) return std::nullopt;
  return std::ldexp(u(rng), static_cast<int>(rng() % 40) - 20);
}

TEST(SweepRow, JsonRoundTripIsExact) {
  std::mt19937 rng(3);
  const std::vector<std::string> keys = {"robot.m", "mujoco.cone"};
  for (int trial = 0; trial < 300; ++trial) {
    SweepRow r;
    r.refine = trial % 2;
    r.group = rng() % 7;
    r.point = rng() % 100;
    if (trial % 7) r.mu = std::ldexp(static_cast<double>(rng()), -32);  // else the paper plant
    r.controller = trial % 3 ? "twisting" : "qc3";
    r.values = {std::to_string(rng() % 50), trial % 2 ? "pyramidal" : "elliptic"};
    r.status = static_cast<Status>(rng() % 5);
    r.failure = trial % 5 ? "" : "a \"quoted\", comma";
    for (auto* m : {&r.rms_pos, &r.max_pos, &r.rms_theta, &r.max_theta, &r.convergence_time,
                    &r.torque_tv_rate, &r.energy, &r.peak_slip_lat, &r.peak_slip_ratio, &r.max_tilt,
                    &r.mu_req})
      *m = maybe(rng);
    const std::string line = row_json(r, keys).dump();
    const SweepRow back = row_from_json(nlohmann::json::parse(line), keys);
    EXPECT_EQ(row_json(back, keys).dump(), line);
    EXPECT_EQ(back.mu, r.mu);
    EXPECT_EQ(back.mu.has_value(), r.mu.has_value());
    EXPECT_EQ(back.rms_pos, r.rms_pos);
    EXPECT_EQ(back.mu_req, r.mu_req);
    EXPECT_EQ(back.values, r.values);
    EXPECT_EQ(rows_csv({back}, keys), rows_csv({r}, keys));
  }
  EXPECT_THROW(row_from_json(nlohmann::json::parse(R"({"kind": "grid"})"), keys),
               std::invalid_argument);
}

TEST(SweepRow, CsvHasAHeaderAndQuotesText) {
  SweepRow r;
  r.group = 1;
  r.point = 4;
  r.mu = 0.1;
  r.controller = "twisting";
  r.values = {"30"};
  r.status = Status::lost_tracking;
  r.rms_pos = 0.25;
  r.failure = "RMS 0.25 m, \"far\"";
  EXPECT_EQ(rows_csv({r}, {"robot.m"}),
            "kind,group,point,mu,controller,robot.m,status,rms_pos_m,max_pos_m,rms_theta_rad,"
            "max_theta_rad,convergence_time_s,torque_tv_rate_Nmps,energy_J,peak_slip_lat_mps,"
            "peak_slip_ratio,max_tilt_rad,mu_req,mu_phys,failure\n"
            "grid,1,4,0.1,twisting,30,lost_tracking,0.25,,,,,,,,,,,,\"RMS 0.25 m, \"\"far\"\"\"\n");
}

TEST(SweepRow, SortsGridRowsByPointThenBisectionRowsByGroupAndStep) {
  auto row = [](bool refine, std::size_t group, std::size_t point) {
    SweepRow r;
    r.refine = refine;
    r.group = group;
    r.point = point;
    return r;
  };
  std::vector<SweepRow> rows = {row(true, 1, 1), row(false, 0, 3), row(true, 0, 2), row(true, 0, 1),
                                row(false, 1, 0)};
  std::sort(rows.begin(), rows.end());
  const std::vector<std::pair<bool, std::size_t>> order = {
      {false, 0}, {false, 3}, {true, 0}, {true, 0}, {true, 1}};
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].refine, order[i].first);
    EXPECT_EQ(rows[i].refine ? rows[i].group : rows[i].point, order[i].second);
  }
  EXPECT_EQ(rows[2].point, 1u);
  EXPECT_EQ(rows[3].point, 2u);
}

}  // namespace
