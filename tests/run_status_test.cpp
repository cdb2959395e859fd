// One status for run, compare and sweep (app/run_status.hpp): the rules on real runs, and the
// issue's cases through the real binary, each well inside its regime.
#include "skidpad/app/run_status.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "skidpad/app/metrics.hpp"
#include "skidpad/app/scenario_io.hpp"

namespace skidpad {
namespace {

const std::string paper_circle = test::scenario_path("paper-circle");

TEST(RunStatus, NamesRoundTrip) {
  for (Status s :
       {Status::ok, Status::lost_tracking, Status::tipped_over, Status::diverged, Status::error})
    EXPECT_EQ(status_from_name(status_name(s)), s);
  EXPECT_THROW(status_from_name("fine"), std::invalid_argument);
}

// The paper circle from its own start converges (into 1 cm by 10 s); with a tolerance far
// below its steady error (0.5 mm RMS) the same run is lost.
TEST(RunStatus, TheToleranceDecidesLostTracking) {
  const Scenario s = load_scenario(paper_circle, {});
  const RunResult run = simulate(s);
  MetricsConfig config = s.metrics;
  const Metrics m = compute_metrics(run, config, s.controller.te);
  EXPECT_EQ(m.verdict.status, Status::ok) << m.verdict.reason;
  EXPECT_TRUE(m.verdict.reason.empty());
  config.tol_lost = 1e-5;
  const Verdict tight = compute_metrics(run, config, s.controller.te).verdict;
  EXPECT_EQ(tight.status, Status::lost_tracking);
  EXPECT_NE(tight.reason.find("never entered and stayed"), std::string::npos) << tight.reason;
}

TEST(RunStatus, RulesInOrder) {
  const MetricsConfig config;  // tol_lost 0.05 m, tol_theta 0.01 rad
  StatusTracker inside(config);
  inside.add(0.0, 0.01, 0.001, std::nullopt);
  EXPECT_EQ(inside.verdict(RunOutcome{}, 0.01).status, Status::ok);
  const Verdict rms = inside.verdict(RunOutcome{}, 0.06);  // ends inside, RMS too large
  EXPECT_EQ(rms.status, Status::lost_tracking);
  EXPECT_NE(rms.reason.find("RMS position error after settling 0.06 m"), std::string::npos);
  StatusTracker tipped(config);
  tipped.add(1.5, 0.01, 0.001, 1.2);
  tipped.add(1.6, 0.01, 0.001, 0.1);
  EXPECT_EQ(tipped.verdict(RunOutcome{}, 0.0).reason,
            "chassis tilted 1.2 rad from vertical at t = 1.5 s");
  RunOutcome stopped;
  stopped.status = RunStatus::diverged;
  stopped.failure = "ran away";
  EXPECT_EQ(tipped.verdict(stopped, 0.0).status, Status::diverged);
}

TEST(RunStatus, RunawayIsBeyondEitherBound) {
  const MetricsConfig config;  // 1000 m, 20 m/s
  BodyState b;
  TrackingErrors e;
  b.v_y = 2.0;
  e.x = 30.0;
  EXPECT_FALSE(runaway(b, e, config));
  b.v_x = 25.0;
  EXPECT_NE(runaway(b, e, config).value_or("").find("metrics.runaway_speed"), std::string::npos);
  b.v_x = 0.0;
  e.y = 2000.0;
  EXPECT_NE(runaway(b, e, config).value_or("").find("metrics.runaway_pos"), std::string::npos);
}

class RunStatusCli : public test::CliTest {};

// qc3 from theta = 0.6 on the paper circle speeds up without bound (to 9e7 m/s by 30 s when
// nothing stops it): diverged, exit 3, stopped early.
TEST_F(RunStatusCli, RunawayQc3OnThePaperPlantIsDiverged) {
  const test::Outcome o =
      run("run " + paper_circle + " --controller qc3 --set initial.theta=0.6 --out result");
  EXPECT_EQ(o.status, 3) << o.err;
  EXPECT_NE(o.err.find("ran away: speed of N"), std::string::npos) << o.err;
  const auto m = nlohmann::json::parse(test::slurp(dir_ / "result" / "metrics.json"));
  EXPECT_EQ(m["status"], "diverged");
  EXPECT_NE(m["failure"].get<std::string>().find("metrics.runaway_speed"), std::string::npos);
  EXPECT_LT(m["duration_s"].get<double>(), 20.0);
  EXPECT_NE(o.out.find("(qc3): diverged"), std::string::npos) << o.out;
}

// On the ice patch the twisting law loses the path (2 m RMS after settling against a 5 cm
// tolerance) and Kanayama's holds it (about 1 mm).
TEST_F(RunStatusCli, TwistingOnTheIcePatchIsLostTrackingInRunAndCompare) {
  const std::string ice = test::scenario_path("ice-patch");
  const test::Outcome o = run("run " + ice + " --out result");
  EXPECT_EQ(o.status, 0) << o.err;  // the run is done: lost is a finding, not a failure
  EXPECT_NE(o.err.find("lost_tracking: "), std::string::npos) << o.err;
  EXPECT_NE(o.out.find("(twisting): lost_tracking"), std::string::npos) << o.out;
  const auto m = nlohmann::json::parse(test::slurp(dir_ / "result" / "metrics.json"));
  EXPECT_EQ(m["status"], "lost_tracking");
  EXPECT_GT(m["position_error_m"]["rms_settled"].get<double>(), 0.5);
  EXPECT_EQ(m["tolerance"]["lost_m"], 0.05);

  const test::Outcome c = run("compare " + ice + " --controllers twisting,kanayama --out cmp");
  ASSERT_EQ(c.status, 0) << c.err;
  const std::string md = test::slurp(dir_ / "cmp" / "compare.md");
  EXPECT_NE(md.find("| twisting | **lost_tracking** |"), std::string::npos) << md;
  EXPECT_NE(md.find("| kanayama | ok |"), std::string::npos) << md;
  EXPECT_NE(md.find("- **twisting**: lost_tracking, "), std::string::npos) << md;
  const std::string csv = test::slurp(dir_ / "cmp" / "compare.csv");
  EXPECT_NE(csv.find("\ntwisting,lost_tracking,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\nkanayama,ok,"), std::string::npos) << csv;
  const auto tm = nlohmann::json::parse(test::slurp(dir_ / "cmp" / "twisting" / "metrics.json"));
  EXPECT_EQ(tm["status"], "lost_tracking");
}

TEST_F(RunStatusCli, BoundsAreValidatedAtLoad) {
  expect_bad_input("run " + paper_circle + " --set metrics.tol_lost=0",
                   {"metrics.tol_lost: must be finite and > 0"});
  expect_bad_input("run " + paper_circle + " --set metrics.runaway_speed=-1",
                   {"metrics.runaway_speed: must be finite and > 0"});
}

}  // namespace
}  // namespace skidpad
