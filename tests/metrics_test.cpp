// The chattering metrics: high-frequency power of a sampled signal against sinusoids whose
// power above and below the cut-off is known.
#include "skidpad/app/metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace skidpad {
namespace {

constexpr double kTe = 0.01;  // [s]: Nyquist 50 Hz

// A sin(2 pi f t + phase) over `duration` [s] sampled at kTe.
std::vector<double> sine(double A, double f, double phase = 0.0, double duration = 20.0) {
  std::vector<double> x(static_cast<std::size_t>(std::lround(duration / kTe)));
  for (std::size_t k = 0; k < x.size(); ++k)
    x[k] = A * std::sin(2.0 * std::numbers::pi * f * static_cast<double>(k) * kTe + phase);
  return x;
}

// The forward-backward pair's gain at f [Hz]: exactly 1/2 at the cut-off, where the
// pre-warped bilinear Butterworth has |H| = 1/sqrt(2).
double gain(double f, double cutoff) {
  const double r = std::tan(std::numbers::pi * f * kTe) / std::tan(std::numbers::pi * cutoff * kTe);
  return 1.0 / (1.0 + r * r * r * r);
}

TEST(HighFrequencyPower, SinusoidsHaveThePowerTheFilterLeaves) {
  // A^2 / 2 (1 - |H(f)|^2)^2 from the cut-off up within 1 % (measured over 20 s: at most
  // 0.76 %, at the cut-off, from the ends of the record); below it, where that is about 0,
  // within 1e-5 of A^2 / 2 (measured 3e-6 at 1 Hz).
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> phase(0.0, 2.0 * std::numbers::pi);
  const double A = 2.0, c = hf_cutoff;
  for (double f : {5.0, 7.0, 10.0, 15.0, 20.0, 35.0, 45.0}) {
    const double expected = A * A / 2.0 * std::pow(1.0 - gain(f, c), 2.0);
    const double p = high_frequency_power(sine(A, f, phase(rng)), kTe, c);
    EXPECT_NEAR(p, expected, 0.01 * expected) << f << " Hz";
  }
  for (double f : {0.1, 0.5, 1.0, 2.0}) {
    const double expected = A * A / 2.0 * std::pow(1.0 - gain(f, c), 2.0);
    const double p = high_frequency_power(sine(A, f, phase(rng)), kTe, c);
    EXPECT_NEAR(p, expected, 1e-5 * A * A / 2.0) << f << " Hz";
  }
}

TEST(HighFrequencyPower, SeparatesASumAndIgnoresAnOffset) {
  std::vector<double> x = sine(3.0, 0.5), high = sine(0.2, 25.0, 1.0);
  for (std::size_t k = 0; k < x.size(); ++k) x[k] += high[k] + 7.0;
  EXPECT_NEAR(high_frequency_power(x, kTe, hf_cutoff), 0.02, 0.0004);
  EXPECT_LT(high_frequency_power(std::vector<double>(500, 7.0), kTe, hf_cutoff), 1e-24);
}

TEST(HighFrequencyPower, CutOffMustLieBelowNyquist) {
  EXPECT_THROW(high_frequency_power(sine(1.0, 1.0), 0.1, 5.0), std::invalid_argument);
  EXPECT_THROW(high_frequency_power(sine(1.0, 1.0), kTe, 0.0), std::invalid_argument);
  EXPECT_EQ(high_frequency_power({1.0, 2.0}, kTe, 5.0), 0.0);
}

// A log with the run's base columns, all zero, sampled at kTe for `duration` [s], with
// `fill(column name, t)` giving the values of the columns it knows; `extra` columns follow.
template <class Fill>
RunLog synthetic_log(double duration, Fill fill, const std::vector<std::string>& extra = {}) {
  std::vector<std::string> columns = {
      "t_s", "x_err_m", "y_err_m", "theta_err_rad", "vx_err_mps", "vy_err_mps", "vtheta_err_mps",
      "s1_mps", "s2_mps", "ds1_mps2", "ds2_mps2", "w1_tilde_mps3", "w2_tilde_mps3",
      "tau_left_Nm", "tau_right_Nm", "omega_left_radps", "omega_right_radps"};
  columns.insert(columns.end(), extra.begin(), extra.end());
  RunLog log(columns);
  std::vector<double> row(columns.size());
  for (long k = 0; k <= std::lround(duration / kTe); ++k) {
    const double t = static_cast<double>(k) * kTe;
    for (std::size_t c = 0; c < columns.size(); ++c) row[c] = c ? fill(columns[c], k) : t;
    log.append(row);
  }
  return log;
}

// The online metrics on a log whose answers are known by hand.
TEST(MetricsAccumulator, KnownErrorsSwitchingAndEnergy) {
  RunResult run;
  run.log = synthetic_log(10.0, [](const std::string& c, long k) {
    if (c == "x_err_m") return k < 200 ? 1.0 : 0.0;                // out of the ball until 2 s
    if (c == "w1_tilde_mps3") return k % 2 ? 1.0 : -1.0;           // switching every sample
    if (c == "tau_left_Nm" || c == "tau_right_Nm") return 2.0;     // [N m]
    if (c == "omega_left_radps" || c == "omega_right_radps") return 3.0;  // [rad/s]
    return 0.0;
  });
  MetricsConfig config;
  config.settle_time = 5.0;
  const Metrics m = compute_metrics(run, config, kTe);
  EXPECT_DOUBLE_EQ(m.duration, 10.0);
  ASSERT_TRUE(m.convergence_time);
  EXPECT_DOUBLE_EQ(*m.convergence_time, 2.0);
  EXPECT_DOUBLE_EQ(m.position.max, 1.0);
  EXPECT_DOUBLE_EQ(m.position.rms, std::sqrt(200.0 / 1001.0));
  EXPECT_EQ(m.position.max_settled, 0.0);
  EXPECT_NEAR(m.w1_tv_rate, 200.0, 1e-9);           // 2 a sample, 100 samples a second
  EXPECT_NEAR(m.w1_tv_rate_settled, 200.0, 1e-9);
  EXPECT_EQ(m.w2_tv_rate, 0.0);
  EXPECT_DOUBLE_EQ(m.phi1_max, 1.0);                // s'' = 0 against w~ = +-1
  EXPECT_NEAR(m.plant.at("energy_J"), 2.0 * 2.0 * 3.0 * 10.0, 1e-9);  // |tau omega|, 10 s
  EXPECT_EQ(m.plant.at("torque_tv_rate_Nmps"), 0.0);
  EXPECT_NEAR(m.w_hf_power, 1.0, 0.01);             // a 50 Hz square wave, all above 5 Hz

  run.status = RunStatus::diverged;
  EXPECT_FALSE(compute_metrics(run, config, kTe).convergence_time);
}

TEST(MetricsAccumulator, ALogThatLeavesTheBallAtTheEndNeverConverges) {
  RunResult run;
  run.log = synthetic_log(4.0, [](const std::string& c, long k) {
    return c == "theta_err_rad" && k == 400 ? 0.5 : 0.0;
  });
  EXPECT_FALSE(compute_metrics(run, MetricsConfig{}, kTe).convergence_time);
  run.log = synthetic_log(4.0, [](const std::string&, long) { return 0.0; });
  EXPECT_EQ(compute_metrics(run, MetricsConfig{}, kTe).convergence_time, 0.0);

}

// A failed filter's samples (NEES NaN: its covariance not positive definite) are counted and
// left out of the mean NEES; a run without them has no count.
TEST(MetricsAccumulator, UndefinedNeesSamplesAreCountedAndLeftOutOfTheMean) {
  const std::vector<std::string> est = {"est_err_pos_m", "est_err_theta_rad", "est_err_vx_mps",
                                        "nees"};
  const auto run_with = [&](bool failures) {
    RunResult run;
    run.log = synthetic_log(10.0, [&](const std::string& c, long k) {
      if (c != "nees") return 0.0;
      return failures && k % 10 == 3 ? std::numeric_limits<double>::quiet_NaN() : 4.0 + (k % 2);
    }, est);
    MetricsConfig config;
    config.settle_time = 5.0;
    return compute_metrics(run, config, kTe).estimation;
  };
  const auto failed = run_with(true);
  EXPECT_EQ(failed.at("nees_undefined_samples"), 100.0);  // k = 3, 13, ..., 993 of 0..1000
  // k = 0..1000: 501 even samples of 4, and 400 of the 500 odd ones of 5 left.
  EXPECT_NEAR(failed.at("nees_mean"), (501 * 4.0 + 400 * 5.0) / 901.0, 1e-12);
  EXPECT_TRUE(std::isfinite(failed.at("nees_mean_settled")));
  const auto clean = run_with(false);
  EXPECT_EQ(clean.count("nees_undefined_samples"), 0u);
  EXPECT_NEAR(clean.at("nees_mean"), (501 * 4.0 + 500 * 5.0) / 1001.0, 1e-12);
}

// The high-frequency columns spilled to a file in blocks of any size give the numbers of
// the columns held in memory, to the bit, and the same as high_frequency_power on them.
TEST(MetricsAccumulator, SpilledColumnsGiveTheBitsOfTheInMemoryOnes) {
  std::mt19937 rng(12);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<std::vector<double>> columns(4);
  RunResult run;
  run.log = synthetic_log(30.0, [&](const std::string& c, long k) {
    const double t = static_cast<double>(k) * kTe;
    const double x = std::sin(0.7 * t) + 0.1 * noise(rng);
    const char* names[] = {"w1_tilde_mps3", "w2_tilde_mps3", "tau_left_Nm", "tau_right_Nm"};
    for (int i = 0; i < 4; ++i)
      if (c == names[i]) return columns[static_cast<std::size_t>(i)].emplace_back(x + i);
    return c == "omega_left_radps" ? 1.0 : 0.0;
  });
  MetricsConfig config;
  config.settle_time = 12.0;
  auto metrics = [&](std::size_t block) {
    MetricsAccumulator acc(config, kTe, block);
    run.log.replay(acc);
    return acc.finish(run);
  };
  const Metrics memory = metrics(MetricsAccumulator::default_spill_block);  // 3001 rows
  EXPECT_EQ(memory.w_hf_power,
            high_frequency_power(columns[0], kTe, hf_cutoff) +
                high_frequency_power(columns[1], kTe, hf_cutoff));
  EXPECT_EQ(memory.plant.at("torque_hf_power_N2m2"),
            high_frequency_power(columns[2], kTe, hf_cutoff) +
                high_frequency_power(columns[3], kTe, hf_cutoff));
  for (std::size_t block : {1u, 7u, 64u, 1000u, 3000u, 3001u}) {
    SCOPED_TRACE(block);
    const Metrics spilled = metrics(block);
    EXPECT_EQ(spilled.w_hf_power, memory.w_hf_power);
    EXPECT_EQ(spilled.w_hf_power_settled, memory.w_hf_power_settled);
    EXPECT_EQ(spilled.plant, memory.plant);
  }
}

TEST(MetricsAccumulator, AnUnwritableTemporaryDirectoryIsNamedInTheError) {
  RunResult run;
  run.log = synthetic_log(1.0, [](const std::string&, long k) { return k % 2 ? 1.0 : 0.0; });
  const char* old = std::getenv("TMPDIR");
  const std::string kept = old ? old : "";
  setenv("TMPDIR", "/nonexistent/skidpad", 1);
  MetricsAccumulator acc(MetricsConfig{}, kTe, 16);
  try {
    run.log.replay(acc);
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/skidpad/skidpad-metrics-"),
              std::string::npos) << e.what();
  }
  if (old) setenv("TMPDIR", kept.c_str(), 1); else unsetenv("TMPDIR");
}

// compute_metrics on a synthetic log whose every figure is known in closed form: 10 s at
// te = 0.01 s (1001 samples); the position error 0.5 m (x~ 0.3, y~ 0.4) before t = 2 s and
// 0.002 m after; w~1 alternating +-1 each sample, w~2 = 0.5 t; s1 = 0.1, s2 = -0.2, ds = 0;
// torques +-3 N m alternating (left) and 1 N m (right), wheels at 2 and 0 rad/s.
RunResult synthetic_run() {
  RunResult r;
  r.log = synthetic_log(10.0, [](const std::string& c, long k) {
    const bool early = k < 200;
    const double sign = k % 2 == 0 ? 1.0 : -1.0;
    if (c == "x_err_m") return early ? 0.3 : 0.0;
    if (c == "y_err_m") return early ? 0.4 : 0.002;
    if (c == "s1_mps") return 0.1;
    if (c == "s2_mps") return -0.2;
    if (c == "w1_tilde_mps3") return sign;
    if (c == "w2_tilde_mps3") return 0.5 * static_cast<double>(k) * kTe;
    if (c == "tau_left_Nm") return 3.0 * sign;
    if (c == "tau_right_Nm") return 1.0;
    if (c == "omega_left_radps") return 2.0;
    return 0.0;
  });
  return r;
}

TEST(ComputeMetrics, KnownAnswersOnASyntheticLog) {
  MetricsConfig config;
  config.settle_time = 5.0, config.tol_pos = 0.01, config.tol_theta = 0.01;
  const Metrics m = compute_metrics(synthetic_run(), config, kTe);
  EXPECT_EQ(m.verdict.status, Status::ok);
  EXPECT_NEAR(m.duration, 10.0, 1e-12);
  EXPECT_NEAR(m.position.rms, std::sqrt((200 * 0.25 + 801 * 0.002 * 0.002) / 1001.0), 1e-12);
  EXPECT_NEAR(m.position.max, 0.5, 1e-12);
  EXPECT_NEAR(m.position.rms_settled, 0.002, 1e-12);  // the 501 samples from t = 5 s on
  EXPECT_NEAR(m.position.max_settled, 0.002, 1e-12);
  EXPECT_NEAR(m.errors.at("x_err_m").rms, 0.3 * std::sqrt(200.0 / 1001.0), 1e-12);
  EXPECT_EQ(m.errors.at("x_err_m").max_settled, 0.0);
  ASSERT_TRUE(m.convergence_time.has_value());
  EXPECT_NEAR(*m.convergence_time, 2.0, 1e-12);  // the first sample after the last outside
  EXPECT_NEAR(m.s1_steady, 0.1, 1e-15);
  EXPECT_NEAR(m.s2_steady, 0.2, 1e-15);
  EXPECT_NEAR(m.w1_tv_rate, 2.0 * 1000 / 10.0, 1e-9);      // a jump of 2 every sample
  EXPECT_NEAR(m.w2_tv_rate, 0.5, 1e-9);                    // a ramp rises 5 in 10 s
  EXPECT_NEAR(m.w1_tv_rate_settled, 2.0 * 500 / 5.0, 1e-9);
  EXPECT_NEAR(m.phi1_max, 1.0, 1e-12);    // phi = ds' - w~ with ds = 0
  EXPECT_NEAR(m.phi2_max, 0.5 * 9.99, 1e-9);  // the last sample has no difference
  EXPECT_NEAR(m.plant.at("torque_tv_rate_Nmps"), 6.0 * 1000 / 10.0, 1e-9);
  EXPECT_NEAR(m.plant.at("energy_J"), 3.0 * 2.0 * 10.0, 1e-9);  // |tau omega| = 6 W for 10 s
  EXPECT_GT(m.w_hf_power, 0.9);  // the alternating +-1 sits at Nyquist: power 1, kept
}

TEST(ComputeMetrics, NoConvergenceWhenTheErrorEndsOutsideOrTheRunDiverged) {
  MetricsConfig config;
  config.settle_time = 5.0, config.tol_pos = 0.001, config.tol_theta = 0.01;
  EXPECT_FALSE(compute_metrics(synthetic_run(), config, kTe).convergence_time);  // 2 mm > 1 mm
  config.tol_pos = 0.01;
  RunResult diverged = synthetic_run();
  diverged.status = RunStatus::diverged;
  const Metrics m = compute_metrics(diverged, config, kTe);
  EXPECT_EQ(m.verdict.status, Status::diverged);
  EXPECT_FALSE(m.convergence_time);
}

}  // namespace
}  // namespace skidpad
